// Sensors turn film positions into rays and, for light tracing, tell where a point in the
// scene lands on the film and how much importance it receives.
#pragma once
#include "core/film/film.h"
#include "core/math/transform.h"
#include "core/math/vec.h"
#include "core/object.h"
#include "core/sampler/sampler.h"
#include <memory>

namespace lp {

struct SensorDirectSample {
  Point3 p{0.f};     // point on the sensor (the pinhole)
  Vec3 d{0.f};       // unit direction from the reference point to p
  float dist = 0.f;
  float pdf = 0.f;   // per solid angle at the reference point (1 for a pinhole: delta position)
  bool delta = false;
  Point2 raster{0.f};  // film position in pixels where the reference point is seen
};

class Sensor : public Object {
 public:
  ObjectKind kind() const override { return ObjectKind::Sensor; }
  Film& film() const { return *film_; }
  std::shared_ptr<Film> filmPtr() const { return film_; }
  Sampler& sampler() const { return *sampler_; }
  std::shared_ptr<Sampler> samplerPtr() const { return sampler_; }
  bool isDeltaPosition() const { return deltaPosition_; }

  // A primary ray through raster position (pixels, [0,W) x [0,H) of the full film). Returns
  // the importance weight (1 for a pinhole).
  virtual Spectrum sampleRay(const Point2& raster, const Point2& uLens, Ray& ray) const = 0;
  // Connects a scene point to the sensor: returns We / pdf (zero when not seen).
  virtual Spectrum sampleDirect(const Point3& ref, const Point2& uLens, SensorDirectSample& ds) const = 0;
  // Importance emitted along a ray leaving the sensor; raster receives the film position.
  virtual Spectrum evalWe(const Ray& ray, Point2* raster) const = 0;
  // Densities of sampleRay() for that ray: position (per area, 1 for a pinhole) and direction
  // (per solid angle), for a raster position drawn uniformly over the film.
  virtual void pdfWe(const Ray& ray, float& pdfPos, float& pdfDir) const = 0;
  Point3 position() const { return toWorld_.point(Point3(0.f)); }
  // The depth range camera rays cover (0 and infinity when unclipped).
  virtual float nearClip() const { return 0.f; }
  virtual float farClip() const;
  const Transform& toWorld() const { return toWorld_; }

 protected:
  // Reads the film and sampler children (creating Mitsuba's defaults when absent).
  void readFilmAndSampler(const Properties& props);
  std::shared_ptr<Film> film_;
  std::shared_ptr<Sampler> sampler_;
  Transform toWorld_;
  bool deltaPosition_ = true;
};

}  // namespace lp
