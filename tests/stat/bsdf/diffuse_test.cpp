// diffuse and twosided: sampling, weights, energy, reciprocity.
#include "bsdf_helpers.h"

using namespace lp;
using namespace lptest;

namespace {

const float kCosines[] = {0.9f, 0.5f, 0.1f};
const TransportMode kModes[] = {TransportMode::Radiance, TransportMode::Importance};

TEST(Diffuse, ChiSquareAndWeights) {
  auto bsdf = makeBSDF("diffuse");
  for (float c : kCosines)
    for (TransportMode m : kModes) {
      expectChi2(*bsdf, c, m);
      expectWeightsConsistent(*bsdf, c, m);
    }
}

TEST(Diffuse, AlbedoEqualsReflectance) {
  Properties props;
  props.setColor("reflectance", Spectrum(0.2f, 0.5f, 0.8f));
  auto bsdf = makeBSDF("diffuse", props);
  for (float c : kCosines) {
    const AlbedoEstimate e = uniformAlbedo(*bsdf, c, TransportMode::Radiance, 400000);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(e.mean[i], (Spectrum(0.2f, 0.5f, 0.8f))[i], 4.f * e.stdError[i] + 1e-6f);
  }
}

TEST(Diffuse, BackSideIsBlack) {
  auto bsdf = makeBSDF("diffuse");
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 below = directionFromCos(-0.5f), above = directionFromCos(0.5f, 2.f);
  EXPECT_TRUE(isBlack(bsdf->eval(si, below, above, TransportMode::Radiance)));
  BSDFSample s;
  EXPECT_FALSE(bsdf->sample(si, below, 0.5f, Point2(0.3f, 0.6f), TransportMode::Radiance, s));
}

TEST(TwoSided, BothSidesSampleAndAgree) {
  Properties props;
  Properties inner;
  inner.setColor("reflectance", Spectrum(0.3f, 0.6f, 0.9f));
  props.addChild(std::const_pointer_cast<BSDF>(makeBSDF("diffuse", inner)));
  auto bsdf = makeBSDF("twosided", props);
  for (float c : {0.9f, 0.5f, 0.1f, -0.1f, -0.5f, -0.9f})
    for (TransportMode m : kModes) {
      expectChi2(*bsdf, c, m);
      expectWeightsConsistent(*bsdf, c, m);
    }
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 a = directionFromCos(0.7f, 0.2f), b = directionFromCos(0.4f, 2.5f);
  const Spectrum front = bsdf->eval(si, a, b, TransportMode::Radiance);
  const Spectrum back = bsdf->eval(si, -a, -b, TransportMode::Radiance);
  EXPECT_NEAR(front.y, 0.6f * InvPi, 1e-6f);
  EXPECT_NEAR(back.y, 0.6f * InvPi, 1e-6f);
  // No light passes from one side to the other.
  EXPECT_TRUE(isBlack(bsdf->eval(si, a, -b, TransportMode::Radiance)));
}

}  // namespace
