// plastic and roughdiffuse: sampling against pdf, weights, albedo, reciprocity.
#include "bsdf_helpers.h"
#include "core/bsdf/fresnel.h"

using namespace lp;
using namespace lptest;

namespace {

const float kCosines[] = {0.9f, 0.5f, 0.1f};
const TransportMode kModes[] = {TransportMode::Radiance, TransportMode::Importance};

void expectReciprocal(const BSDF& b) {
  const SurfaceInteraction si = makeTestInteraction();
  PCG32 rng(5, 5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 a = warp::squareToCosineHemisphere(Point2(rng.nextFloat(), rng.nextFloat()));
    const Vec3 c = warp::squareToCosineHemisphere(Point2(rng.nextFloat(), rng.nextFloat()));
    const Spectrum f1 = b.eval(si, a, c, TransportMode::Radiance), f2 = b.eval(si, c, a, TransportMode::Radiance);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f1[k], f2[k], 1e-5f * std::max(1.f, f1[k])) << b.toString();
  }
}

TEST(Plastic, ChiSquareWeightsReciprocity) {
  for (bool nonlinear : {false, true}) {
    Properties p;
    p.setBool("nonlinear", nonlinear);
    p.setColor("diffuseReflectance", Spectrum(0.8f, 0.4f, 0.1f));
    auto b = makeBSDF("plastic", p);
    for (float c : kCosines)
      for (TransportMode m : kModes) {
        expectChi2(*b, c, m);
        expectWeightsConsistent(*b, c, m);
      }
    expectReciprocal(*b);
  }
}

TEST(Plastic, AlbedoMatchesTheLayerModel) {
  const Spectrum rho(0.8f, 0.4f, 0.1f);
  const float eta = 1.49f / 1.00028f;
  const float fdrInt = fresnelDiffuseReflectance(1.f / eta);
  for (bool nonlinear : {false, true}) {
    Properties p;
    p.setBool("nonlinear", nonlinear);
    p.setColor("diffuseReflectance", rho);
    auto b = makeBSDF("plastic", p);
    for (float c : kCosines) {
      const float Fi = fresnelDielectric(c, eta);
      // Diffuse part: (1 - Fi) rho when linear; (1 - Fi) rho (1 - Fdr) / (1 - rho Fdr) when not.
      for (int k = 0; k < 3; ++k) {
        const float diffuse = nonlinear ? (1.f - Fi) * rho[k] * (1.f - fdrInt) / (1.f - rho[k] * fdrInt) : (1.f - Fi) * rho[k];
        const AlbedoEstimate smooth = uniformAlbedo(*b, c, TransportMode::Radiance, 200000);
        EXPECT_NEAR(smooth.mean[k], diffuse, 4.f * smooth.stdError[k] + 1e-4f) << "cos " << c;
        const AlbedoEstimate all = sampledAlbedo(*b, c, TransportMode::Radiance, 200000);
        EXPECT_NEAR(all.mean[k], diffuse + Fi, 4.f * all.stdError[k] + 1e-4f) << "cos " << c;
        EXPECT_LE(all.mean[k], 1.f + 4.f * all.stdError[k]);
      }
    }
  }
}

TEST(Plastic, SpecularSampleIsTheMirrorWithFresnelWeight) {
  auto b = makeBSDF("plastic");
  const Vec3 wi = directionFromCos(0.3f, 0.4f);
  BSDFSample s;
  ASSERT_TRUE(b->sample(makeTestInteraction(), wi, 0.f, Point2(0.5f), TransportMode::Radiance, s));
  ASSERT_EQ(s.sampledLobe, uint32_t(BSDFFlag::DeltaReflection));
  EXPECT_NEAR(s.wo.x, -wi.x, 1e-6f);
  EXPECT_NEAR(s.wo.z, wi.z, 1e-6f);
  // Selection probability times weight is the Fresnel term: estimate the probability.
  PCG32 rng(3, 1);
  int specular = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    BSDFSample t;
    b->sample(makeTestInteraction(), wi, rng.nextFloat(), Point2(0.5f), TransportMode::Radiance, t);
    specular += t.isDelta();
  }
  const double p = double(specular) / n;
  EXPECT_NEAR(p * s.weight.x, fresnelDielectric(0.3f, 1.49f / 1.00028f), 4.0 * std::sqrt(p * (1 - p) / n) * s.weight.x);
}

TEST(RoughDiffuse, ChiSquareWeightsReciprocity) {
  for (bool fast : {false, true})
    for (float alpha : {0.05f, 0.3f, 1.f}) {
      Properties p;
      p.setFloat("alpha", alpha);
      p.setBool("useFastApprox", fast);
      auto b = makeBSDF("roughdiffuse", p);
      for (float c : kCosines)
        for (TransportMode m : kModes) {
          expectChi2(*b, c, m, 100000);
          expectWeightsConsistent(*b, c, m);
        }
      expectReciprocal(*b);
    }
}

TEST(RoughDiffuse, LimitsAndBackscatter) {
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 n(0, 0, 1);
  // alpha = 0 is Lambertian.
  Properties smooth;
  smooth.setFloat("alpha", 0.0);
  smooth.setFloat("reflectance", 0.6);
  auto lambert = makeBSDF("roughdiffuse", smooth);
  EXPECT_NEAR(lambert->eval(si, directionFromCos(0.3f, 1.f), directionFromCos(0.8f, 2.f), TransportMode::Radiance).x,
              0.6f * InvPi, 1e-6f);
  // At normal incidence and exitance only C1 and the inter-reflection term remain.
  Properties rough;
  rough.setFloat("alpha", 0.5);
  rough.setFloat("reflectance", 0.6);
  auto b = makeBSDF("roughdiffuse", rough);
  const float s2 = 0.125f;  // sigma^2 = (0.5 / sqrt 2)^2
  const float expected = 0.6f * InvPi * (1.f - 0.5f * s2 / (s2 + 0.33f)) + 0.36f * InvPi * 0.17f * s2 / (s2 + 0.13f);
  EXPECT_NEAR(b->eval(si, n, n, TransportMode::Radiance).x, expected, 1e-6f);
  // Rough surfaces scatter back towards the light more than forwards (the V-cavity effect).
  const Vec3 wi = directionFromCos(0.3f, 0.f);
  const Spectrum back = b->eval(si, wi, wi, TransportMode::Radiance);
  const Spectrum forward = b->eval(si, wi, Vec3(-wi.x, -wi.y, wi.z), TransportMode::Radiance);
  EXPECT_GT(back.x, 1.5f * forward.x);
}

TEST(RoughDiffuse, EnergyAtMostOne) {
  for (bool fast : {false, true})
    for (float alpha : {0.2f, 0.5f, 1.f}) {
      Properties p;
      p.setFloat("alpha", alpha);
      p.setFloat("reflectance", 1.0);
      p.setBool("useFastApprox", fast);
      auto b = makeBSDF("roughdiffuse", p);
      for (float c : kCosines) {
        const AlbedoEstimate e = uniformAlbedo(*b, c, TransportMode::Radiance, 200000);
        // The published Oren-Nayar model is not exactly energy conserving: at grazing incidence
        // (cos 0.1) with rho = 1 it reflects up to about 2% more than it receives. Derived in
        // oren_nayar_albedo_test.cpp: the qualitative (fast) model's albedo in closed form, at
        // most 1.0152 for any roughness and angle (1.0095 here at alpha 0.2, cos 0.1); the full
        // model by quadrature, 1.0175 (alpha 0.2) and 1.0207 (alpha 0.5) at cos 0.1. The full
        // model also exceeds 1 slightly away from grazing (1.0017 at alpha 0.2, cos 0.5), which
        // the bound of 1 below passes only within its 4-sigma margin.
        const float bound = c < 0.2f ? 1.03f : 1.f;
        EXPECT_LE(e.mean.x, bound + 4.f * e.stdError.x) << b->toString() << " cos " << c;
        EXPECT_GT(e.mean.x, 0.5f) << b->toString() << " cos " << c;
      }
    }
}

}  // namespace
