// The standardised block test (block_test.h).
#include "metrics/block_test.h"
#include "core/error.h"
#include "metrics/compare.h"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace lp {

namespace {

size_t nonFinite(const Image& image) {
  size_t count = 0;
  for (float v : image.pixels)
    if (!std::isfinite(v)) ++count;
  return count;
}

}  // namespace

BlockTestResult runBlockTest(const std::vector<Image>& renders, const Image& reference, const Image& halfA,
                             const Image& halfB, const BlockTestOptions& options) {
  const int n = int(renders.size());
  if (n < 4) throw LoadError("the block test needs at least 4 independent renders (got " + std::to_string(n) + ")");
  for (int i = 0; i < n; ++i) requireSameShape(renders[size_t(i)], "render " + std::to_string(i + 1), reference, "reference");
  requireSameShape(halfA, "reference half A", reference, "reference");
  requireSameShape(halfB, "reference half B", reference, "reference");

  BlockTestResult r;
  r.options = options;
  r.renders = n;
  r.channels = colourChannels(reference);
  for (const Image& image : renders) r.nonFiniteValues += nonFinite(image);
  r.nonFiniteValues += nonFinite(reference) + nonFinite(halfA) + nonFinite(halfB);

  std::vector<Image> ours;
  for (const Image& image : renders) ours.push_back(blockAverage(image, options.blockSize));
  const Image R = blockAverage(reference, options.blockSize);
  const Image RA = blockAverage(halfA, options.blockSize), RB = blockAverage(halfB, options.blockSize);
  r.blocksX = R.width;
  r.blocksY = R.height;

  // The reference's block variance, (RA - RB)^2 / 4, pooled over the 3 x 3 neighbourhood.
  auto halfVariance = [&](int x, int y, int c) {
    const double d = double(RA.at(x, y, c)) - RB.at(x, y, c);
    return d * d / 4.0;
  };
  // Our block variance: the sample variance of the n renders, pooled over the 3 x 3
  // neighbourhood like the reference's (see block_test.h for why pooled).
  const size_t values = size_t(R.width) * R.height * r.channels;
  std::vector<double> means(values), variances(values);
  for (int y = 0; y < R.height; ++y)
    for (int x = 0; x < R.width; ++x)
      for (int c = 0; c < r.channels; ++c) {
        double mean = 0;
        for (const Image& image : ours) mean += options.scale * image.at(x, y, c);
        mean /= n;
        double variance = 0;
        for (const Image& image : ours) {
          const double d = options.scale * image.at(x, y, c) - mean;
          variance += d * d;
        }
        const size_t i = (size_t(y) * R.width + x) * r.channels + c;
        means[i] = mean;
        variances[i] = variance / (n - 1);
      }
  auto pooled = [&](int x, int y, int c, auto&& value) {
    double sum = 0;
    int count = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= R.width || v >= R.height) continue;
        sum += value(u, v, c);
        ++count;
      }
    return sum / count;
  };
  auto ourVariance = [&](int x, int y, int c) { return variances[(size_t(y) * R.width + x) * r.channels + c]; };

  double sum = 0, referenceShare = 0;
  for (int y = 0; y < R.height; ++y)
    for (int x = 0; x < R.width; ++x)
      for (int c = 0; c < r.channels; ++c) {
        const double vRef = pooled(x, y, c, halfVariance);
        const double v = pooled(x, y, c, ourVariance) / n + vRef;
        const double d = means[(size_t(y) * R.width + x) * r.channels + c] - double(R.at(x, y, c));
        double t2;
        if (v > 0) {
          t2 = d * d / v;
          referenceShare += vRef / v;
        } else if (d != 0) {
          t2 = options.cap;  // no noise at all, and still a difference
        } else {
          continue;  // black in every image, or a noiseless value matched exactly
        }
        if (t2 >= options.cap) {
          t2 = options.cap;
          ++r.capped;
        }
        sum += t2;
        ++r.judged;
      }
  r.statistic = r.judged ? sum / double(r.judged) : 0.0;
  r.expected = 1.0;
  r.ratio = r.statistic / r.expected;
  r.referenceShare = r.judged ? referenceShare / double(r.judged) : 0.0;
  r.ratioPass = r.ratio <= options.maxRatio;

  // Channel means over pixels: within meanTolerance of the reference's, or, where the image
  // mean itself is that noisy, within meanSigmas standard errors (from the spread of the n
  // renders' means, which holds whatever correlates a render's pixels, and the halves' spread).
  r.meanPass = true;
  const std::vector<double> refMeans = channelMeans(reference), meansA = channelMeans(halfA),
                            meansB = channelMeans(halfB);
  std::vector<std::vector<double>> renderMeans;
  for (const Image& image : renders) renderMeans.push_back(channelMeans(image));
  for (int c = 0; c < r.channels; ++c) {
    const size_t k = size_t(c);
    double m = 0;
    for (const auto& means : renderMeans) m += options.scale * means[k];
    m /= n;
    double spread = 0;
    for (const auto& means : renderMeans) spread += (options.scale * means[k] - m) * (options.scale * means[k] - m);
    const double halves = (meansA[k] - meansB[k]) * (meansA[k] - meansB[k]) / 4.0;
    const double standardError = std::sqrt(spread / (n - 1) / n + halves);
    r.meanOurs.push_back(m);
    r.meanReference.push_back(refMeans[k]);
    const double ratio = refMeans[k] != 0 ? m / refMeans[k] : (m == 0 ? 1.0 : HUGE_VAL);
    r.meanRatio.push_back(ratio);
    r.meanRelativeError.push_back(refMeans[k] != 0 ? standardError / refMeans[k] : 0.0);
    const bool close = std::abs(ratio - 1.0) <= options.meanTolerance;
    const bool withinNoise = std::abs(m - refMeans[k]) <= options.meanSigmas * standardError;
    if (!(close || withinNoise)) r.meanPass = false;
  }
  r.pass = r.ratioPass && r.meanPass && r.nonFiniteValues == 0;

  std::ostringstream os;
  os << "Block test over " << options.blockSize << "x" << options.blockSize << " blocks (" << r.blocksX << "x"
     << r.blocksY << " blocks, " << r.channels << " channels, " << n << " renders" << (options.scale != 1.0 ? ", scaled by " : "");
  if (options.scale != 1.0) os << options.scale;
  os << "): T = " << r.statistic << " against E[T] = " << r.expected << " for no bias, ratio " << r.ratio
     << (r.ratioPass ? " <= " : " > ") << options.maxRatio << (r.ratioPass ? " (pass)" : " (FAIL)") << "; "
     << r.judged << " block-channels judged, " << r.capped << " capped at " << options.cap
     << "; the reference's share of the variance " << r.referenceShare << ". Channel means against R:";
  for (int c = 0; c < r.channels; ++c)
    os << " x" << r.meanRatio[size_t(c)] << " (se " << r.meanRelativeError[size_t(c)] << ")";
  os << ", tolerance " << options.meanTolerance << " or " << options.meanSigmas << " se"
     << (r.meanPass ? " (pass)" : " (FAIL)");
  if (r.nonFiniteValues) os << "; " << r.nonFiniteValues << " non-finite values (FAIL)";
  os << ". Verdict: " << (r.pass ? "PASS." : "FAIL.");
  r.report = os.str();
  return r;
}

}  // namespace lp
