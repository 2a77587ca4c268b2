// `sphere`: an analytic sphere (exact area and silhouette, which matters for small bright
// sphere lights such as Veach's MIS scene). Direct sampling picks directions uniformly in the
// cone the sphere subtends (PBRT 3rd ed., 14.2.2).
#include <algorithm>
#include "core/math/warp.h"
#include "core/plugin/builtin.h"
#include "core/shape/shape.h"
#include <sstream>

namespace lp {
namespace {

class SphereShape final : public Shape {
 public:
  explicit SphereShape(const Properties& props) {
    readCommon(props);
    const Transform toWorld = props.getTransform("toWorld", Transform());
    center_ = toWorld.point(props.getPoint("center", Point3(0.f)));
    const float r = props.getFloat("radius", 1.f);
    if (!(r > 0.f)) props.fail("radius", "must be positive");
    const Vec3 scaled = toWorld.vector(Vec3(r, 0.f, 0.f));
    radius_ = glm::length(scaled);
    flip_ = props.getBool("flipNormals", false);
  }

  Geometry geometry() const override { return Geometry::Analytic; }

  void bounds(Point3& lo, Point3& hi) const override {
    lo = center_ - Vec3(radius_);
    hi = center_ + Vec3(radius_);
  }

  bool intersect(const Ray& ray, float& t, Point2& uv) const override {
    // Quadratic in double precision: |o + t d - c|^2 = r^2.
    const Vec3d o = Vec3d(ray.o) - Vec3d(center_), d = Vec3d(ray.d);
    const double a = glm::dot(d, d), b = 2.0 * glm::dot(o, d), c = glm::dot(o, o) - double(radius_) * radius_;
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    const double q = b < 0.0 ? -0.5 * (b - sq) : -0.5 * (b + sq);
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    double hit = t0;
    if (!(hit > ray.tMin && hit < ray.tMax)) hit = t1;
    if (!(hit > ray.tMin && hit < ray.tMax)) return false;
    t = float(hit);
    uv = Point2(0.f);
    return true;
  }

  void fillInteraction(const Ray& ray, float t, uint32_t, const Point2&, SurfaceInteraction& si) const override {
    si.t = t;
    si.shape = this;
    si.primIndex = 0;
    Vec3 local = glm::normalize(ray.at(t) - center_);
    si.p = center_ + radius_ * local;  // re-projected onto the surface
    const float phi = std::atan2(local.y, local.x);
    const float theta = std::acos(std::clamp(local.z, -1.f, 1.f));
    si.uv = Point2((phi < 0.f ? phi + 2.f * Pi : phi) * Inv2Pi, theta * InvPi);
    si.dpdu = Vec3(-local.y, local.x, 0.f) * (2.f * Pi * radius_);
    if (glm::dot(si.dpdu, si.dpdu) < 1e-12f) coordinateSystem(local, si.dpdu, si.dpdv);
    const Normal3 n = flip_ ? -local : local;
    si.ng = n;
    Vec3 s = glm::normalize(si.dpdu - n * glm::dot(n, si.dpdu));
    si.shading = Frame(s, glm::cross(n, s), n);
    si.dpdv = glm::cross(n, si.dpdu);
    si.wi = si.toLocal(-ray.d);
  }

  float area() const override { return 4.f * Pi * radius_ * radius_; }

  void samplePosition(const Point2& u, PositionSample& ps) const override {
    const Vec3 d = warp::squareToUniformSphere(u);
    ps.p = center_ + radius_ * d;
    ps.n = flip_ ? -d : d;
    ps.prim = 0;
    ps.b = Point2(0.f);  // as intersect(): fillInteraction() derives uv from the point
    ps.pdf = 1.f / area();
  }

  // The cone's height 1 - cos(theta_max) = sin^2 / (1 + cos), exact for a sphere of any
  // smallness (see warp.h); in double, since d^2 - r^2 loses r^2 in float when r << d.
  static double coneHeight(double radius2, double dist2) {
    const double sin2 = radius2 / dist2;
    return sin2 / (1.0 + std::sqrt(std::max(0.0, 1.0 - sin2)));
  }

  // Uniform in the cone the sphere subtends (PBRT 3rd ed., 14.2.2), the point found from the
  // sampled angles in double rather than by intersecting a float direction with the sphere: a
  // unit vector in float is off by ~1e-7 in length, which moves b^2 - (d^2 - r^2) by ~1e-7 d^2,
  // more than r^2 itself once r < ~1e-3 d, and pushed most samples to the silhouette. bdpt's
  // weights depend on where on the cap the point lies, so that made its image too bright (the
  // value, Le times the solid angle, does not).
  bool sampleDirect(const Point3& ref, const Point2& u, PositionSample& ps, float& pdfSolidAngle) const override {
    const glm::dvec3 toCenter = glm::dvec3(center_) - glm::dvec3(ref);
    const double dist2 = glm::dot(toCenter, toCenter), radius2 = double(radius_) * double(radius_);
    if (dist2 <= radius2 * 1.00001) return Shape::sampleDirect(ref, u, ps, pdfSolidAngle);
    const double dist = std::sqrt(dist2);
    const double h = coneHeight(radius2, dist2);
    const double oneMinusCos = double(u.x) * h, phi = 2.0 * double(Pi) * double(u.y);
    const double sin2 = oneMinusCos * (2.0 - oneMinusCos), cosTheta = 1.0 - oneMinusCos;
    const double sinTheta = std::sqrt(sin2);
    // The nearer intersection along the direction: t = d cos - sqrt(r^2 - d^2 sin^2). With w the
    // axis from ref to the centre, the point relative to the centre is t dir - d w: its part
    // along w, t cos - d = -(d sin^2 + cos sqrt(...)), is formed without cancellation.
    const double root = std::sqrt(std::max(0.0, radius2 - dist2 * sin2));
    const double t = dist * cosTheta - root;
    const glm::dvec3 w = toCenter / dist;
    glm::dvec3 a = std::abs(w.x) > 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
    a = glm::normalize(glm::cross(w, a));
    const glm::dvec3 b = glm::cross(w, a);
    const glm::dvec3 rel = t * sinTheta * (std::cos(phi) * a + std::sin(phi) * b) - (dist * sin2 + cosTheta * root) * w;
    const Vec3 local(glm::normalize(rel));
    ps.p = center_ + radius_ * local;
    ps.n = flip_ ? -local : local;
    ps.prim = 0;
    ps.b = Point2(0.f);
    ps.pdf = 1.f / area();
    pdfSolidAngle = warp::uniformConeOfHeightPdf(float(h));
    return std::isfinite(pdfSolidAngle) && pdfSolidAngle > 0.f;
  }

  float pdfDirect(const Point3& ref, const Point3& p, const Normal3& n) const override {
    const glm::dvec3 toCenter = glm::dvec3(center_) - glm::dvec3(ref);
    const double dist2 = glm::dot(toCenter, toCenter), radius2 = double(radius_) * double(radius_);
    if (dist2 <= radius2 * 1.00001) return Shape::pdfDirect(ref, p, n);
    return warp::uniformConeOfHeightPdf(float(coneHeight(radius2, dist2)));
  }

  std::string toString() const override {
    std::ostringstream os;
    os << "sphere[center=(" << center_.x << ", " << center_.y << ", " << center_.z << "), radius=" << radius_
       << (emitter_ ? ", emitter" : "") << "]";
    return os.str();
  }

 private:
  Point3 center_{0.f};
  float radius_ = 1.f;
  bool flip_ = false;
};

}  // namespace

LP_REGISTER_BUILTIN(Shape, "sphere", SphereShape, "Analytic sphere (exact area; direct sampling of the visible cone).\n- center (point, 0 0 0), radius (float, 1)\n- toWorld (transform): applied to center and radius (uniform scale only)\n- flipNormals (boolean, false): normals point inwards\n- (bsdf child, diffuse 0.5), (emitter child)");

}  // namespace lp
