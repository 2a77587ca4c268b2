// Fresnel terms and named optical constants (core/bsdf/fresnel.h, core/bsdf/ior.h).
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "stat/common/fresnel_reference.h"
#include <gtest/gtest.h>

using namespace lp;
namespace fresnelref = lptest::fresnelref;

namespace {

TEST(Fresnel, DielectricNormalIncidenceAndSnell) {
  float cosT = 0.f;
  // ((n - 1) / (n + 1))^2 at normal incidence.
  EXPECT_NEAR(fresnelDielectric(1.f, 1.5f, cosT), 0.04f, 1e-6f);
  EXPECT_NEAR(cosT, -1.f, 1e-6f);
  // From inside at 60 degrees the critical angle (41.8 degrees) is exceeded: total reflection.
  EXPECT_EQ(fresnelDielectric(-0.5f, 1.5f, cosT), 1.f);
  EXPECT_EQ(cosT, 0.f);
  // Snell's law: sin(theta_t) = sin(theta_i) / 1.5, and the refracted direction obeys it.
  const float cosI = 0.6f;
  const float F = fresnelDielectric(cosI, 1.5f, cosT);
  EXPECT_NEAR(cosT, -std::sqrt(1.f - (1.f - cosI * cosI) / 2.25f), 1e-6f);
  const Vec3 wi(0.8f, 0.f, 0.6f);
  const Vec3 wt = refract(wi, cosT, 1.5f);
  EXPECT_NEAR(glm::length(wt), 1.f, 1e-6f);
  EXPECT_NEAR(wt.x, -0.8f / 1.5f, 1e-6f);
  // Reciprocity of the Fresnel term: the same value seen from the transmitted side.
  float back;
  EXPECT_NEAR(fresnelDielectric(cosT, 1.5f, back), F, 1e-6f);
  EXPECT_NEAR(back, cosI, 1e-6f);
  EXPECT_EQ(reflect(wi), Vec3(-0.8f, 0.f, 0.6f));
}

TEST(Fresnel, ConductorLimits) {
  // k = 0 reduces to the dielectric formula.
  for (float c : {1.f, 0.7f, 0.3f, 0.05f}) {
    EXPECT_NEAR(fresnelConductor(c, Spectrum(1.5f), Spectrum(0.f)).x, fresnelDielectric(c, 1.5f), 1e-5f);
  }
  // Normal incidence: ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
  const Spectrum f = fresnelConductor(1.f, Spectrum(0.2f), Spectrum(3.f));
  EXPECT_NEAR(f.x, (0.64f + 9.f) / (1.44f + 9.f), 1e-5f);
  // eta 0, k 1 is a perfect mirror; grazing incidence reflects everything.
  for (float c : {1.f, 0.5f, 0.01f}) EXPECT_NEAR(fresnelConductor(c, Spectrum(0.f), Spectrum(1.f)).y, 1.f, 1e-6f);
  EXPECT_NEAR(fresnelConductor(0.f, Spectrum(0.2f), Spectrum(3.f)).z, 1.f, 1e-6f);
}

TEST(Fresnel, DiffuseReflectance) {
  // Independent check: midpoint rule with many points on int_0^1 F(mu) 2 mu dmu.
  for (float eta : {1.33f, 1.5f, 1.f / 1.5f, 2.4f}) {
    double sum = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const float mu = (i + 0.5f) / n;
      sum += fresnelDielectric(mu, eta) * 2.0 * mu / n;
    }
    EXPECT_NEAR(fresnelDiffuseReflectance(eta), sum, 2e-5) << "eta " << eta;
  }
  // Energy balance of an interface: 1 - Fdr(1/eta) = (1 - Fdr(eta)) / eta^2 (light entering from
  // outside spreads over a cone of directions inside, then escapes with the internal Fdr).
  const float eta = 1.5f;
  EXPECT_NEAR(1.f - fresnelDiffuseReflectance(1.f / eta), (1.f - fresnelDiffuseReflectance(eta)) / (eta * eta), 1e-4f);
  EXPECT_EQ(fresnelDiffuseReflectance(1.f), 0.f);
}

TEST(IOR, NamesNumbersAndErrors) {
  Properties props;
  props.setString("intIOR", "water");
  props.setFloat("extIOR", 1.2);
  EXPECT_NEAR(lookupIOR(props, "intIOR", "bk7"), 1.333f, 1e-6f);
  EXPECT_NEAR(lookupIOR(props, "extIOR", "air"), 1.2f, 1e-6f);
  EXPECT_NEAR(lookupIOR(props, "missing", "bk7"), 1.5046f, 1e-6f);
  EXPECT_NEAR(lookupIOR(props, "missing", "polypropylene"), 1.49f, 1e-6f);
  props.setString("bad", "unobtainium");
  try {
    lookupIOR(props, "bad", "air");
    FAIL() << "no error for an unknown IOR name";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("diamond"), std::string::npos) << e.what();
  }
}

TEST(IOR, Conductors) {
  Spectrum eta, k;
  ASSERT_TRUE(lookupConductor("none", eta, k));
  EXPECT_NEAR(fresnelConductor(0.4f, eta, k).x, 1.f, 1e-6f);
  ASSERT_TRUE(lookupConductor("Cu", eta, k));
  // Copper reflects red far more than blue at normal incidence.
  const Spectrum f = fresnelConductor(1.f, eta, k);
  EXPECT_GT(f.x, 0.8f);
  EXPECT_LT(f.z, 0.65f);
  EXPECT_FALSE(lookupConductor("Unobtainium", eta, k));
}

// Oblique incidence, against the reference forms of stat/common/fresnel_reference.h (written from
// the textbooks, not from fresnel.cpp). Tolerance 1e-5 absolute: the code computes in double and
// rounds to float (relative 6e-8), and the float input cosine carries a relative error of 6e-8
// that dF/dcos (below 3 away from grazing) turns into less than 2e-7; 1e-5 leaves a margin of 50
// while a wrong polarisation term is off by 1e-3 or more.
constexpr double kFresnelTolerance = 1e-5;
constexpr double kDegree = 3.14159265358979323846 / 180.0;
double sq(double x) { return x * x; }

// At Brewster's angle tan(theta_B) = n the reflected p-wave vanishes (Hecht sec. 4.6.3), and since
// theta_i + theta_t = 90 degrees there, Rs = sin^2(theta_B - theta_t) = cos^2(2 theta_B) =
// ((n^2 - 1) / (n^2 + 1))^2: the unpolarised reflectance is half of that.
// Broken variant this rejects: rp written with the cosines swapped, (n cosT - cosI) / (n cosT +
// cosI) = -rs. It agrees at normal incidence, with Snell's law, total reflection and reciprocity
// (only ConductorLimits' k = 0 comparison saw it); the Brewster check printed
// "fresnelDielectric(cos theta_B) is 0.147929, expected 0.0739645 (n 1.5)".
TEST(Fresnel, BrewsterAngleReflectsOnlyTheSWave) {
  for (double n : {1.5, 1.333, 2.4}) {
    for (bool fromInside : {false, true}) {
      const double rel = fromInside ? 1.0 / n : n;  // far side over incident side
      const double thetaB = std::atan(rel);
      const fresnelref::Reflectance ref = fresnelref::bySnellAngles(thetaB, rel);
      ASSERT_LT(ref.p, 1e-20) << "the reference itself: no p reflection at Brewster's angle";
      const double halfRs = 0.5 * sq((rel * rel - 1.0) / (rel * rel + 1.0));
      ASSERT_NEAR(ref.unpolarised(), halfRs, 1e-15);
      const float cosB = float(std::cos(thetaB));
      const float F = fresnelDielectric(fromInside ? -cosB : cosB, float(n));
      EXPECT_NEAR(F, halfRs, kFresnelTolerance)
          << "fresnelDielectric(cos theta_B) is " << F << ", expected " << halfRs << " (n " << n
          << (fromInside ? ", from inside)" : ")");
      // A conductor with k = 0 is the same dielectric interface.
      if (!fromInside) {
        EXPECT_NEAR(fresnelConductor(cosB, Spectrum(float(n)), Spectrum(0.f)).x, halfRs, kFresnelTolerance) << n;
      }
    }
  }
}

// n = 1.5 at 0, 30, 45, 60 and 80 degrees from outside, and from inside below and beyond the
// critical angle (41.81 degrees). The rounded values (the reference's, to five places) are the
// familiar ones for crown glass (4% at normal incidence, 5% at 45 degrees) and guard the
// reference itself.
TEST(Fresnel, DielectricAtObliqueAngles) {
  const double n = 1.5;
  struct Row {
    double degrees, rounded;
  };
  const Row outside[] = {{0, 0.04}, {30, 0.04152}, {45, 0.05024}, {60, 0.08919}, {80, 0.38770}};
  for (const Row& row : outside) {
    const double theta = row.degrees * kDegree;
    const double ref = row.degrees == 0 ? sq((n - 1) / (n + 1)) : fresnelref::bySnellAngles(theta, n).unpolarised();
    ASSERT_NEAR(fresnelref::byAmplitudes(std::cos(theta), n).unpolarised(), ref, 1e-14) << row.degrees;
    ASSERT_NEAR(ref, row.rounded, 5e-6) << row.degrees;
    float cosT = 0.f;
    EXPECT_NEAR(fresnelDielectric(float(std::cos(theta)), float(n), cosT), ref, kFresnelTolerance) << row.degrees;
    EXPECT_NEAR(-cosT, std::sqrt(1.0 - sq(std::sin(theta) / n)), 1e-6) << row.degrees;
  }
  for (double degrees : {0.0, 20.0, 30.0, 40.0, 41.5, 42.0, 60.0, 85.0}) {
    const double theta = degrees * kDegree;
    const double ref = fresnelref::byAmplitudes(std::cos(theta), 1.0 / n).unpolarised();
    if (degrees > 0 && degrees < 41.8) {
      ASSERT_NEAR(fresnelref::bySnellAngles(theta, 1.0 / n).unpolarised(), ref, 1e-12);
    }
    if (degrees > 41.9) {
      ASSERT_NEAR(ref, 1.0, 1e-14) << "total internal reflection";
    }
    // Near the critical angle F changes fast (dF/dcos ~ 1 / sqrt(cos - cos_c)): the float
    // cosine's rounding is then the error, so compare at the float cosine the code receives.
    const float c = float(std::cos(theta));
    const double refAtFloat = fresnelref::byAmplitudes(double(c), 1.0 / n).unpolarised();
    EXPECT_NEAR(fresnelDielectric(-c, float(n)), refAtFloat, kFresnelTolerance) << "inside at " << degrees;
  }
}

// A conductor with the complex IORs of core/bsdf/ior.cpp (Johnson and Christy 1972, sampled at
// 610, 550 and 465 nm), at oblique angles, per channel, against the complex amplitudes.
// Broken variant this rejects: Schlick's approximation with the exact normal-incidence value,
// F0 + (1 - F0) (1 - cos)^5. It is exact at normal and at grazing incidence and for the perfect
// mirror "none" (only ConductorLimits' k = 0 comparison saw it); this test printed "Au channel 0
// at 30 degrees: 0.922783 but the complex Fresnel equations give 0.922309".
TEST(Fresnel, ConductorsWithTabulatedComplexIOR) {
  for (const char* name : {"Au", "Cu", "Al"}) {
    Spectrum eta, k;
    ASSERT_TRUE(lookupConductor(name, eta, k));
    for (double degrees : {0.0, 30.0, 45.0, 60.0, 75.0, 80.0, 88.0}) {
      const float c = float(std::cos(degrees * kDegree));
      const Spectrum F = fresnelConductor(c, eta, k);
      for (int ch = 0; ch < 3; ++ch) {
        const double ref = fresnelref::byAmplitudes(c, std::complex<double>(eta[ch], k[ch])).unpolarised();
        EXPECT_NEAR(F[ch], ref, kFresnelTolerance)
            << name << " channel " << ch << " at " << degrees << " degrees: " << F[ch]
            << " but the complex Fresnel equations give " << ref;
      }
    }
  }
}

}  // namespace
