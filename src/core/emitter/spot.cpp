// `spot`: a point light restricted to a cone (Mitsuba 0.6's spot).
#include "core/emitter/delta_position.h"
#include "core/math/warp.h"
#include "core/plugin/builtin.h"
#include "core/texture/texture.h"
#include <sstream>

namespace lp {
namespace {

constexpr float DegToRad = Pi / 180.f;

class SpotEmitter final : public Emitter {
 public:
  explicit SpotEmitter(const Properties& props) {
    intensity_ = props.getColor("intensity", Spectrum(1.f));
    if (!isValidRadiance(intensity_)) props.fail("intensity", "\"intensity\" must be finite and not negative");
    const float cutoffDeg = props.getFloat("cutoffAngle", 20.f);
    const float beamDeg = props.getFloat("beamWidth", cutoffDeg * 0.75f);
    if (!(cutoffDeg > 0.f && cutoffDeg <= 90.f)) props.fail("cutoffAngle", "\"cutoffAngle\" must lie in (0, 90] degrees");
    if (!(beamDeg >= 0.f && beamDeg <= cutoffDeg))
      props.fail(props.has("beamWidth") ? "beamWidth" : "cutoffAngle", "\"beamWidth\" must lie in [0, cutoffAngle]");
    cutoff_ = cutoffDeg * DegToRad;
    beam_ = beamDeg * DegToRad;
    cosCutoff_ = std::cos(cutoff_);
    cosBeam_ = std::cos(beam_);
    texture_ = props.has("texture") ? getTexture(props, "texture") : nullptr;
    toWorld_ = readPlacement(props);
    samplingWeight_ = readSamplingWeight(props);
    position_ = toWorld_.point(Point3(0.f));
    flags_ = EmitterFlag::DeltaPosition;
  }

  Spectrum sampleDirect(const Point3& ref, const Point2&, EmitterDirectSample& ds) const override {
    const float dist2 = sampleDeltaPosition(position_, ref, ds);
    return dist2 > 0.f ? emitted(-ds.d) / dist2 : Spectrum(0.f);
  }
  float pdfDirect(const Point3&, const EmitterDirectSample&) const override { return 0.f; }

  Spectrum sampleRay(const Point2&, const Point2& uDir, EmitterRaySample& rs) const override {
    const Vec3 local = warp::squareToUniformCone(uDir, cosCutoff_);
    rs.ray = Ray{position_, glm::normalize(toWorld_.vector(local)), 0.f, Infinity};
    rs.n = Normal3(0.f);
    rs.pdfPos = 1.f;
    rs.pdfDir = warp::squareToUniformConePdf(cosCutoff_);
    // The profile of the direction actually returned, so that the weight agrees with what
    // sampleDirect() reports for a point on this ray.
    return emitted(rs.ray.d) / rs.pdfDir;
  }
  void pdfRay(const Point3&, const Normal3&, const Vec3& d, float& pdfPos, float& pdfDir) const override {
    pdfPos = 1.f;
    pdfDir = toLocal(d).z >= cosCutoff_ ? warp::squareToUniformConePdf(cosCutoff_) : 0.f;
  }

  // The integral of the falloff over the sphere: 2 pi (1 - cos b) for the full beam plus the
  // linear ramp, 2 pi integral_b^c (c - theta) / (c - b) sin(theta) d theta, which gives in total
  // 2 pi (1 - (sin c - sin b) / (c - b)). A projected texture contributes its mean.
  Spectrum power() const override {
    const float solidAngle = cutoff_ - beam_ > 1e-6f
                                 ? 2.f * Pi * (1.f - (std::sin(cutoff_) - std::sin(beam_)) / (cutoff_ - beam_))
                                 : 2.f * Pi * (1.f - cosCutoff_);
    const Spectrum tex = texture_ ? texture_->mean() : Spectrum(1.f);
    return samplingWeight_ * solidAngle * intensity_ * tex;
  }

  std::string toString() const override {
    std::ostringstream os;
    os << "spot[position=(" << position_.x << ", " << position_.y << ", " << position_.z << "), intensity=("
       << intensity_.x << ", " << intensity_.y << ", " << intensity_.z << "), cutoffAngle=" << cutoff_ / DegToRad
       << ", beamWidth=" << beam_ / DegToRad;
    if (texture_) os << ", texture=" << texture_->toString();
    os << "]";
    return os.str();
  }

 private:
  // toWorld, or position + target (+ up) as a look-at; the light shines along local +Z.
  static Transform readPlacement(const Properties& props) {
    Transform t = props.getTransform("toWorld", Transform());
    if (props.has("position") || props.has("target")) {
      const Point3 from = props.getPoint("position", t.point(Point3(0.f)));
      const Point3 to = props.getPoint("target", from + t.vector(Vec3(0, 0, 1)));
      if (!(glm::length(to - from) > 0.f)) props.fail("target", "\"target\" must differ from \"position\"");
      const Vec3 dir = glm::normalize(to - from);
      Vec3 up = props.getVector("up", std::abs(dir.y) < 0.99f ? Vec3(0, 1, 0) : Vec3(1, 0, 0));
      if (!(glm::length(glm::cross(up, dir)) > 1e-6f)) props.fail("up", "\"up\" must not be parallel to the beam");
      t = Transform::lookAt(from, to, up);
    }
    return t;
  }

  Vec3 toLocal(const Vec3& world) const { return glm::normalize(toWorld_.inverse().vector(world)); }

  // Mitsuba's falloff: full intensity inside beamWidth, zero beyond cutoffAngle, and a ramp
  // linear in the angle between them.
  Spectrum profile(const Vec3& local) const {
    const float cosTheta = local.z;
    if (cosTheta <= cosCutoff_) return Spectrum(0.f);
    Spectrum result(1.f);
    if (texture_) {
      // Projected texture: uv spans the cone's tangent plane at unit distance.
      SurfaceInteraction si;
      const float extent = std::tan(cutoff_);
      si.uv = Point2(0.5f + 0.5f * local.x / (local.z * extent), 0.5f + 0.5f * local.y / (local.z * extent));
      result = texture_->eval(si);
    }
    if (cosTheta >= cosBeam_) return result;
    const float theta = std::acos(std::min(1.f, cosTheta));
    return result * ((cutoff_ - theta) / (cutoff_ - beam_));
  }

  Spectrum emitted(const Vec3& worldDir) const { return intensity_ * profile(toLocal(worldDir)); }

  Spectrum intensity_{1.f};
  float cutoff_ = 0.f, beam_ = 0.f, cosCutoff_ = 1.f, cosBeam_ = 1.f;
  TexturePtr texture_;
  Transform toWorld_;
  Point3 position_{0.f};
  float samplingWeight_ = 1.f;
};

}  // namespace

LP_REGISTER_BUILTIN(Emitter, "spot", SpotEmitter,
                    "Spot light: a point light whose intensity falls off linearly in angle from beamWidth to "
                    "cutoffAngle (Mitsuba 0.6).\n"
                    "- intensity (spectrum, 1): radiant intensity on the axis (W/sr)\n"
                    "- cutoffAngle (float, 20): degrees; no light beyond\n"
                    "- beamWidth (float, cutoffAngle * 3/4): degrees; full intensity inside\n"
                    "- toWorld (transform) or position / target / up: placement; the beam points along local +Z\n"
                    "- texture (texture, none): projected onto the beam\n"
                    "- samplingWeight (float, 1): multiplies this emitter's share in light selection");

}  // namespace lp
