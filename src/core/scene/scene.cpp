#include "core/scene/scene.h"
#include <chrono>
#include "core/accel/ray_offset.h"
#include "core/bsdf/bsdf.h"
#include "core/log.h"
#include "core/plugin/plugin.h"
#include <algorithm>
#include <sstream>

namespace lp {

namespace {

// A camera whose clipping range holds none of the scene renders only what lies at infinity,
// without an error anywhere: said once, at the scene. Conservative: the whole bounding box of
// the shapes nearer than nearClip (as a distance, which is at least the depth nearClip is
// measured in), or all of it beyond farClip.
void warnIfClippedAway(const Properties& props, const Sensor& sensor, const Point3& lo, const Point3& hi) {
  if (!(lo.x <= hi.x)) return;  // no shapes
  const Point3 cam = sensor.position();
  float farthest = 0.f;
  for (int corner = 0; corner < 8; ++corner) {
    const Point3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
    farthest = std::max(farthest, glm::length(p - cam));
  }
  const float nearest = glm::length(glm::clamp(cam, lo, hi) - cam);
  std::ostringstream message;
  if (farthest < sensor.nearClip())
    message << "every shape is nearer to the camera than its nearClip (" << sensor.nearClip() << "; the farthest is "
            << farthest << " away): camera rays see none of them";
  else if (nearest > sensor.farClip())
    message << "every shape is farther from the camera than its farClip (" << sensor.farClip() << "; the nearest is "
            << nearest << " away): camera rays see none of them";
  if (!message.str().empty()) logWarning(props.location(), message.str());
}

}  // namespace

Scene::Scene(const Properties& props) {
  for (auto& o : props.children(ObjectKind::Shape)) {
    auto shape = std::dynamic_pointer_cast<Shape>(o);
    if (!shape->empty()) shapes_.push_back(shape);  // an empty shape (and its emitter) is left out
  }
  for (auto& o : props.children(ObjectKind::Emitter)) emitters_.push_back(std::dynamic_pointer_cast<Emitter>(o));
  // Top-level BSDFs and textures exist only to be referenced; reading them marks them used.
  props.children(ObjectKind::BSDF);
  props.children(ObjectKind::Texture);
  auto sensors = props.children(ObjectKind::Sensor);
  auto integrators = props.children(ObjectKind::Integrator);
  if (sensors.empty()) throw LoadError(props.location(), "the scene has no <sensor>");
  if (sensors.size() > 1) throw LoadError(props.location(), "the scene has more than one <sensor>; lightpath renders one");
  if (integrators.size() > 1) throw LoadError(props.location(), "the scene has more than one <integrator>");
  sensor_ = std::dynamic_pointer_cast<Sensor>(sensors[0]);
  if (!integrators.empty()) integrator_ = std::dynamic_pointer_cast<Integrator>(integrators[0]);

  // Mitsuba gives shapes without a BSDF a diffuse one (reflectance 0.5).
  std::shared_ptr<const BSDF> defaultBSDF;
  for (auto& shape : shapes_) {
    if (shape->bsdf()) continue;
    if (!defaultBSDF) {
      Properties dp("diffuse");
      dp.setLocation(props.location());
      defaultBSDF = std::dynamic_pointer_cast<const BSDF>(PluginRegistry::instance().create(ObjectKind::BSDF, "diffuse", dp));
    }
    shape->setBSDF(defaultBSDF);
  }
  for (auto& shape : shapes_)
    if (shape->emitterPtr()) emitters_.push_back(shape->emitterPtr());
  if (emitters_.empty()) logWarning(props.location(), "the scene has no emitter: the image will be black");

  Point3 lo(Infinity), hi(-Infinity);
  for (auto& shape : shapes_) {
    Point3 a, b;
    shape->bounds(a, b);
    lo = glm::min(lo, a);
    hi = glm::max(hi, b);
  }
  warnIfClippedAway(props, *sensor_, lo, hi);
  const Point3 cam = sensor_->position();
  lo = glm::min(lo, cam);
  hi = glm::max(hi, cam);
  setRayOffsetScale(std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y),
                              std::abs(hi.z)}));
  center_ = 0.5f * (lo + hi);
  radius_ = std::max(1e-3f, 0.5f * glm::length(hi - lo));

  std::vector<float> weights;
  for (size_t i = 0; i < emitters_.size(); ++i) {
    emitters_[i]->setIndex(uint32_t(i));
    emitters_[i]->setSceneBounds(center_, radius_);
    if (emitters_[i]->isInfinite()) infinite_.push_back(emitters_[i].get());
    weights.push_back(std::max(0.f, luminance(emitters_[i]->power())));
  }
  lightSelection_.build(weights);
  const auto accelStart = std::chrono::steady_clock::now();
  accel_ = std::make_unique<Accel>(shapes_);
  accelSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - accelStart).count();
}

bool Scene::intersect(const Ray& ray, SurfaceInteraction& si) const {
  RayHit hit;
  if (!accel_->intersect(ray, hit)) return false;
  shapes_[hit.shapeIndex]->fillInteraction(ray, hit.t, hit.primIndex, hit.b, si);
  return true;
}

const Emitter* Scene::sampleEmitter(float u, float& pmf) const {
  if (lightSelection_.empty()) {
    pmf = 0.f;
    return nullptr;
  }
  const size_t i = lightSelection_.sample(u);
  pmf = lightSelection_.pmf(i);
  return emitters_[i].get();
}

Spectrum Scene::evalEnvironment(const Vec3& d) const {
  Spectrum L(0.f);
  for (const Emitter* e : infinite_) L += e->evalEnvironment(d);
  return L;
}

std::string Scene::toString() const {
  std::ostringstream os;
  os << "scene[" << shapes_.size() << " shapes, " << emitters_.size() << " emitters]\n";
  os << "  sensor: " << sensor_->toString() << "\n";
  if (integrator_) os << "  integrator: " << integrator_->toString() << "\n";
  for (auto& e : emitters_) os << "  emitter: " << e->toString() << "\n";
  return os.str();
}

}  // namespace lp
