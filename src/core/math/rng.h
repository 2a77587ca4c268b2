// PCG32 random numbers (O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically Good
// Algorithms for Random Number Generation", 2014: the XSH-RR output on a 64-bit LCG), and the
// hashes that key sample streams by (pixel, sample index, seed).
#pragma once
#include <cstdint>
#include <cstring>

namespace lp {

// 64-bit finaliser of MurmurHash3 (Appleby), used as a mixing function.
inline uint64_t mix64(uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ULL;
  k ^= k >> 33;
  return k;
}

inline uint64_t hashCombine(uint64_t a, uint64_t b) { return mix64(a ^ (mix64(b) + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2))); }
template <typename... Rest>
inline uint64_t hashValues(uint64_t first, Rest... rest) {
  uint64_t h = mix64(first + 0x9e3779b97f4a7c15ULL);
  ((h = hashCombine(h, uint64_t(rest))), ...);
  return h;
}

class PCG32 {
 public:
  PCG32() { seed(0x853c49e6748fea9bULL, 0xda3e39cb94b95bdbULL); }
  PCG32(uint64_t state, uint64_t stream) { seed(state, stream); }

  void seed(uint64_t initState, uint64_t stream) {
    state_ = 0u;
    inc_ = (stream << 1u) | 1u;
    nextUInt();
    state_ += initState;
    nextUInt();
  }
  uint32_t nextUInt() {
    const uint64_t old = state_;
    state_ = old * 0x5851f42d4c957f2dULL + inc_;
    const uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
  }
  // Uniform in [0, 1): 24 random mantissa bits, so the value is never rounded up to 1.
  float nextFloat() { return float(nextUInt() >> 8) * 0x1p-24f; }
  double nextDouble() { return double((uint64_t(nextUInt()) << 20) ^ nextUInt()) * 0x1p-52; }

 private:
  uint64_t state_ = 0, inc_ = 1;
};

}  // namespace lp
