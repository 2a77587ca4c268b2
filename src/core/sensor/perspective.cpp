// `perspective`: Mitsuba's pinhole camera. Camera space looks along +z with +x to the left
// and +y up; toWorld places it. Importance follows Veach's thesis (sec. 8.1.1) for a pinhole:
// We = 1 / (A cos^4 theta) with A the image-plane area at unit distance, so that the
// importance of the whole film integrates to one.
#include "core/plugin/builtin.h"
#include "core/sensor/sensor.h"
#include <sstream>

namespace lp {

namespace {

// The pinhole camera; its parameters are documented once, in the registration below.
class PerspectiveCamera final : public Sensor {
 public:
  // toWorld must map the camera's frame to an orthonormal one, up to a uniform scale and a
  // mirror (Mitsuba scenes flip x with <scale x="-1"/>): the importance function that light
  // tracing splats with (Veach's thesis, sec. 8.1.1) assumes it, so a sheared or unevenly
  // scaled frame would make light tracing disagree with the camera rays instead of failing.
  void checkCameraFrame(const Properties& props) const {
    const Vec3 axes[3] = {toWorld_.vector(Vec3(1, 0, 0)), toWorld_.vector(Vec3(0, 1, 0)), toWorld_.vector(Vec3(0, 0, 1))};
    const double length0 = glm::length(axes[0]);
    double worst = 0;
    for (int i = 0; i < 3; ++i) {
      worst = std::max(worst, std::abs(double(glm::length(axes[i])) / length0 - 1.0));
      for (int j = i + 1; j < 3; ++j)
        worst = std::max(worst, std::abs(double(glm::dot(axes[i], axes[j]))) / (glm::length(axes[i]) * glm::length(axes[j])));
    }
    if (!(worst < 1e-4))
      props.fail("toWorld", "the camera's toWorld must be a rotation, a uniform scale, a mirror and a translation "
                            "(its axes orthogonal and of one length; they are off by " + std::to_string(worst) + ")");
  }

  explicit PerspectiveCamera(const Properties& props) {
    readFilmAndSampler(props);
    toWorld_ = props.getTransform("toWorld", Transform());
    checkCameraFrame(props);
    nearClip_ = props.getFloat("nearClip", 1e-2f);
    farClip_ = props.getFloat("farClip", 1e4f);
    if (!(nearClip_ > 0.f) || !(farClip_ > nearClip_)) props.fail("nearClip", "need 0 < nearClip < farClip");
    for (const char* key : {"shutterOpen", "shutterClose"}) props.markRead(key);
    const Vec2i size = film_->size();
    const float aspect = float(size.x) / float(size.y);
    float fov;
    std::string axis = props.getString("fovAxis", "x");
    if (props.has("fov")) {
      fov = props.getFloat("fov");
    } else {
      // A 35 mm-equivalent focal length spans the diagonal of a 36 x 24 mm frame.
      const std::string fl = props.getString("focalLength", "50mm");
      float mm = 0.f;
      try {
        mm = std::stof(fl);
      } catch (...) {
        props.fail("focalLength", "expected a length such as \"50mm\"");
      }
      fov = 2.f * std::atan(std::sqrt(36.f * 36.f + 24.f * 24.f) / (2.f * mm)) * 180.f / Pi;
      axis = "diagonal";
    }
    if (!(fov > 0.f && fov < 180.f)) props.fail(props.has("fov") ? "fov" : "focalLength", "the field of view must lie in (0, 180) degrees");
    const float t = std::tan(0.5f * fov * Pi / 180.f);
    if (axis == "smaller") axis = aspect >= 1.f ? "y" : "x";
    else if (axis == "larger") axis = aspect >= 1.f ? "x" : "y";
    if (axis == "x") {
      tanX_ = t;
      tanY_ = t / aspect;
    } else if (axis == "y") {
      tanY_ = t;
      tanX_ = t * aspect;
    } else if (axis == "diagonal") {
      const float diag = std::sqrt(aspect * aspect + 1.f);
      tanX_ = t * aspect / diag;
      tanY_ = t / diag;
    } else {
      props.fail("fovAxis", "must be x, y, diagonal, smaller or larger, not \"" + axis + "\"");
    }
    imagePlaneArea_ = 4.f * tanX_ * tanY_;
    forward_ = glm::normalize(toWorld_.vector(Vec3(0, 0, 1)));
    position_ = toWorld_.point(Point3(0.f));
    fov_ = fov;
    deltaPosition_ = true;
  }

  Spectrum sampleRay(const Point2& raster, const Point2&, Ray& ray) const override {
    const Vec2i size = film_->size();
    const Vec3 local = glm::normalize(Vec3((1.f - 2.f * raster.x / float(size.x)) * tanX_,
                                           (1.f - 2.f * raster.y / float(size.y)) * tanY_, 1.f));
    ray.o = position_;
    ray.d = glm::normalize(toWorld_.vector(local));
    ray.tMin = nearClip_ / local.z;
    ray.tMax = farClip_ / local.z;
    return Spectrum(1.f);
  }

  // Film position of a world direction leaving the camera; false outside the frame.
  bool rasterOf(const Vec3& dirWorld, Point2& raster, float& cosTheta) const {
    const Vec3 local = toWorld_.inverse().vector(dirWorld);
    if (local.z <= 0.f) return false;
    const Vec2i size = film_->size();
    const float sx = 0.5f * (1.f - local.x / (local.z * tanX_));
    const float sy = 0.5f * (1.f - local.y / (local.z * tanY_));
    if (!(sx >= 0.f && sx < 1.f && sy >= 0.f && sy < 1.f)) return false;
    raster = Point2(sx * float(size.x), sy * float(size.y));
    cosTheta = local.z / glm::length(local);
    return true;
  }

  Spectrum importance(float cosTheta) const {
    const float c2 = cosTheta * cosTheta;
    return Spectrum(1.f / (imagePlaneArea_ * c2 * c2));
  }

  Spectrum sampleDirect(const Point3& ref, const Point2&, SensorDirectSample& ds) const override {
    ds.p = position_;
    ds.d = position_ - ref;
    const float dist2 = glm::dot(ds.d, ds.d);
    if (!(dist2 > 0.f)) return Spectrum(0.f);
    ds.dist = std::sqrt(dist2);
    ds.d /= ds.dist;
    ds.pdf = 1.f;
    ds.delta = true;
    float cosTheta;
    if (!rasterOf(-ds.d, ds.raster, cosTheta)) return Spectrum(0.f);
    if (ds.dist * cosTheta < nearClip_ || ds.dist * cosTheta > farClip_) return Spectrum(0.f);
    // Like a point light: importance per solid angle (We cos) over the squared distance.
    return importance(cosTheta) * (cosTheta / dist2);
  }

  Spectrum evalWe(const Ray& ray, Point2* raster) const override {
    Point2 r;
    float cosTheta;
    if (!rasterOf(ray.d, r, cosTheta)) return Spectrum(0.f);
    if (raster) *raster = r;
    return importance(cosTheta);
  }

  void pdfWe(const Ray& ray, float& pdfPos, float& pdfDir) const override {
    Point2 r;
    float cosTheta;
    pdfPos = 1.f;
    pdfDir = rasterOf(ray.d, r, cosTheta) ? 1.f / (imagePlaneArea_ * cosTheta * cosTheta * cosTheta) : 0.f;
  }

  std::string toString() const override {
    std::ostringstream os;
    os << "perspective[fov=" << fov_ << ", film=" << film_->toString() << ", sampler=" << sampler_->toString() << "]";
    return os.str();
  }

 private:
  float tanX_ = 1.f, tanY_ = 1.f, imagePlaneArea_ = 4.f, fov_ = 90.f;
  float nearClip_ = 1e-2f, farClip_ = 1e4f;

 public:
  float nearClip() const override { return nearClip_; }
  float farClip() const override { return farClip_; }
  Vec3 forward_{0, 0, 1};
  Point3 position_{0.f};
};

}  // namespace

LP_REGISTER_BUILTIN(Sensor, "perspective", PerspectiveCamera, "Pinhole perspective camera (Mitsuba conventions: looks along +z, +x left).\n"
                    "- fov (float): field of view in degrees along fovAxis; or focalLength (string, 50mm, 35 mm equivalent on the diagonal)\n"
                    "- fovAxis (string, x): x, y, diagonal, smaller, larger\n"
                    "- nearClip (float, 0.01), farClip (float, 10000)\n"
                    "- toWorld (transform, identity): camera to world (Mitsuba's lookat convention)\n"
                    "- (film child, hdrfilm 768 x 576), (sampler child, independent with 4 samples)");

}  // namespace lp
