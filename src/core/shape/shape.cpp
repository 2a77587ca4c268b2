#include "core/shape/shape.h"
#include "core/bsdf/bsdf.h"
#include "core/emitter/emitter.h"
#include "core/math/warp.h"
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <sstream>

namespace lp {

void Shape::readCommon(const Properties& props) {
  name_ = props.id();
  auto bsdfs = props.children(ObjectKind::BSDF);
  if (bsdfs.size() > 1) throw LoadError(props.location(), "a shape can have only one BSDF");
  if (!bsdfs.empty()) bsdf_ = std::dynamic_pointer_cast<const BSDF>(bsdfs[0]);
  auto emitters = props.children(ObjectKind::Emitter);
  if (emitters.size() > 1) throw LoadError(props.location(), "a shape can have only one emitter");
  if (!emitters.empty()) setEmitter(std::dynamic_pointer_cast<Emitter>(emitters[0]));
}

void Shape::setEmitter(std::shared_ptr<Emitter> e) {
  if (e && !e->isOnSurface())
    throw LoadError(std::string("only area emitters can be attached to a shape, not ") + e->toString());
  emitter_ = std::move(e);
  if (emitter_) emitter_->setShape(this);
}

bool Shape::sampleDirect(const Point3& ref, const Point2& u, PositionSample& ps, float& pdfSolidAngle) const {
  samplePosition(u, ps);
  Vec3 d = ps.p - ref;
  const float dist2 = glm::dot(d, d);
  if (dist2 <= 0.f) return false;
  d /= std::sqrt(dist2);
  const float cosLight = absDot(ps.n, d);
  if (cosLight <= 0.f) return false;
  pdfSolidAngle = ps.pdf * dist2 / cosLight;
  return std::isfinite(pdfSolidAngle);
}

float Shape::pdfDirect(const Point3& ref, const Point3& p, const Normal3& n) const {
  Vec3 d = p - ref;
  const float dist2 = glm::dot(d, d);
  const float cosLight = absDot(n, d) / std::sqrt(dist2);
  return cosLight > 0.f ? pdfPosition() * dist2 / cosLight : 0.f;
}

void Shape::interactionAt(const PositionSample& ps, SurfaceInteraction& si) const {
  // t = 0 on a ray that starts at p: shapes that re-project ray.at(t) (the sphere) get p itself.
  fillInteraction(Ray{ps.p, -ps.n, 0.f, Infinity}, 0.f, ps.prim, ps.b, si);
}

MeshShape::MeshShape(const Properties& props, TriangleMesh m, const std::string& typeName)
    : mesh_(std::move(m)), typeName_(typeName) {
  readCommon(props);
  const Transform toWorld = props.getTransform("toWorld", Transform());
  const bool faceNormals = props.getBool("faceNormals", false);
  flipNormals_ = props.getBool("flipNormals", false);
  const std::vector<Point3> objectPositions = mesh_.positions;
  for (auto& p : mesh_.positions) p = toWorld.point(p);
  if (faceNormals) mesh_.normals.clear();
  for (auto& n : mesh_.normals) {
    n = toWorld.normal(n);
    const float len = glm::length(n);
    n = len > 0.f ? n / len : Normal3(0.f);
  }
  // Areas from the edges mapped by toWorld's linear part, not from the world positions: a light
  // far smaller than its distance from the origin has its world corners rounded to float by a
  // part of its size, while its edge vectors keep float's relative precision (a 2e-5 square 4
  // units from the origin lit its room 0.19% dark, z = -3.2, and 0.08% after this; the stress
  // test SmallRectangleLight). Sampled points still lie on the stored triangles; what the area
  // sets is the light's power, area times radiance.
  std::vector<float> areas(mesh_.triangleCount());
  for (size_t i = 0; i < areas.size(); ++i) {
    const Point3& a = objectPositions[mesh_.indices[3 * i]];
    const Point3& b = objectPositions[mesh_.indices[3 * i + 1]];
    const Point3& c = objectPositions[mesh_.indices[3 * i + 2]];
    areas[i] = 0.5f * glm::length(glm::cross(toWorld.vector(b - a), toWorld.vector(c - a)));
  }
  triangleAreas_.build(areas);
  frames_.resize(mesh_.triangleCount());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, frames_.size(), 4096), [&](const auto& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) frames_[i] = frameOf(i);
  });
  area_ = float(triangleAreas_.total());
  // A file without a triangle of positive area was reported by its loader and is skipped
  // (empty()); triangles whose area is lost only here came from a degenerate toWorld.
  if (mesh_.triangleCount() > 0 && !(area_ > 0.f))
    throw LoadError(props.location(), typeName + " shape has no triangles with a positive area");
}

void MeshShape::bounds(Point3& lo, Point3& hi) const {
  lo = Point3(Infinity);
  hi = Point3(-Infinity);
  for (const auto& p : mesh_.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

MeshShape::TriangleFrame MeshShape::frameOf(size_t triangle) const {
  const uint32_t i0 = mesh_.indices[3 * triangle], i1 = mesh_.indices[3 * triangle + 1], i2 = mesh_.indices[3 * triangle + 2];
  const Point3 &p0 = mesh_.positions[i0], &p1 = mesh_.positions[i1], &p2 = mesh_.positions[i2];
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  TriangleFrame f;
  f.ng = glm::normalize(glm::cross(e1, e2));
  Point2 uv0(0, 0), uv1(1, 0), uv2(1, 1);
  if (!mesh_.uvs.empty()) {
    uv0 = mesh_.uvs[i0];
    uv1 = mesh_.uvs[i1];
    uv2 = mesh_.uvs[i2];
  }
  // Tangents from the uv parameterisation (PBRT 3rd ed., 3.6.2); a fallback basis when degenerate.
  const Vec2 duv1 = uv1 - uv0, duv2 = uv2 - uv0;
  const float det = duv1.x * duv2.y - duv1.y * duv2.x;
  if (std::abs(det) > 1e-12f) {
    const float inv = 1.f / det;
    f.dpdu = (duv2.y * e1 - duv1.y * e2) * inv;
    f.dpdv = (-duv2.x * e1 + duv1.x * e2) * inv;
  } else {
    coordinateSystem(f.ng, f.dpdu, f.dpdv);
  }
  return f;
}

void MeshShape::fillInteraction(const Ray& ray, float t, uint32_t prim, const Point2& b, SurfaceInteraction& si) const {
  const uint32_t i0 = mesh_.indices[3 * prim], i1 = mesh_.indices[3 * prim + 1], i2 = mesh_.indices[3 * prim + 2];
  const Point3 &p0 = mesh_.positions[i0], &p1 = mesh_.positions[i1], &p2 = mesh_.positions[i2];
  const TriangleFrame& frame = frames_[prim];
  const float b1 = b.x, b2 = b.y, b0 = 1.f - b1 - b2;
  si.t = t;
  si.shape = this;
  si.primIndex = prim;
  // Barycentric interpolation is more accurate on the surface than o + t d.
  si.p = b0 * p0 + b1 * p1 + b2 * p2;
  Normal3 ng = frame.ng;
  if (!mesh_.uvs.empty()) si.uv = b0 * mesh_.uvs[i0] + b1 * mesh_.uvs[i1] + b2 * mesh_.uvs[i2];
  else si.uv = b0 * Point2(0, 0) + b1 * Point2(1, 0) + b2 * Point2(1, 1);
  si.dpdu = frame.dpdu;
  si.dpdv = frame.dpdv;
  Normal3 ns = ng;
  if (!mesh_.normals.empty()) {
    ns = b0 * mesh_.normals[i0] + b1 * mesh_.normals[i1] + b2 * mesh_.normals[i2];
    const float len = glm::length(ns);
    ns = len > 0.f ? ns / len : ng;
  }
  if (flipNormals_) {
    ng = -ng;
    ns = -ns;
  }
  si.ng = ng;
  // Shading frame: normal ns, first tangent dpdu made orthogonal to it (Gram-Schmidt).
  Vec3 s = si.dpdu - ns * glm::dot(ns, si.dpdu);
  const float sl = glm::length(s);
  if (sl > 1e-12f && std::isfinite(sl)) {
    s /= sl;
    si.shading = Frame(s, glm::cross(ns, s), ns);
  } else {
    si.shading = Frame(ns);
  }
  si.wi = si.toLocal(-ray.d);
}

void MeshShape::samplePosition(const Point2& u, PositionSample& ps) const {
  float ux = u.x;
  const size_t tri = triangleAreas_.sampleReuse(ux);
  const Point2 w = warp::squareToUniformTriangle(Point2(ux, u.y));
  const uint32_t i0 = mesh_.indices[3 * tri], i1 = mesh_.indices[3 * tri + 1], i2 = mesh_.indices[3 * tri + 2];
  const Point3 &p0 = mesh_.positions[i0], &p1 = mesh_.positions[i1], &p2 = mesh_.positions[i2];
  // Embree's convention, which fillInteraction() reads: b = the weights of p1 and p2.
  ps.prim = uint32_t(tri);
  ps.b = Point2(w.y, 1.f - w.x - w.y);
  const float b1 = ps.b.x, b2 = ps.b.y, b0 = 1.f - b1 - b2;
  ps.p = b0 * p0 + b1 * p1 + b2 * p2;  // the same expression as fillInteraction()'s
  ps.n = frames_[tri].ng;  // fillInteraction()'s ng
  if (flipNormals_) ps.n = -ps.n;
  ps.pdf = 1.f / area_;
}

std::string MeshShape::toString() const {
  std::ostringstream os;
  os << typeName_ << "[" << (name_.empty() ? "" : "id=" + name_ + ", ") << mesh_.triangleCount()
     << " triangles, area=" << area_ << (emitter_ ? ", emitter" : "") << "]";
  return os.str();
}

}  // namespace lp
