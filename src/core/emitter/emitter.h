// Emitters. Every emitter supports both directions a bidirectional integrator needs:
// sampling a point on it seen from a reference point (next-event estimation) and sampling an
// emitted ray (light tracing), each with its densities.
#pragma once
#include "core/geometry/interaction.h"
#include "core/math/vec.h"
#include "core/object.h"
#include "core/properties.h"

namespace lp {

class Shape;

namespace EmitterFlag {
enum : uint32_t {
  DeltaPosition = 1u << 0,   // point, spot
  DeltaDirection = 1u << 1,  // directional
  Surface = 1u << 2,         // area
  Infinite = 1u << 3,        // constant, envmap, sunsky, directional
};
}

struct EmitterDirectSample {
  Point3 p{0.f};       // point on the emitter (for infinite emitters: far away along d)
  Normal3 n{0.f};      // its normal (zero where there is none)
  Vec3 d{0.f};         // unit direction from the reference point to p
  float dist = 0.f;    // distance to p (Infinity for infinite emitters)
  float pdf = 0.f;     // per solid angle at the reference point; 1 for delta emitters
  bool delta = false;
};

struct EmitterRaySample {
  Ray ray;
  Normal3 n{0.f};      // normal at the ray origin (zero where there is none)
  // Surface emitters: the interaction a ray hitting the origin gets (uv, frame), so that a light
  // path's first vertex evaluates the emitter (a texture) where the sample really is.
  SurfaceInteraction si;
  float pdfPos = 0.f;  // per unit area (1 for delta positions)
  float pdfDir = 0.f;  // per solid angle (1 for delta directions)
};

// The `samplingWeight` every emitter takes (default 1): a factor on its share in light selection.
// Negative weights are refused at the parameter's file:line.
inline float readSamplingWeight(const Properties& props) {
  const float w = props.getFloat("samplingWeight", 1.f);
  if (!(w >= 0.f)) props.fail("samplingWeight", "must be non-negative");
  return w;
}

class Emitter : public Object {
 public:
  ObjectKind kind() const override { return ObjectKind::Emitter; }
  uint32_t flags() const { return flags_; }
  bool isDelta() const { return (flags_ & (EmitterFlag::DeltaPosition | EmitterFlag::DeltaDirection)) != 0; }
  bool isInfinite() const { return (flags_ & EmitterFlag::Infinite) != 0; }
  bool isOnSurface() const { return (flags_ & EmitterFlag::Surface) != 0; }

  // Samples a direction from `ref` towards the emitter. Returns radiance / pdf (zero if the
  // sample failed), without visibility.
  virtual Spectrum sampleDirect(const Point3& ref, const Point2& u, EmitterDirectSample& ds) const = 0;
  // Density of sampleDirect() producing ds (p, n, d, dist filled), per solid angle at ref.
  virtual float pdfDirect(const Point3& ref, const EmitterDirectSample& ds) const = 0;

  // Radiance leaving a surface point of this emitter in world direction w (area emitters).
  virtual Spectrum eval(const SurfaceInteraction& si, const Vec3& w) const { return Spectrum(0.f); }
  // Radiance arriving from infinitely far along world direction -d (d points away from the
  // scene towards the sky). Infinite emitters only.
  virtual Spectrum evalEnvironment(const Vec3& d) const { return Spectrum(0.f); }

  // Samples an emitted ray. Returns Le * |cos| / (pdfPos * pdfDir), the initial throughput of
  // a light path (without the emitter-selection probability).
  virtual Spectrum sampleRay(const Point2& uPos, const Point2& uDir, EmitterRaySample& rs) const = 0;
  // Densities of sampleRay() for a ray leaving p (normal n) in direction d.
  virtual void pdfRay(const Point3& p, const Normal3& n, const Vec3& d, float& pdfPos, float& pdfDir) const = 0;

  // Total emitted power (an estimate is fine): used to choose among emitters.
  virtual Spectrum power() const = 0;
  // Called once the scene is built; infinite emitters need the scene's bounding sphere.
  virtual void setSceneBounds(const Point3& center, float radius) {}
  // Area emitters are attached to a shape; others ignore this.
  virtual void setShape(const Shape* shape) { shape_ = shape; }
  const Shape* shape() const { return shape_; }
  // Position in the scene's emitter list (set by the scene; used for selection pmfs).
  uint32_t index() const { return index_; }
  void setIndex(uint32_t i) { index_ = i; }

 protected:
  uint32_t flags_ = 0;
  uint32_t index_ = 0;
  const Shape* shape_ = nullptr;
};

}  // namespace lp
