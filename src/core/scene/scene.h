// The scene: shapes in an acceleration structure, emitters with a selection distribution,
// the sensor (with film and sampler) and the integrator.
#pragma once
#include "core/accel/accel.h"
#include "core/emitter/emitter.h"
#include "core/geometry/interaction.h"
#include "core/integrator/integrator.h"
#include "core/math/distribution.h"
#include "core/object.h"
#include "core/properties.h"
#include "core/sensor/sensor.h"
#include "core/shape/shape.h"
#include <memory>
#include <vector>

namespace lp {

class Scene : public Object {
 public:
  // Takes the <scene>'s children: shapes, emitters, one sensor, one integrator.
  explicit Scene(const Properties& props);
  ObjectKind kind() const override { return ObjectKind::Scene; }
  std::string toString() const override;

  bool intersect(const Ray& ray, SurfaceInteraction& si) const;
  bool occluded(const Ray& ray) const { return accel_->occluded(ray); }
  void occluded(const Ray* rays, size_t n, uint8_t* blocked) const { accel_->occluded(rays, n, blocked); }

  const std::vector<std::shared_ptr<Shape>>& shapes() const { return shapes_; }
  const std::vector<std::shared_ptr<Emitter>>& emitters() const { return emitters_; }
  const std::vector<const Emitter*>& infiniteEmitters() const { return infinite_; }
  Sensor& sensor() const { return *sensor_; }
  Integrator& integrator() const { return *integrator_; }
  std::shared_ptr<Integrator> integratorPtr() const { return integrator_; }
  void setIntegrator(std::shared_ptr<Integrator> i) { integrator_ = std::move(i); }

  // Picks an emitter with probability proportional to its power; nullptr when there is none.
  const Emitter* sampleEmitter(float u, float& pmf) const;
  float emitterPmf(const Emitter& e) const { return lightSelection_.pmf(e.index()); }
  // Radiance of all infinite emitters seen along direction d (pointing away from the scene).
  Spectrum evalEnvironment(const Vec3& d) const;

  Point3 boundsCenter() const { return center_; }
  float boundsRadius() const { return radius_; }
  // Wall seconds the acceleration structure (Embree's BVH) took to build, for the load report.
  double accelBuildSeconds() const { return accelSeconds_; }

 private:
  std::vector<std::shared_ptr<Shape>> shapes_;
  std::vector<std::shared_ptr<Emitter>> emitters_;
  std::vector<const Emitter*> infinite_;
  std::shared_ptr<Sensor> sensor_;
  std::shared_ptr<Integrator> integrator_;
  std::unique_ptr<Accel> accel_;
  DiscreteDistribution lightSelection_;
  Point3 center_{0.f};
  float radius_ = 1.f;
  double accelSeconds_ = 0.0;
};

}  // namespace lp
