#include "core/accel/ray_offset.h"
#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstring>

namespace lp {

namespace {
// Constants of Waechter and Binder (RTG ch. 6, listing 6-1).
constexpr float kOrigin = 1.f / 32.f;
constexpr float kFloatScale = 1.f / 65536.f;
constexpr float kIntScale = 256.f;

std::atomic<float> offsetScale{1.f};

float shiftUlps(float v, int ulps) {
  int32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  bits += v < 0.f ? -ulps : ulps;
  float out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}
}  // namespace

void setRayOffsetScale(float largestCoordinate) {
  const float s = std::isfinite(largestCoordinate) ? largestCoordinate : 1.f;
  offsetScale.store(std::clamp(s, 1e-30f, 1.f), std::memory_order_relaxed);
}

Point3 offsetRayOrigin(const Point3& p, const Normal3& ngIn, const Vec3& d) {
  if (ngIn == Normal3(0.f)) return p;
  const Normal3 n = glm::dot(ngIn, d) < 0.f ? -ngIn : ngIn;
  const float scale = offsetScale.load(std::memory_order_relaxed);
  const float origin = kOrigin * scale, floatScale = kFloatScale * scale;
  Point3 out;
  for (int i = 0; i < 3; ++i) {
    const int ofi = int(kIntScale * n[i]);
    out[i] = std::abs(p[i]) < origin ? p[i] + floatScale * n[i] : shiftUlps(p[i], ofi);
  }
  return out;
}

Ray spawnRay(const SurfaceInteraction& si, const Vec3& d) {
  return Ray{offsetRayOrigin(si.p, si.ng, d), d, 0.f, Infinity};
}

namespace {
// The ray from the offset origin o to the offset target, stopped a hair before it.
Ray rayBetweenOffsets(const Point3& o, const Point3& target) {
  Vec3 d = target - o;
  const float dist = glm::length(d);
  if (!(dist > 0.f)) return Ray{o, Vec3(0, 0, 1), 0.f, 0.f};
  d /= dist;
  // Stop a hair before the (already offset) target.
  return Ray{o, d, 0.f, dist * (1.f - 1e-5f)};
}
}  // namespace

Ray spawnRayBetween(const Point3& p0, const Normal3& n0, const Point3& p1, const Normal3& n1) {
  const Vec3 d01 = p1 - p0;
  return rayBetweenOffsets(offsetRayOrigin(p0, n0, d01), offsetRayOrigin(p1, n1, -d01));
}

OffsetPoint::OffsetPoint(const Point3& p, const Normal3& ng)
    : p(p), front(offsetRayOrigin(p, ng, ng)), back(offsetRayOrigin(p, ng, -ng)), ng(ng) {}

Ray spawnRayBetween(const OffsetPoint& from, const OffsetPoint& to) {
  const Vec3 d01 = to.p - from.p;
  return rayBetweenOffsets(from.toward(d01), to.toward(-d01));
}

}  // namespace lp
