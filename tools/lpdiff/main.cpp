// lpdiff: error metrics between two images, and the bias test against a reference with halves.
// Exit status: 0 = success / pass, 1 = bias test failed, 2 = any error (bad input, unreadable file).
#include "core/error.h"
#include "core/image/image.h"
#include "metrics/compare.h"
#include "report.h"
#include <boost/program_options.hpp>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace {

constexpr int ExitPass = 0, ExitFail = 1, ExitError = 2;

struct Arguments {
  std::vector<std::string> images, bias, referenceHalves;
  std::string reference, errorImage;
  lp::BiasTestOptions bias_options;
};

void requireCount(const std::vector<std::string>& values, size_t count, const std::string& what) {
  if (values.size() != count)
    throw lp::LoadError(what + " takes " + std::to_string(count) + " image files (got " + std::to_string(values.size()) + ")");
}

int runMetrics(const Arguments& args) {
  requireCount(args.images, 2, "comparing");
  const lp::Image a = lp::readImage(args.images[0]), b = lp::readImage(args.images[1]);
  const lp::ImageMetrics metrics = lp::compareImages(a, b, args.images[0], args.images[1]);
  lpdiff::printMetrics(std::cout, args.images[0], args.images[1], metrics);
  if (!args.errorImage.empty()) lp::writeImage(args.errorImage, lp::absoluteDifference(a, b, args.images[0], args.images[1]));
  return ExitPass;
}

int runBias(const Arguments& args) {
  if (!args.images.empty()) throw lp::LoadError("--bias takes its two renders after --bias; unexpected '" + args.images[0] + "'");
  requireCount(args.bias, 2, "--bias");
  if (args.reference.empty()) throw lp::LoadError("--bias needs the reference: --ref R.exr");
  requireCount(args.referenceHalves, 2, "--ref-halves");
  const lp::Image a1 = lp::readImage(args.bias[0]), a2 = lp::readImage(args.bias[1]);
  const lp::Image ref = lp::readImage(args.reference);
  const lp::Image refA = lp::readImage(args.referenceHalves[0]), refB = lp::readImage(args.referenceHalves[1]);
  const lp::BiasTestInputs inputs{{a1, args.bias[0]}, {a2, args.bias[1]}, {ref, args.reference},
                                  {refA, args.referenceHalves[0]}, {refB, args.referenceHalves[1]}};
  const lp::BiasTestResult result = lp::runBiasTest(inputs, args.bias_options);
  lpdiff::printBiasResult(std::cout, result);
  if (!args.errorImage.empty()) {
    const lp::Image average = lp::scaledAverage(a1, a2, args.bias_options.scale);
    lp::writeImage(args.errorImage, lp::absoluteDifference(average, ref, "(A1+A2)/2", args.reference));
  }
  return result.pass ? ExitPass : ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  po::options_description visible("Options");
  visible.add_options()
      ("help,h", "print this help with the formulas")
      ("bias", po::value(&args.bias)->multitoken(), "A1 A2: run the bias test on two independent renders")
      ("ref", po::value(&args.reference), "R: the reference image (bias test)")
      ("ref-halves", po::value(&args.referenceHalves)->multitoken(), "RA RB: the reference's two halves (bias test)")
      ("block", po::value(&args.bias_options.blockSize)->default_value(4), "block size B of the bias test")
      ("max-ratio", po::value(&args.bias_options.maxRatio)->default_value(1.3), "pass when ratio <= this")
      ("mean-tol", po::value(&args.bias_options.meanTolerance)->default_value(0.01), "relative tolerance of the channel means")
      ("scale", po::value(&args.bias_options.scale)->default_value(1.0), "multiply A1 and A2 by this first (bias test)")
      ("error-image", po::value(&args.errorImage), "write the per-pixel |difference| to this .exr (or .png)");
  po::options_description all;
  all.add(visible).add_options()("images", po::value(&args.images)->multitoken());
  po::positional_options_description positional;
  positional.add("images", -1);
  try {
    po::variables_map options;
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), options);
    po::notify(options);
    if (options.count("help")) {
      std::ostringstream table;
      table << visible;
      lpdiff::printUsage(std::cout, table.str());
      return ExitPass;
    }
    const bool biasMode = options.count("bias") || options.count("ref") || options.count("ref-halves");
    if (!biasMode) {
      for (const char* biasOnly : {"block", "max-ratio", "mean-tol", "scale"})
        if (!options[biasOnly].defaulted())
          throw lp::LoadError(std::string("--") + biasOnly + " only applies to the bias test (--bias)");
      if (args.images.empty()) throw lp::LoadError("no images given (see lpdiff --help)");
    }
    return biasMode ? runBias(args) : runMetrics(args);
  } catch (const lp::LoadError& e) {
    std::cerr << "lpdiff: " << e.describe() << "\n";
  } catch (const po::error& e) {
    std::cerr << "lpdiff: error: " << e.what() << " (see lpdiff --help)\n";
  } catch (const std::exception& e) {
    std::cerr << "lpdiff: error: " << e.what() << "\n";
  }
  return ExitError;
}
