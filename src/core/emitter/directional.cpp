// `directional`: light from one direction, e.g. a distant sun (Mitsuba 0.6's directional).
#include "core/emitter/emitter.h"
#include "core/emitter/sunsky/infinite_support.h"
#include "core/plugin/builtin.h"
#include <sstream>

namespace lp {
namespace {

class DirectionalEmitter final : public Emitter {
 public:
  explicit DirectionalEmitter(const Properties& props) {
    irradiance_ = props.getColor("irradiance", Spectrum(1.f));
    if (!isValidRadiance(irradiance_)) props.fail("irradiance", "\"irradiance\" must be finite and not negative");
    // In its local frame the light travels along +Z; toWorld rotates it, `direction` overrides.
    Vec3 dir = props.getTransform("toWorld", Transform()).vector(Vec3(0, 0, 1));
    dir = props.getVector("direction", dir);
    if (!(glm::length(dir) > 0.f) || !std::isfinite(glm::length(dir)))
      props.fail(props.has("direction") ? "direction" : "toWorld", "the light direction must be a nonzero vector");
    direction_ = glm::normalize(dir);
    samplingWeight_ = readSamplingWeight(props);
    flags_ = EmitterFlag::DeltaDirection | EmitterFlag::Infinite;
  }

  Spectrum sampleDirect(const Point3& ref, const Point2&, EmitterDirectSample& ds) const override {
    ds.d = -direction_;
    ds.p = pointBeyondScene(sphere_, ref, ds.d);
    ds.n = direction_;
    ds.dist = Infinity;
    ds.pdf = 1.f;
    ds.delta = true;
    return irradiance_;
  }
  // A delta direction is never hit by chance.
  float pdfDirect(const Point3&, const EmitterDirectSample&) const override { return 0.f; }

  // Rays start on the scene disk facing the light (infinite_support.h) and all travel along
  // `direction`: pdfPos = 1 / (pi R^2), pdfDir = 1 (delta), weight = E * pi R^2.
  Spectrum sampleRay(const Point2& uPos, const Point2&, EmitterRaySample& rs) const override {
    if (!sphere_.valid()) return Spectrum(0.f);
    rs.ray = rayFromSceneDisk(sphere_, -direction_, uPos);
    rs.n = direction_;
    rs.pdfPos = sphere_.diskPdf();
    rs.pdfDir = 1.f;
    return irradiance_ / rs.pdfPos;
  }
  void pdfRay(const Point3&, const Normal3&, const Vec3&, float& pdfPos, float& pdfDir) const override {
    pdfPos = sphere_.diskPdf();
    pdfDir = 1.f;
  }
  Spectrum power() const override {
    const float area = sphere_.valid() ? sphere_.diskArea() : Pi;
    return samplingWeight_ * area * irradiance_;
  }
  void setSceneBounds(const Point3& center, float radius) override {
    sphere_.center = center;
    sphere_.radius = radius;
  }
  std::string toString() const override {
    std::ostringstream os;
    os << "directional[direction=(" << direction_.x << ", " << direction_.y << ", " << direction_.z
       << "), irradiance=(" << irradiance_.x << ", " << irradiance_.y << ", " << irradiance_.z << ")]";
    return os.str();
  }

 private:
  Vec3 direction_{0, 0, 1};
  Spectrum irradiance_{1.f};
  float samplingWeight_ = 1.f;
  SceneSphere sphere_;
};

}  // namespace

LP_REGISTER_BUILTIN(Emitter, "directional", DirectionalEmitter,
                    "Directional light: parallel rays from infinitely far away.\n"
                    "- irradiance (spectrum, 1): power per unit area perpendicular to the direction\n"
                    "- direction (vector) or toWorld (transform, identity): the direction light travels "
                    "(local +Z)\n"
                    "- samplingWeight (float, 1): multiplies this emitter's share in light selection");

}  // namespace lp
