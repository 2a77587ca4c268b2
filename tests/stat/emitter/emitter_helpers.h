// Helpers for the emitter tests: emitters built through the registry (area lights on a shape),
// chi-square samplers for sampleDirect() and sampleRay(), and the consistency checks every
// emitter must pass.
#pragma once
#include "common/scratch.h"
#include "core/emitter/emitter.h"
#include "core/math/rng.h"
#include "core/plugin/plugin.h"
#include "core/shape/shape.h"
#include "stat/common/chi2.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

namespace lptest {

// The Sidak correction counts the chi-square tests of one family; the binary runs two, each held
// to 1% family-wise: the area and point emitters (area_emitter_test.cpp 6, point_emitter_test.cpp 1)
// and the spot and environment emitters (spot_directional_test.cpp 1, environment_test.cpp 6,
// sunsky_test.cpp 2).
constexpr int kAreaAndPointChi2Tests = 7;
constexpr int kSpotAndEnvironmentChi2Tests = 9;

inline Chi2Options emitterChi2Options(uint64_t seed, int testsInFamily) {
  Chi2Options o;
  o.sampleCount = 200000;
  o.testCount = testsInFamily;
  o.seed = seed;
  return o;
}

inline std::shared_ptr<lp::Emitter> makeEmitter(const std::string& name, const lp::Properties& props,
                                                const lp::Point3& center = lp::Point3(1, 2, 3), float radius = 5.f) {
  auto obj = lp::PluginRegistry::instance().create(lp::ObjectKind::Emitter, name, props);
  auto emitter = std::dynamic_pointer_cast<lp::Emitter>(obj);
  if (!emitter) throw std::runtime_error(name + " did not create an emitter");
  emitter->setSceneBounds(center, radius);
  return emitter;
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

// A fresh folder per test process, removed again when the process exits.
inline std::string scratchDir() { return lptest::processScratchDir("emitter"); }

// sampleDirect() directions seen from `ref` against pdfDirect().
inline DirectionSampler directSampler(const lp::Emitter& e, const lp::Point3& ref) {
  DirectionSampler s;
  s.sample = [&e, ref](const lp::Point2& u, float, lp::Vec3& dir, bool& isDelta) {
    lp::EmitterDirectSample ds;
    // A sample carrying zero radiance (a black texel next to a bright one) is still a sample.
    e.sampleDirect(ref, u, ds);
    if (!(ds.pdf > 0.f) || !(glm::length(ds.d) > 0.f)) return false;
    dir = ds.d;
    isDelta = ds.delta;
    return true;
  };
  s.pdf = [&e, ref](const lp::Vec3& dir) {
    lp::EmitterDirectSample ds;
    ds.d = dir;
    ds.p = ref + 1e6f * dir;
    ds.n = -dir;
    ds.dist = lp::Infinity;
    return double(e.pdfDirect(ref, ds));
  };
  return s;
}

// sampleRay() directions against pdfRay()'s pdfDir; the position numbers come from their own
// generator.
inline DirectionSampler raySampler(const lp::Emitter& e, uint64_t seed) {
  auto rng = std::make_shared<lp::PCG32>(seed, 99);
  DirectionSampler s;
  s.sample = [&e, rng](const lp::Point2& u, float, lp::Vec3& dir, bool& isDelta) {
    lp::EmitterRaySample rs;
    const lp::Point2 uPos(rng->nextFloat(), rng->nextFloat());
    e.sampleRay(uPos, u, rs);
    if (!(rs.pdfDir > 0.f) || !(glm::length(rs.ray.d) > 0.f)) return false;
    dir = rs.ray.d;
    isDelta = false;
    return true;
  };
  s.pdf = [&e](const lp::Vec3& dir) {
    float pdfPos = 0.f, pdfDir = 0.f;
    e.pdfRay(lp::Point3(0.f), lp::Normal3(0.f), dir, pdfPos, pdfDir);
    return double(pdfDir);
  };
  return s;
}

inline void printChi2(const Chi2Result& r, const std::string& what) {
  std::printf("  %s: chi2 %.1f, dof %d, p-value %.3f (threshold %.2g), pdf integral %.5f\n", what.c_str(), r.statistic,
              r.degreesOfFreedom, r.pValue, r.threshold, r.pdfIntegral);
}

// Runs, prints and checks one chi-square test: it passes, the pdf integrates to 1 (2e-3) and
// almost every sample() call gives a direction. Returns the result for further checks.
inline Chi2Result expectChi2(const DirectionSampler& s, const Chi2Options& opts, const std::string& what) {
  const Chi2Result r = chi2Test(s, opts);
  printChi2(r, what);
  EXPECT_TRUE(r.passed) << what << "\n" << r.report;
  EXPECT_NEAR(r.pdfIntegral, 1.0, 2e-3) << what;
  EXPECT_LT(r.failedFraction, 1e-3) << what;
  return r;
}

// |a - b| within tol of the larger magnitude (computed in double).
inline bool relativelyClose(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b)) + 1e-30;
}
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

// For an emitter at infinity: every direct sample's value equals evalEnvironment(d) / pdfDirect
// and its pdf equals pdfDirect (relative 1e-4); the sample point lies beyond the scene.
inline void expectInfiniteDirectConsistent(const lp::Emitter& e, const lp::Point3& center, float radius) {
  lp::PCG32 rng(5, 6);
  int checked = 0;
  for (const lp::Point3& ref : {center, center + lp::Vec3(0.5f * radius, 0.f, 0.f), center - lp::Vec3(0, 0, radius)}) {
    for (int i = 0; i < 20000; ++i) {
      lp::EmitterDirectSample ds;
      const lp::Spectrum v = e.sampleDirect(ref, lp::Point2(rng.nextFloat(), rng.nextFloat()), ds);
      if (lp::isBlack(v)) continue;
      const float pdf = e.pdfDirect(ref, ds);
      ASSERT_TRUE(relativelyClose(ds.pdf, pdf, 1e-4f)) << ds.pdf << " vs " << pdf << " at d=" << str(ds.d);
      ASSERT_TRUE(relativelyClose(v, e.evalEnvironment(ds.d) / pdf, 1e-4f)) << str(v) << " d=" << str(ds.d);
      ASSERT_NEAR(glm::length(ds.d), 1.f, 1e-5f);
      ASSERT_FALSE(std::isfinite(ds.dist));
      ASSERT_GT(glm::length(ds.p - center), radius);
      ASSERT_FALSE(ds.delta);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50000);
}

// For an emitter at infinity: sampleRay() weights equal Le * cos / (pdfPos * pdfDir) with
// Le = evalEnvironment(-d) and cos = 1 (the disk faces the ray), pdfRay() reproduces both
// densities, pdfPos = 1 / (pi R^2), and origins lie on the disk of radius R at distance R
// beyond the centre, facing the scene.
inline void expectInfiniteRaysConsistent(const lp::Emitter& e, const lp::Point3& center, float radius) {
  lp::PCG32 rng(8, 9);
  for (int i = 0; i < 20000; ++i) {
    lp::EmitterRaySample rs;
    const lp::Spectrum w = e.sampleRay(lp::Point2(rng.nextFloat(), rng.nextFloat()),
                                       lp::Point2(rng.nextFloat(), rng.nextFloat()), rs);
    if (lp::isBlack(w)) continue;
    const lp::Vec3 d = rs.ray.d;
    ASSERT_NEAR(glm::length(d), 1.f, 1e-5f);
    EXPECT_NEAR(rs.pdfPos, 1.f / (lp::Pi * radius * radius), 1e-6f * rs.pdfPos);
    float pdfPos = 0.f, pdfDir = 0.f;
    e.pdfRay(rs.ray.o, rs.n, d, pdfPos, pdfDir);
    ASSERT_TRUE(relativelyClose(pdfPos, rs.pdfPos, 1e-5f));
    ASSERT_TRUE(relativelyClose(pdfDir, rs.pdfDir, 1e-4f)) << pdfDir << " vs " << rs.pdfDir;
    const float cosine = std::abs(glm::dot(rs.n, d));
    ASSERT_NEAR(cosine, 1.f, 1e-5f);
    const lp::Spectrum expected = e.evalEnvironment(-d) * cosine / (rs.pdfPos * rs.pdfDir);
    ASSERT_TRUE(relativelyClose(w, expected, 1e-4f)) << str(w) << " vs " << str(expected);
    const lp::Point3 diskCentre = center - radius * d;
    ASSERT_NEAR(glm::dot(rs.ray.o - diskCentre, d), 0.f, 1e-4f * radius);
    ASSERT_LE(glm::length(rs.ray.o - diskCentre), radius * (1.f + 1e-5f));
  }
}

}  // namespace lptest
