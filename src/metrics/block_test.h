// The standardised block test: n >= 4 independent renders of ours against a reference with its
// two halves, judged block by block with each block's own noise.
//
// Why not only the pair test of ../shared/references/README.md (bias_test.cpp): its ratio divides
// one MSE over all blocks by another, so where the noise sits in a few blocks (fireflies,
// caustics, or the shared importance cache of one PCBPT pass, which correlates a render's errors
// over the whole image) both sums are made by those few blocks, the ratio swings (0.15 to 2.7 for
// unbiased renders of veach-mis) and a 2% bias elsewhere stays invisible. Here every block is
// divided by its own variance, so no block weighs more than any other:
//
//   per block b and channel c, with m the mean of the n renders,
//     v = s^2 / n + var_ref,   t^2 = min(cap, (m - R)^2 / v),
//   T = mean of t^2 over the blocks where v > 0 (a block with v = 0 and m != R counts as cap),
//
// where s^2 is the renders' sample variance and var_ref = (RA - RB)^2 / 4, both averaged over
// the 3 x 3 neighbourhood of blocks. Whatever the noise's distribution, E[(m - R)^2] is exactly
// Var(m) + Var(R) for an unbiased renderer, so T is near 1 as long as v is close to that and
// nearly independent of the block's own mean. The block's own sample variance alone is neither:
// for skewed noise (a few bright paths that most renders miss) a low mean comes with a low
// variance, and the t^2 of Student's t inflated T to 1.25 for unbiased path renders of
// veach-ajar and 1.56 of veach-bidir; pooled over nine blocks (9 (n - 1) degrees of freedom,
// the block itself a ninth) both came out at 0.98-1.09. Where the variance changes sharply from
// block to block the pooling errs both ways. A bias adds (bias / sd)^2 in every block it
// touches. The cap (25: five standard deviations) keeps a block that no render sampled well
// from outweighing thousands of others. Measured on the shared references (tests/regression/
// references, 2026-12-17): 0.80-1.13 for the unbiased renders of path, bdpt and pcbpt, the
// Cornell box scaled by 1.02 at 2.6-4.1. The bound 1.15 is set from those, not derived: the
// pooled variance errs where the variance changes from block to block, and where one factor per
// render dominates the noise (a PCBPT cache that decides a whole pass) T rests on few effective
// samples and varies more than independent blocks would let it.
#pragma once
#include "core/image/image.h"
#include <string>
#include <vector>

namespace lp {

struct BlockTestOptions {
  int blockSize = 4;
  double cap = 25.0;            // largest t^2 one block may contribute
  double maxRatio = 1.15;       // pass when T / E[T] <= this
  double meanTolerance = 0.01;  // and every channel mean within this of the reference's,
  double meanSigmas = 3.0;      // or within this many standard errors of the mean
  double scale = 1.0;           // multiplies our renders first (shows that the test has teeth)
};

struct BlockTestResult {
  BlockTestOptions options;
  int renders = 0, blocksX = 0, blocksY = 0, channels = 0;
  size_t judged = 0;            // block-channels with v > 0, or v = 0 and m != R
  size_t capped = 0;            // of them, how many hit the cap
  double statistic = 0;         // T
  double expected = 0;          // E[T] without bias: 1
  double ratio = 0;             // T / E[T]
  double referenceShare = 0;    // mean over judged blocks of var_ref / v
  std::vector<double> meanOurs, meanReference, meanRatio;
  std::vector<double> meanRelativeError;  // standard error of our mean over the reference's mean
  size_t nonFiniteValues = 0;
  bool ratioPass = false, meanPass = false, pass = false;
  std::string report;
};

// Throws LoadError when the images differ in shape or fewer than 4 renders are given.
BlockTestResult runBlockTest(const std::vector<Image>& renders, const Image& reference, const Image& referenceHalfA,
                             const Image& referenceHalfB, const BlockTestOptions& options = {});

}  // namespace lp
