// `point`: an isotropic point light (delta position).
#include "core/emitter/delta_position.h"
#include "core/math/warp.h"
#include "core/plugin/builtin.h"
#include <sstream>

namespace lp {
namespace {

class PointEmitter final : public Emitter {
 public:
  explicit PointEmitter(const Properties& props) {
    position_ = props.getTransform("toWorld", Transform()).point(Point3(0.f));
    position_ = props.getPoint("position", position_);
    intensity_ = props.getColor("intensity", Spectrum(1.f));
    if (!isValidRadiance(intensity_)) props.fail("intensity", "\"intensity\" must be finite and not negative");
    samplingWeight_ = readSamplingWeight(props);
    flags_ = EmitterFlag::DeltaPosition;
  }

  Spectrum sampleDirect(const Point3& ref, const Point2&, EmitterDirectSample& ds) const override {
    const float dist2 = sampleDeltaPosition(position_, ref, ds);
    return dist2 > 0.f ? intensity_ / dist2 : Spectrum(0.f);
  }
  float pdfDirect(const Point3&, const EmitterDirectSample&) const override { return 0.f; }

  Spectrum sampleRay(const Point2&, const Point2& uDir, EmitterRaySample& rs) const override {
    rs.ray = Ray{position_, warp::squareToUniformSphere(uDir), 0.f, Infinity};
    rs.n = Normal3(0.f);
    rs.pdfPos = 1.f;
    rs.pdfDir = warp::squareToUniformSpherePdf();
    return intensity_ * (4.f * Pi);
  }
  void pdfRay(const Point3&, const Normal3&, const Vec3&, float& pdfPos, float& pdfDir) const override {
    pdfPos = 1.f;
    pdfDir = warp::squareToUniformSpherePdf();
  }
  Spectrum power() const override { return samplingWeight_ * 4.f * Pi * intensity_; }
  std::string toString() const override {
    std::ostringstream os;
    os << "point[position=(" << position_.x << ", " << position_.y << ", " << position_.z << "), intensity=("
       << intensity_.x << ", " << intensity_.y << ", " << intensity_.z << ")]";
    return os.str();
  }

 private:
  Point3 position_{0.f};
  Spectrum intensity_{1.f};
  float samplingWeight_ = 1.f;
};

}  // namespace

LP_REGISTER_BUILTIN(Emitter, "point", PointEmitter, "Isotropic point light.\n- position (point, 0 0 0) or toWorld (transform): where it is\n- intensity (spectrum, 1): radiant intensity, W/sr\n- samplingWeight (float, 1)");

}  // namespace lp
