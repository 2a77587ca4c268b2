// `sobol` (and `ldsampler`): a padded (0,2)-sequence with hash-based Owen scrambling.
// Every pair of dimensions takes the first two Sobol dimensions (van der Corput and its
// companion with generator x+1), scrambled and index-shuffled with seeds hashed from
// (pixel, dimension, seed), following Burley, "Practical Hash-based Owen Scrambling", JCGT 9(4),
// 2020. Any prefix of sampleCount points per pixel is well stratified in each 2D projection.
#include "core/math/rng.h"
#include "core/plugin/builtin.h"
#include "core/sampler/sampler.h"

namespace lp {
namespace {

uint32_t reverseBits(uint32_t x) {
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  return x;
}

// Burley 2020, section 3: a hash that only lets higher bits affect lower ones (in
// bit-reversed order), i.e. an Owen scramble when applied to reversed bits.
uint32_t laineKarrasPermutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

uint32_t nestedUniformScramble(uint32_t x, uint32_t seed) {
  return reverseBits(laineKarrasPermutation(reverseBits(x), seed));
}

// The second Sobol dimension: direction numbers v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1).
uint32_t sobolSecondDimension(uint32_t index) {
  uint32_t result = 0, v = 1u << 31;
  for (; index; index >>= 1, v ^= v >> 1)
    if (index & 1u) result ^= v;
  return result;
}

float toUnit(uint32_t bits) { return std::min(float(bits >> 8) * 0x1p-24f, OneMinusEpsilon); }

class SobolSampler final : public Sampler {
 public:
  explicit SobolSampler(const Properties& props) {
    sampleCount_ = props.getInt32("sampleCount", 4);
    if (sampleCount_ <= 0) props.fail("sampleCount", "must be positive");
    props.markRead("scramble");
    // Negative seeds are refused as on the command line (--seed), not wrapped around.
    const int64_t seed = props.getInt("seed", 0);
    if (seed < 0) props.fail("seed", "must not be negative");
    seed_ = uint64_t(seed);
  }
  std::unique_ptr<Sampler> clone() const override { return std::make_unique<SobolSampler>(*this); }
  void startPixelSample(const Vec2i& pixel, uint32_t index) override {
    key_ = hashValues(uint32_t(pixel.x), uint32_t(pixel.y), seed_);
    index_ = index;
    dimension_ = 0;
  }
  void startStream(uint64_t stream, uint64_t index) override {
    // The low 32 bits are the point's index in the sequence; the high ones (the importance
    // cache puts the pass there) pick another scramble, so each pass draws new points.
    key_ = hashValues(stream, 0x5eed5eedULL, seed_, index >> 32);
    index_ = uint32_t(index);
    dimension_ = 0;
  }
  float next1D() override {
    const uint64_t h = hashValues(key_, dimension_++);
    const uint32_t i = nestedUniformScramble(index_, uint32_t(h));
    return toUnit(nestedUniformScramble(reverseBits(i), uint32_t(h >> 32)));
  }
  Point2 next2D() override {
    const uint64_t h = hashValues(key_, dimension_++);
    const uint32_t i = nestedUniformScramble(index_, uint32_t(h));
    const uint64_t h2 = mix64(h);
    return {toUnit(nestedUniformScramble(reverseBits(i), uint32_t(h >> 32))),
            toUnit(nestedUniformScramble(sobolSecondDimension(i), uint32_t(h2)))};
  }
  std::string toString() const override {
    return "sobol[sampleCount=" + std::to_string(sampleCount_) + ", seed=" + std::to_string(seed_) + "]";
  }

 private:
  uint64_t key_ = 0;
  uint32_t index_ = 0;
  uint32_t dimension_ = 0;
};

}  // namespace

LP_REGISTER_BUILTIN(Sampler, "sobol", SobolSampler, "Owen-scrambled padded (0,2)-sequence (low discrepancy; Burley 2020).\n"
                    "- sampleCount (integer, 4): samples per pixel\n"
                    "- scramble (integer): accepted; scrambling is always on, keyed by the seed\n"
                    "- seed (integer, 0): base seed; --seed overrides it");
LP_REGISTER_BUILTIN(Sampler, "ldsampler", SobolSampler, "Alias of sobol (Mitsuba's ldsampler is also a padded (0,2)-sequence).");

}  // namespace lp
