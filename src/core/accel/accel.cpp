#include "core/accel/accel.h"
#include "core/error.h"
#include "core/shape/shape.h"
#include "core/stats.h"
#include <embree3/rtcore.h>
#include <cstdio>
#include <string>

namespace lp {

namespace {

void embreeError(void*, RTCError code, const char* message) {
  // Called from inside Embree (C code): never throw through it; report and let the caller's
  // checks fail (out of memory or a programming error).
  std::fprintf(stderr, "Embree error %d: %s\n", int(code), message ? message : "");
}

// User-geometry callbacks for analytic shapes (sphere, disk). Single-ray queries call them with
// N = 1; the stream query (occluded with many rays) may hand them packets of N rays in
// Embree's structure-of-arrays layout, read through the RTCRayN accessors.
void analyticBounds(const RTCBoundsFunctionArguments* args) {
  const Shape* shape = static_cast<const Shape*>(args->geometryUserPtr);
  Point3 lo, hi;
  shape->bounds(lo, hi);
  args->bounds_o->lower_x = lo.x;
  args->bounds_o->lower_y = lo.y;
  args->bounds_o->lower_z = lo.z;
  args->bounds_o->upper_x = hi.x;
  args->bounds_o->upper_y = hi.y;
  args->bounds_o->upper_z = hi.z;
}

void analyticIntersect(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  RTCRayHit* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const Shape* shape = static_cast<const Shape*>(args->geometryUserPtr);
  Ray ray{{rh->ray.org_x, rh->ray.org_y, rh->ray.org_z}, {rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z}, rh->ray.tnear, rh->ray.tfar};
  float t;
  Point2 uv;
  if (!shape->intersect(ray, t, uv)) return;
  rh->ray.tfar = t;
  rh->hit.u = uv.x;
  rh->hit.v = uv.y;
  rh->hit.primID = args->primID;
  rh->hit.geomID = args->geomID;
  rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

void analyticOccluded(const RTCOccludedFunctionNArguments* args) {
  const Shape* shape = static_cast<const Shape*>(args->geometryUserPtr);
  const unsigned N = args->N;
  RTCRayN* rays = args->ray;
  for (unsigned i = 0; i < N; ++i) {
    if (!args->valid[i]) continue;
    Ray ray{{RTCRayN_org_x(rays, N, i), RTCRayN_org_y(rays, N, i), RTCRayN_org_z(rays, N, i)},
            {RTCRayN_dir_x(rays, N, i), RTCRayN_dir_y(rays, N, i), RTCRayN_dir_z(rays, N, i)},
            RTCRayN_tnear(rays, N, i),
            RTCRayN_tfar(rays, N, i)};
    float t;
    Point2 uv;
    if (shape->intersect(ray, t, uv)) RTCRayN_tfar(rays, N, i) = -Infinity;  // Embree's "occluded" marker
  }
}

}  // namespace

struct Accel::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

Accel::Accel(const std::vector<std::shared_ptr<Shape>>& shapes) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=0");
  if (!impl_->device) throw std::runtime_error("cannot create the Embree device");
  rtcSetDeviceErrorFunction(impl_->device, embreeError, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  // Medium (Embree's default: no spatial splits) builds in half the time of high (0.10 s
  // instead of 0.21 s on veach-ajar, 0.11 s instead of 0.27 s on living-room-2), and rendered
  // as fast: bdpt render time medium / high, medians of 6 pairs in turn, 0.96 veach-ajar,
  // 1.005 living-room-2, 0.98 dining-room (docs/performance.md).
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_MEDIUM);
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Shape* shape = shapes[i].get();
    RTCGeometry geom;
    if (shape->geometry() == Shape::Geometry::Triangles) {
      const TriangleMesh& m = *shape->mesh();
      geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            3 * sizeof(float), m.positions.size()));
      for (size_t k = 0; k < m.positions.size(); ++k) {
        v[3 * k] = m.positions[k].x;
        v[3 * k + 1] = m.positions[k].y;
        v[3 * k + 2] = m.positions[k].z;
      }
      auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(uint32_t), m.triangleCount()));
      std::copy(m.indices.begin(), m.indices.end(), idx);
    } else {
      geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(geom, 1);
      rtcSetGeometryUserData(geom, const_cast<Shape*>(shape));
      rtcSetGeometryBoundsFunction(geom, analyticBounds, nullptr);
      rtcSetGeometryIntersectFunction(geom, analyticIntersect);
      rtcSetGeometryOccludedFunction(geom, analyticOccluded);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, unsigned(i));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
}

Accel::~Accel() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

bool Accel::intersect(const Ray& ray, RayHit& hit) const {
  ++threadCounters().rays;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = ray.o.x;
  rh.ray.org_y = ray.o.y;
  rh.ray.org_z = ray.o.z;
  rh.ray.dir_x = ray.d.x;
  rh.ray.dir_y = ray.d.y;
  rh.ray.dir_z = ray.d.z;
  rh.ray.tnear = ray.tMin;
  rh.ray.tfar = ray.tMax;
  rh.ray.time = 0.f;
  rh.ray.mask = 0xFFFFFFFFu;  // Debian's Embree is built with ray masks on
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.shapeIndex = rh.hit.geomID;
  hit.primIndex = rh.hit.primID;
  hit.b = Point2(rh.hit.u, rh.hit.v);
  return true;
}

bool Accel::occluded(const Ray& ray) const {
  ++threadCounters().shadowRays;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = ray.o.x;
  r.org_y = ray.o.y;
  r.org_z = ray.o.z;
  r.dir_x = ray.d.x;
  r.dir_y = ray.d.y;
  r.dir_z = ray.d.z;
  r.tnear = ray.tMin;
  r.tfar = ray.tMax;
  r.time = 0.f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.f;
}

void Accel::occluded(const Ray* rays, size_t n, uint8_t* blocked) const {
  threadCounters().shadowRays += n;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  thread_local std::vector<RTCRay> stream;
  stream.resize(n);
  for (size_t i = 0; i < n; ++i) {
    RTCRay& r = stream[i];
    r.org_x = rays[i].o.x;
    r.org_y = rays[i].o.y;
    r.org_z = rays[i].o.z;
    r.dir_x = rays[i].d.x;
    r.dir_y = rays[i].d.y;
    r.dir_z = rays[i].d.z;
    r.tnear = rays[i].tMin;
    r.tfar = rays[i].tMax;
    r.time = 0.f;
    r.mask = 0xFFFFFFFFu;
    r.id = unsigned(i);
    r.flags = 0;
  }
  if (n > 0) rtcOccluded1M(impl_->scene, &ctx, stream.data(), unsigned(n), sizeof(RTCRay));
  for (size_t i = 0; i < n; ++i) blocked[i] = stream[i].tfar < 0.f ? 1 : 0;
}

}  // namespace lp
