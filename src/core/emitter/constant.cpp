// `constant`: uniform radiance from every direction (Mitsuba 0.6's constant environment).
#include "core/emitter/emitter.h"
#include "core/emitter/sunsky/infinite_support.h"
#include "core/math/warp.h"
#include "core/plugin/builtin.h"
#include <sstream>

namespace lp {
namespace {

class ConstantEmitter final : public Emitter {
 public:
  explicit ConstantEmitter(const Properties& props) {
    radiance_ = props.getColor("radiance", Spectrum(1.f));
    if (!isValidRadiance(radiance_)) props.fail("radiance", "\"radiance\" must be finite and not negative");
    samplingWeight_ = readSamplingWeight(props);
    flags_ = EmitterFlag::Infinite;
  }

  // Directions are uniform on the sphere: the radiance is the same everywhere, and the
  // interface has no reference normal to cosine-weight with.
  Spectrum sampleDirect(const Point3& ref, const Point2& u, EmitterDirectSample& ds) const override {
    ds.d = warp::squareToUniformSphere(u);
    ds.p = pointBeyondScene(sphere_, ref, ds.d);
    ds.n = -ds.d;
    ds.dist = Infinity;
    ds.pdf = warp::squareToUniformSpherePdf();
    ds.delta = false;
    return radiance_ / ds.pdf;
  }
  float pdfDirect(const Point3&, const EmitterDirectSample&) const override { return warp::squareToUniformSpherePdf(); }
  Spectrum evalEnvironment(const Vec3&) const override { return radiance_; }

  Spectrum sampleRay(const Point2& uPos, const Point2& uDir, EmitterRaySample& rs) const override {
    if (!sphere_.valid()) return Spectrum(0.f);
    const Vec3 toSky = warp::squareToUniformSphere(uDir);
    rs.ray = rayFromSceneDisk(sphere_, toSky, uPos);
    rs.n = rs.ray.d;
    rs.pdfPos = sphere_.diskPdf();
    rs.pdfDir = warp::squareToUniformSpherePdf();
    return radiance_ / (rs.pdfPos * rs.pdfDir);
  }
  void pdfRay(const Point3&, const Normal3&, const Vec3&, float& pdfPos, float& pdfDir) const override {
    pdfPos = sphere_.diskPdf();
    pdfDir = warp::squareToUniformSpherePdf();
  }
  // Radiance over 4 pi steradians through the scene disk.
  Spectrum power() const override {
    const float area = sphere_.valid() ? sphere_.diskArea() : Pi;
    return samplingWeight_ * area * 4.f * Pi * radiance_;
  }
  void setSceneBounds(const Point3& center, float radius) override {
    sphere_.center = center;
    sphere_.radius = radius;
  }
  std::string toString() const override {
    std::ostringstream os;
    os << "constant[radiance=(" << radiance_.x << ", " << radiance_.y << ", " << radiance_.z << ")]";
    return os.str();
  }

 private:
  Spectrum radiance_{1.f};
  float samplingWeight_ = 1.f;
  SceneSphere sphere_;
};

}  // namespace

LP_REGISTER_BUILTIN(Emitter, "constant", ConstantEmitter,
                    "Uniform environment: the same radiance from every direction.\n"
                    "- radiance (spectrum, 1): emitted radiance\n"
                    "- samplingWeight (float, 1): multiplies this emitter's share in light selection");

}  // namespace lp
