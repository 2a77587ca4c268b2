// Error metrics between two images, box block averaging, and the bias test that judges a pair
// of lightpath renders against an independent reference with its two halves
// (../shared/references/README.md, "The bias test").
#pragma once
#include "core/image/image.h"
#include <string>
#include <vector>

namespace lp {

// Relative MSE divides each squared error by (reference^2 + this), so that black pixels of the
// reference do not divide by zero; 0.01 is the usual choice in the rendering literature.
constexpr double RelativeMseEpsilon = 0.01;

// Images are compared over their colour channels: the first three of an RGB(A) image, the first
// one of a grey(+alpha) image. Alpha is never compared.
int colourChannels(const Image& image);

// Throws LoadError naming both images and their sizes unless width, height and the number of
// colour channels agree.
void requireSameShape(const Image& a, const std::string& nameA, const Image& b, const std::string& nameB);

// Every metric is a plain average over all N pixels and the C compared channels, computed in
// double from the float values (no clamping, no tonemapping); b plays the reference.
struct ImageMetrics {
  int width = 0, height = 0, channels = 0;
  double mse = 0;          // (1/NC) sum (a - b)^2
  double rmse = 0;         // sqrt(mse)
  double relativeMse = 0;  // (1/NC) sum (a - b)^2 / (b^2 + RelativeMseEpsilon)
  double mae = 0;          // (1/NC) sum |a - b|
  double maxAbsError = 0;  // max |a - b|
  std::vector<double> meanA, meanB;  // per channel: (1/N) sum a, (1/N) sum b
  size_t nonFiniteValues = 0;        // NaN/Inf values in a or b (they make the metrics NaN/Inf)
};
ImageMetrics compareImages(const Image& a, const Image& b, const std::string& nameA = "first image",
                           const std::string& nameB = "second image");

// Per-channel mean over all pixels, in double (colour channels only).
std::vector<double> channelMeans(const Image& image);

// B x B box averages: ceil(w/B) x ceil(h/B) pixels; a partial block at the right or bottom
// border is the average of the pixels it has. Keeps all channels. Throws LoadError for B < 1.
Image blockAverage(const Image& image, int blockSize);

// |a - b| per pixel and colour channel.
Image absoluteDifference(const Image& a, const Image& b, const std::string& nameA = "first image",
                         const std::string& nameB = "second image");
// scale * (a + b) / 2 per pixel and colour channel.
Image scaledAverage(const Image& a, const Image& b, double scale = 1.0);

// ---- The bias test --------------------------------------------------------------------------
struct LabelledImage {
  const Image& image;
  std::string label;  // the file name, for messages and the report
};

struct BiasTestInputs {
  LabelledImage ours1, ours2;                        // two independent renders, same spp
  LabelledImage reference;                           // R = (RA + RB) / 2
  LabelledImage referenceHalfA, referenceHalfB;      // RA, RB
};

struct BiasTestOptions {
  int blockSize = 4;            // B
  double maxRatio = 1.3;        // pass when ratio <= this
  double meanTolerance = 0.01;  // pass when every |mean ours / mean ref - 1| <= this
  double scale = 1.0;           // multiplies A1 and A2 first (shows that the test has teeth)
};

struct BiasTestResult {
  BiasTestOptions options;
  int blocksX = 0, blocksY = 0, channels = 0;
  // All MSEs are over the block averages and the colour channels, in double.
  double mseOursHalves = 0;      // MSE(A1, A2)
  double mseReferenceHalves = 0; // MSE(RA, RB)
  double sigmaOurs2 = 0;         // MSE(A1, A2) / 2: noise of one of our renders
  double sigmaReference2 = 0;    // MSE(RA, RB) / 4: noise of the reference
  double expectedMse = 0;        // sigma_ours^2 / 2 + sigma_ref^2: what noise alone explains
  double mseAverageVsReference = 0;  // MSE((A1 + A2) / 2, R)
  double ratio = 0;              // mseAverageVsReference / expectedMse
  double excessRmse = 0;         // sqrt(max(0, mseAverageVsReference - expectedMse)): bias size
  std::vector<double> meanOurs, meanReference, meanRatio;  // per channel, over pixels
  std::vector<bool> meanChannelPass;
  size_t nonFiniteValues = 0;    // in any input; any of them fails the test
  bool ratioPass = false, meanPass = false, pass = false;
  std::string report;            // one paragraph with every number above
};

// Throws LoadError when sizes differ (naming both files and sizes) or an option is out of range.
BiasTestResult runBiasTest(const BiasTestInputs& inputs, const BiasTestOptions& options = {});

}  // namespace lp
