// The bias test of ../shared/references/README.md: is the average of two of our renders as far
// from the reference as their noise and the reference's noise explain, and no further?
//
// Why the ratio is near 1 without bias: with independent noise of variance s^2 per block in each
// of our renders and r^2 in each reference half, E[MSE(A1, A2)] = 2 s^2 and E[MSE(RA, RB)] = 2 r^2,
// while E[MSE((A1 + A2)/2, R)] = s^2/2 + r^2/2 + bias^2. The README's estimates
// sigma_ours^2 = MSE(A1,A2)/2 and sigma_ref^2 = MSE(RA,RB)/4 are exactly s^2 and r^2/2, so the
// ratio is 1 + bias^2 / (s^2/2 + r^2/2) on average. Averaging over B x B blocks divides the noise
// variances by about B^2 but keeps a spatially coherent bias whole.
#include "core/error.h"
#include "metrics/compare.h"
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lp {

namespace {

struct BlockImage {
  int blocksX = 0, blocksY = 0, channels = 0;
  std::vector<double> values;  // row-major blocks, `channels` values each
};

// B x B box averages in double, partial border blocks averaged over the pixels they have.
BlockImage blockAverages(const Image& image, int blockSize, int channels, double scale) {
  BlockImage blocks;
  blocks.blocksX = (image.width + blockSize - 1) / blockSize;
  blocks.blocksY = (image.height + blockSize - 1) / blockSize;
  blocks.channels = channels;
  blocks.values.assign(size_t(blocks.blocksX) * blocks.blocksY * channels, 0.0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const size_t block = size_t(y / blockSize) * blocks.blocksX + size_t(x / blockSize);
      for (int c = 0; c < channels; ++c) blocks.values[block * channels + c] += image.at(x, y, c);
    }
  for (int by = 0; by < blocks.blocksY; ++by)
    for (int bx = 0; bx < blocks.blocksX; ++bx) {
      const int w = std::min(blockSize, image.width - bx * blockSize), h = std::min(blockSize, image.height - by * blockSize);
      const double factor = scale / (double(w) * h);
      const size_t block = size_t(by) * blocks.blocksX + size_t(bx);
      for (int c = 0; c < channels; ++c) blocks.values[block * channels + c] *= factor;
    }
  return blocks;
}

// MSE between u and (v + w) / 2 when w is given, else between u and v.
double meanSquaredError(const BlockImage& u, const BlockImage& v, const BlockImage* w = nullptr) {
  double sum = 0;
  for (size_t i = 0; i < u.values.size(); ++i) {
    const double other = w ? 0.5 * (v.values[i] + w->values[i]) : v.values[i];
    sum += (u.values[i] - other) * (u.values[i] - other);
  }
  return sum / double(u.values.size());
}

size_t countNonFinite(const Image& image, int channels) {
  size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < channels; ++c) count += std::isfinite(image.at(x, y, c)) ? 0 : 1;
  return count;
}

void validate(const BiasTestOptions& o) {
  if (o.blockSize < 1) throw LoadError("bias test: block size must be at least 1 (got " + std::to_string(o.blockSize) + ")");
  if (!(o.maxRatio > 0) || !std::isfinite(o.maxRatio))
    throw LoadError("bias test: the maximum ratio must be a positive number (got " + std::to_string(o.maxRatio) + ")");
  if (!(o.meanTolerance >= 0) || !std::isfinite(o.meanTolerance))
    throw LoadError("bias test: the mean tolerance must be a non-negative number (got " + std::to_string(o.meanTolerance) + ")");
  if (!std::isfinite(o.scale)) throw LoadError("bias test: the scale must be a finite number");
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}

std::string writeReport(const BiasTestResult& r) {
  static const char* channelNames[3] = {"R", "G", "B"};
  const BiasTestOptions& o = r.options;
  std::string s = "Bias test over " + std::to_string(o.blockSize) + "x" + std::to_string(o.blockSize) + " blocks (" +
                  std::to_string(r.blocksX) + "x" + std::to_string(r.blocksY) + " blocks, " + std::to_string(r.channels) +
                  " channels" + (o.scale != 1.0 ? ", our renders scaled by " + format("%g", o.scale) : std::string()) +
                  "): MSE((A1+A2)/2, R) = " + format("%.6g", r.mseAverageVsReference) +
                  " against the " + format("%.6g", r.expectedMse) + " that noise explains (sigma_ours^2/2 + sigma_ref^2, with" +
                  " sigma_ours^2 = MSE(A1,A2)/2 = " + format("%.6g", r.sigmaOurs2) +
                  " and sigma_ref^2 = MSE(RA,RB)/4 = " + format("%.6g", r.sigmaReference2) + "), so ratio = " +
                  format("%.4g", r.ratio) + (r.ratioPass ? " <= " : " > ") + format("%g", o.maxRatio) +
                  (r.ratioPass ? " (pass)" : " (FAIL)") + "; excess RMSE beyond noise " + format("%.4g", r.excessRmse) +
                  ". Channel means of (A1+A2)/2 against R:";
  for (int c = 0; c < r.channels; ++c)
    s += std::string(c ? "," : "") + " " + (r.channels == 3 ? channelNames[c] : "Y") + " " +
         format("%.6g", r.meanOurs[size_t(c)]) + " vs " + format("%.6g", r.meanReference[size_t(c)]) + " (x" +
         format("%.5f", r.meanRatio[size_t(c)]) + (r.meanChannelPass[size_t(c)] ? ")" : ", FAIL)");
  s += std::string("; tolerance ") + format("%g", 100 * o.meanTolerance) + "% (" + (r.meanPass ? "pass" : "FAIL") + ").";
  if (r.nonFiniteValues) s += " " + std::to_string(r.nonFiniteValues) + " NaN/Inf values in the inputs (FAIL).";
  s += std::string(" Verdict: ") + (r.pass ? "PASS." : "FAIL.");
  return s;
}

}  // namespace

BiasTestResult runBiasTest(const BiasTestInputs& in, const BiasTestOptions& options) {
  validate(options);
  const LabelledImage* others[4] = {&in.ours2, &in.reference, &in.referenceHalfA, &in.referenceHalfB};
  for (const LabelledImage* other : others) requireSameShape(in.ours1.image, in.ours1.label, other->image, other->label);

  BiasTestResult r;
  r.options = options;
  r.channels = colourChannels(in.ours1.image);
  const int B = options.blockSize, C = r.channels;
  const BlockImage a1 = blockAverages(in.ours1.image, B, C, options.scale);
  const BlockImage a2 = blockAverages(in.ours2.image, B, C, options.scale);
  const BlockImage ref = blockAverages(in.reference.image, B, C, 1.0);
  const BlockImage refA = blockAverages(in.referenceHalfA.image, B, C, 1.0);
  const BlockImage refB = blockAverages(in.referenceHalfB.image, B, C, 1.0);
  r.blocksX = a1.blocksX;
  r.blocksY = a1.blocksY;

  r.mseOursHalves = meanSquaredError(a1, a2);
  r.mseReferenceHalves = meanSquaredError(refA, refB);
  r.sigmaOurs2 = r.mseOursHalves / 2;
  r.sigmaReference2 = r.mseReferenceHalves / 4;
  r.expectedMse = r.sigmaOurs2 / 2 + r.sigmaReference2;
  r.mseAverageVsReference = meanSquaredError(ref, a1, &a2);
  // Noise-free inputs: only an exact match explains a zero expectation.
  if (r.expectedMse > 0) r.ratio = r.mseAverageVsReference / r.expectedMse;
  else r.ratio = r.mseAverageVsReference == 0 ? 0.0 : INFINITY;
  r.excessRmse = std::sqrt(std::max(0.0, r.mseAverageVsReference - r.expectedMse));

  const std::vector<double> mean1 = channelMeans(in.ours1.image), mean2 = channelMeans(in.ours2.image);
  r.meanReference = channelMeans(in.reference.image);
  r.meanPass = true;
  for (int c = 0; c < C; ++c) {
    const double ours = options.scale * 0.5 * (mean1[size_t(c)] + mean2[size_t(c)]), reference = r.meanReference[size_t(c)];
    r.meanOurs.push_back(ours);
    r.meanRatio.push_back(reference != 0 ? ours / reference : (ours == 0 ? 1.0 : INFINITY));
    // |ours - ref| <= tol * |ref| also decides a black reference channel without dividing.
    const bool channelPass = std::abs(ours - reference) <= options.meanTolerance * std::abs(reference);
    r.meanChannelPass.push_back(channelPass);
    r.meanPass = r.meanPass && channelPass;
  }
  for (const LabelledImage* image : {&in.ours1, &in.ours2, &in.reference, &in.referenceHalfA, &in.referenceHalfB})
    r.nonFiniteValues += countNonFinite(image->image, C);
  r.ratioPass = r.ratio <= options.maxRatio;  // false for NaN
  r.pass = r.ratioPass && r.meanPass && r.nonFiniteValues == 0;
  r.report = writeReport(r);
  return r;
}

}  // namespace lp
