// `independent`: uniform random numbers from PCG32, one stream per pixel sample.
#include "core/plugin/builtin.h"
#include "core/math/rng.h"
#include "core/sampler/sampler.h"

namespace lp {
namespace {

class IndependentSampler final : public Sampler {
 public:
  explicit IndependentSampler(const Properties& props) {
    sampleCount_ = props.getInt32("sampleCount", 4);
    if (sampleCount_ <= 0) props.fail("sampleCount", "must be positive");
    // Negative seeds are refused as on the command line (--seed), not wrapped around.
    const int64_t seed = props.getInt("seed", 0);
    if (seed < 0) props.fail("seed", "must not be negative");
    seed_ = uint64_t(seed);
  }
  std::unique_ptr<Sampler> clone() const override { return std::make_unique<IndependentSampler>(*this); }
  void startPixelSample(const Vec2i& pixel, uint32_t index) override {
    rng_.seed(hashValues(uint32_t(pixel.x), uint32_t(pixel.y), seed_), hashValues(index, seed_, 0x5eedULL));
  }
  void startStream(uint64_t stream, uint64_t index) override {
    rng_.seed(hashValues(stream, 0xa11ce5ULL, seed_), hashValues(index, seed_, 0x57eaULL));
  }
  float next1D() override { return rng_.nextFloat(); }
  Point2 next2D() override {
    const float a = rng_.nextFloat();
    return {a, rng_.nextFloat()};
  }
  std::string toString() const override {
    return "independent[sampleCount=" + std::to_string(sampleCount_) + ", seed=" + std::to_string(seed_) + "]";
  }

 private:
  PCG32 rng_;
};

}  // namespace

LP_REGISTER_BUILTIN(Sampler, "independent", IndependentSampler,
                    "Independent uniform random numbers (PCG32), keyed by pixel, sample index and seed.\n"
                    "- sampleCount (integer, 4): samples per pixel\n"
                    "- seed (integer, 0): base seed; --seed overrides it");

}  // namespace lp
