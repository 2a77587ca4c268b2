// Basic vector, point and colour types. GLM provides the arithmetic; lightpath names the roles.
#pragma once
#include <glm/glm.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lp {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using Point2 = glm::vec2;
using Point3 = glm::vec3;
using Normal3 = glm::vec3;
using Vec2i = glm::ivec2;
using Vec3d = glm::dvec3;
using Mat4 = glm::mat4;
// Linear RGB radiance or reflectance. A plain vec3 keeps the arithmetic free; the name says the role.
using Spectrum = glm::vec3;

constexpr float Pi = 3.14159265358979323846f;
constexpr float InvPi = 0.31830988618379067154f;
constexpr float Inv2Pi = 0.15915494309189533577f;
constexpr float Inv4Pi = 0.07957747154594766788f;
constexpr float Infinity = std::numeric_limits<float>::infinity();
constexpr float OneMinusEpsilon = 0x1.fffffep-1f;

inline float sqr(float x) { return x * x; }
inline float safeSqrt(float x) { return std::sqrt(std::max(0.f, x)); }
inline float clamp01(float x) { return std::min(1.f, std::max(0.f, x)); }
inline float lerp(float t, float a, float b) { return (1 - t) * a + t * b; }

// Rec. 709 / sRGB luminance weights (ITU-R BT.709).
inline float luminance(const Spectrum& s) { return 0.212671f * s.x + 0.715160f * s.y + 0.072169f * s.z; }
inline bool isBlack(const Spectrum& s) { return s.x == 0.f && s.y == 0.f && s.z == 0.f; }
inline float maxComponent(const Spectrum& s) { return std::max(s.x, std::max(s.y, s.z)); }
inline bool isFinite(const Spectrum& s) { return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z); }
inline bool isValidRadiance(const Spectrum& s) { return isFinite(s) && s.x >= 0.f && s.y >= 0.f && s.z >= 0.f; }

inline float absDot(const Vec3& a, const Vec3& b) { return std::abs(glm::dot(a, b)); }

struct Ray {
  Point3 o{0.f};
  Vec3 d{0.f, 0.f, 1.f};
  float tMin = 0.f;
  float tMax = Infinity;
  Point3 at(float t) const { return o + t * d; }
};

}  // namespace lp
