// Helpers for the area and point emitter tests: emitters built through the registry (area
// lights on a shape), and the chi-square options shared by this binary.
#pragma once
#include "core/emitter/emitter.h"
#include "core/math/rng.h"
#include "core/plugin/plugin.h"
#include "core/shape/shape.h"
#include "stat/common/chi2.h"
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

namespace lptest {

// Every chi-square test of this binary (for the Sidak correction): 4 direct, 2 emitted-ray
// tests of area lights, 1 of the point light.
constexpr int kCoreEmitterChi2Tests = 7;

inline Chi2Options coreEmitterChi2Options(uint64_t seed) {
  Chi2Options o;
  o.sampleCount = 200000;
  o.testCount = kCoreEmitterChi2Tests;
  o.seed = seed;
  return o;
}

// A shape with an area emitter of the given radiance; the shape keeps the emitter alive.
inline std::shared_ptr<lp::Shape> makeLitShape(const std::string& type, const lp::Transform& toWorld,
                                               const lp::Spectrum& radiance, float radius = 0.f) {
  lp::Properties ep("area");
  ep.setColor("radiance", radiance);
  auto emitter = lp::PluginRegistry::instance().create(lp::ObjectKind::Emitter, "area", ep);
  lp::Properties sp(type);
  sp.setTransform("toWorld", toWorld);
  if (radius > 0.f) sp.setFloat("radius", radius);
  sp.addChild(emitter);
  return std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, type, sp));
}

inline bool relativelyClose(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b)) + 1e-30; }
inline bool relativelyClose(const lp::Spectrum& a, const lp::Spectrum& b, double tol) {
  for (int c = 0; c < 3; ++c)
    if (!relativelyClose(a[c], b[c], tol)) return false;
  return true;
}

inline std::string str(const lp::Vec3& v) {
  std::ostringstream os;
  os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return os.str();
}

inline void printChi2(const Chi2Result& r, const std::string& what) {
  std::printf("  %s: chi2 %.1f, dof %d, p-value %.3f (threshold %.2g), pdf integral %.5f\n", what.c_str(), r.statistic,
              r.degreesOfFreedom, r.pValue, r.threshold, r.pdfIntegral);
}

}  // namespace lptest
