// `area`: a one-sided surface emitter attached to a shape (Mitsuba 0.6: emits on the side the
// normal points to). Radiance may be a texture. It lives with the shapes rather than in emitter/
// because it samples its shape's surface: the emitter layer sits below the shapes (a shape holds
// and checks its emitter), and this is the one emitter that needs a shape's geometry.
#include "core/emitter/emitter.h"
#include "core/math/frame.h"
#include "core/math/warp.h"
#include "core/plugin/builtin.h"
#include "core/shape/shape.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class AreaEmitter final : public Emitter {
 public:
  explicit AreaEmitter(const Properties& props) {
    radiance_ = getTexture(props, "radiance", 1.f);
    samplingWeight_ = readSamplingWeight(props);
    flags_ = EmitterFlag::Surface;
  }

  Spectrum sampleDirect(const Point3& ref, const Point2& u, EmitterDirectSample& ds) const override {
    PositionSample ps;
    float pdf = 0.f;
    if (!shape_->sampleDirect(ref, u, ps, pdf) || !(pdf > 0.f)) return Spectrum(0.f);
    ds.p = ps.p;
    ds.n = ps.n;
    ds.d = ps.p - ref;
    ds.dist = glm::length(ds.d);
    if (!(ds.dist > 0.f)) return Spectrum(0.f);
    ds.d /= ds.dist;
    ds.pdf = pdf;
    ds.delta = false;
    if (glm::dot(ps.n, ds.d) >= 0.f) return Spectrum(0.f);  // seen from behind
    return radianceAt(ps) / pdf;
  }

  float pdfDirect(const Point3& ref, const EmitterDirectSample& ds) const override {
    if (glm::dot(ds.n, ds.d) >= 0.f) return 0.f;
    return shape_->pdfDirect(ref, ds.p, ds.n);
  }

  Spectrum eval(const SurfaceInteraction& si, const Vec3& w) const override {
    if (glm::dot(si.ng, w) <= 0.f) return Spectrum(0.f);
    return radiance_->eval(si);
  }

  Spectrum sampleRay(const Point2& uPos, const Point2& uDir, EmitterRaySample& rs) const override {
    PositionSample ps;
    shape_->samplePosition(uPos, ps);
    shape_->interactionAt(ps, rs.si);
    const Vec3 local = warp::squareToCosineHemisphere(uDir);
    rs.ray = Ray{ps.p, Frame(ps.n).toWorld(local), 0.f, Infinity};
    rs.n = ps.n;
    rs.pdfPos = ps.pdf;
    rs.pdfDir = warp::squareToCosineHemispherePdf(local);
    if (!(rs.pdfDir > 0.f)) return Spectrum(0.f);
    // Le * cos / (pdfPos * cos / pi)
    return radiance_->eval(rs.si) * (Pi / ps.pdf);
  }

  void pdfRay(const Point3&, const Normal3& n, const Vec3& d, float& pdfPos, float& pdfDir) const override {
    pdfPos = shape_->pdfPosition();
    pdfDir = std::max(0.f, glm::dot(n, d)) * InvPi;
  }

  Spectrum power() const override { return samplingWeight_ * Pi * shape_->area() * radiance_->mean(); }

  void setShape(const Shape* shape) override {
    if (shape_ && shape_ != shape)
      throw LoadError("an area emitter can belong to one shape only; give each shape its own <emitter>");
    shape_ = shape;
  }

  std::string toString() const override { return "area[radiance=" + radiance_->toString() + "]"; }

 private:
  // The radiance a ray hitting the sampled point sees (the same uv and frame as eval() gets).
  Spectrum radianceAt(const PositionSample& ps) const {
    if (radiance_->isConstant()) return radiance_->mean();
    SurfaceInteraction si;
    shape_->interactionAt(ps, si);
    return radiance_->eval(si);
  }

  TexturePtr radiance_;
  float samplingWeight_ = 1.f;
};

}  // namespace

LP_REGISTER_BUILTIN(Emitter, "area", AreaEmitter, "One-sided area emitter on the shape that contains it (emits on the normal's side).\n- radiance (spectrum or texture, 1): emitted radiance\n- samplingWeight (float, 1): factor on its share in light selection (shares are by power)");

}  // namespace lp
