// `disk`: Mitsuba's unit disk (radius 1 in the xy plane, normal +z), analytic under any
// affine toWorld (an affine map keeps uniform area sampling uniform).
#include "core/math/warp.h"
#include "core/plugin/builtin.h"
#include "core/shape/shape.h"

namespace lp {
namespace {

class DiskShape final : public Shape {
 public:
  explicit DiskShape(const Properties& props) {
    readCommon(props);
    toWorld_ = props.getTransform("toWorld", Transform());
    flip_ = props.getBool("flipNormals", false);
    center_ = toWorld_.point(Point3(0.f));
    axisU_ = toWorld_.vector(Vec3(1, 0, 0));
    axisV_ = toWorld_.vector(Vec3(0, 1, 0));
    const Vec3 c = glm::cross(axisU_, axisV_);
    area_ = Pi * glm::length(c);
    if (!(area_ > 0.f)) throw LoadError(props.location(), "disk: toWorld collapses the disk to zero area");
    normal_ = glm::normalize(c);
    if (flip_) normal_ = -normal_;
  }

  Geometry geometry() const override { return Geometry::Analytic; }

  void bounds(Point3& lo, Point3& hi) const override {
    const Vec3 ext = glm::abs(axisU_) + glm::abs(axisV_);
    lo = center_ - ext;
    hi = center_ + ext;
  }

  bool intersect(const Ray& ray, float& t, Point2& uv) const override {
    // In object space the disk is z = 0, x^2 + y^2 <= 1.
    const Mat4& inv = toWorld_.inverseMatrix();
    const Vec3 o = Vec3(inv * Vec4(ray.o, 1.f)), d = Vec3(inv * Vec4(ray.d, 0.f));
    if (d.z == 0.f) return false;
    const float hit = -o.z / d.z;
    if (!(hit > ray.tMin && hit < ray.tMax)) return false;
    const float x = o.x + hit * d.x, y = o.y + hit * d.y;
    if (x * x + y * y > 1.f) return false;
    t = hit;
    uv = Point2(x, y);
    return true;
  }

  void fillInteraction(const Ray& ray, float t, uint32_t, const Point2& b, SurfaceInteraction& si) const override {
    si.t = t;
    si.shape = this;
    si.primIndex = 0;
    si.p = toWorld_.point(Point3(b.x, b.y, 0.f));
    const float r = std::sqrt(b.x * b.x + b.y * b.y);
    float phi = std::atan2(b.y, b.x);
    if (phi < 0.f) phi += 2.f * Pi;
    si.uv = Point2(r, phi * Inv2Pi);
    si.dpdu = axisU_;
    si.dpdv = axisV_;
    si.ng = normal_;
    const Vec3 s = glm::normalize(axisU_ - normal_ * glm::dot(normal_, axisU_));
    si.shading = Frame(s, glm::cross(normal_, s), normal_);
    si.wi = si.toLocal(-ray.d);
  }

  float area() const override { return area_; }

  void samplePosition(const Point2& u, PositionSample& ps) const override {
    const Point2 d = warp::squareToUniformDisk(u);
    ps.p = toWorld_.point(Point3(d.x, d.y, 0.f));
    ps.n = normal_;
    ps.prim = 0;
    ps.b = d;  // the object-space point, as intersect() reports it (fillInteraction() makes uv (r, phi))
    ps.pdf = 1.f / area_;
  }

  std::string toString() const override { return "disk[area=" + std::to_string(area_) + (emitter_ ? ", emitter]" : "]"); }

 private:
  Transform toWorld_;
  Point3 center_;
  Vec3 axisU_, axisV_, normal_;
  float area_ = 0.f;
  bool flip_ = false;
};

}  // namespace

LP_REGISTER_BUILTIN(Shape, "disk", DiskShape, "Analytic unit disk in the xy plane, normal +z.\n- toWorld (transform, identity)\n- flipNormals (boolean, false)\n- (bsdf child, diffuse 0.5), (emitter child)");

}  // namespace lp
