// The BSDF interface. Directions are in the local shading frame of the hit (normal = +z).
// wi points towards the previous vertex of the path (the camera side when tracing radiance,
// the light side when tracing importance); wo is the other direction (sampled or connected).
//
// eval() returns f(wi, wo) WITHOUT the cosine; sample() returns weight = f * |cos(wo)| / pdf.
// The public methods apply the adjoint shading-normal correction in importance mode (Veach's
// thesis, section 5.3, eq. 5.19), so plugins only implement the radiance-mode BSDF plus the
// transport-mode-dependent eta^2 factor of refraction (Veach section 5.2).
#pragma once
#include "core/geometry/interaction.h"
#include "core/math/frame.h"
#include "core/math/vec.h"
#include "core/object.h"
#include <cstdint>

namespace lp {

enum class TransportMode : uint8_t { Radiance, Importance };

namespace BSDFFlag {
enum : uint32_t {
  None = 0,
  DiffuseReflection = 1u << 0,
  DiffuseTransmission = 1u << 1,
  GlossyReflection = 1u << 2,
  GlossyTransmission = 1u << 3,
  DeltaReflection = 1u << 4,
  DeltaTransmission = 1u << 5,
  // Passes light straight through unchanged (mask, index-matched dielectric): wo = -wi.
  Null = 1u << 6,
  // Parameters vary over the surface (textures).
  SpatiallyVarying = 1u << 7,
  // Not the same on both sides of the surface (twosided makes a one-sided BSDF two-sided).
  FrontSideOnly = 1u << 8,

  Diffuse = DiffuseReflection | DiffuseTransmission,
  Glossy = GlossyReflection | GlossyTransmission,
  Smooth = Diffuse | Glossy,
  Delta = DeltaReflection | DeltaTransmission | Null,
  Reflection = DiffuseReflection | GlossyReflection | DeltaReflection,
  Transmission = DiffuseTransmission | GlossyTransmission | DeltaTransmission | Null,
  AllLobes = Smooth | Delta,
};
}  // namespace BSDFFlag

struct BSDFSample {
  Vec3 wo{0.f};
  float pdf = 0.f;          // solid-angle density of wo (1 for a delta lobe by convention)
  Spectrum weight{0.f};     // f * |cos(wo)| / pdf (for delta lobes: the lobe's weight)
  uint32_t sampledLobe = 0; // one BSDFFlag lobe bit
  float eta = 1.f;          // relative IOR along the sampled direction (1 for reflection)
  bool isDelta() const { return (sampledLobe & BSDFFlag::Delta) != 0; }
};

class BSDF : public Object {
 public:
  ObjectKind kind() const override { return ObjectKind::BSDF; }
  uint32_t flags() const { return flags_; }
  bool hasSmoothLobe() const { return (flags_ & BSDFFlag::Smooth) != 0; }
  bool isPurelyDelta() const { return (flags_ & BSDFFlag::Smooth) == 0; }

  // f(wi, wo): zero for delta lobes.
  Spectrum eval(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const;
  // Density of sample() choosing wo given wi, over the non-delta lobes, per solid angle.
  float pdf(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const;
  // Samples wo. `uLobe` picks a lobe, `u` the direction. Returns false when no direction was made.
  bool sample(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode mode,
              BSDFSample& out) const;
  // Density of wi given wo (the reverse direction), as MIS in bidirectional methods needs.
  float pdfReverse(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const {
    return pdf(si, wo, wi, mode == TransportMode::Radiance ? TransportMode::Importance : TransportMode::Radiance);
  }
  // Rough albedo for heuristics (e.g. Russian roulette or light-path culling); not for shading.
  virtual Spectrum albedo(const SurfaceInteraction& si) const { return Spectrum(0.5f); }

  // Pre-multiplies the correction factor for shading normals in importance mode, in the
  // convention above: |wi . ns| |wo . ng| / (|wi . ng| |wo . ns|).
  static float shadingNormalCorrection(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo);

 protected:
  // Plugins implement these in the shading frame. `mode` matters only for refraction.
  virtual Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const = 0;
  virtual float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const = 0;
  virtual bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u,
                           TransportMode mode, BSDFSample& out) const = 0;

  uint32_t flags_ = 0;
  friend class TwoSidedAccess;
};

// Lets wrapper BSDFs (twosided, mask, bumpmap) call a nested BSDF's protected local methods.
class TwoSidedAccess {
 public:
  static Spectrum eval(const BSDF& b, const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) {
    return b.evalLocal(si, wi, wo, m);
  }
  static float pdf(const BSDF& b, const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) {
    return b.pdfLocal(si, wi, wo, m);
  }
  static bool sample(const BSDF& b, const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u,
                     TransportMode m, BSDFSample& out) {
    return b.sampleLocal(si, wi, uLobe, u, m, out);
  }
};

}  // namespace lp
