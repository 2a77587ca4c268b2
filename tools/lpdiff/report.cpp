#include "report.h"
#include <iomanip>
#include <ostream>

namespace lpdiff {

void printUsage(std::ostream& out, const std::string& optionTable) {
  out << R"(lpdiff: error metrics between two images, and lightpath's bias test.

Usage:
  lpdiff A.exr B.exr [--error-image out.exr]
  lpdiff --bias A1.exr A2.exr --ref R.exr --ref-halves RA.exr RB.exr
         [--block 4] [--max-ratio 1.3] [--mean-tol 0.01] [--scale s] [--error-image out.exr]

Inputs may be .exr, .hdr, .png, .jpg (8-bit files are compared as stored, not linearised).
Images are compared over their colour channels (R, G, B, or Y for grey); alpha is ignored.

Metrics (two images; B plays the reference; N pixels, C channels, sums over pixels p and
channels c, computed in double from the float values, no clamping, no tonemapping):
  MSE     = (1/NC) sum (A[p,c] - B[p,c])^2
  RMSE    = sqrt(MSE)
  relMSE  = (1/NC) sum (A[p,c] - B[p,c])^2 / (B[p,c]^2 + 0.01)
  MAE     = (1/NC) sum |A[p,c] - B[p,c]|
  max     = max |A[p,c] - B[p,c]|
  mean    = (1/N) sum A[p,c], per channel (likewise for B)
Exit status 0, or 2 on any error.

Bias test (../shared/references/README.md): A1, A2 are two independent renders with the same
spp, R the reference and RA, RB its two independent halves (R = (RA + RB)/2). Every image is
averaged over B x B blocks (partial border blocks over the pixels they have); A1 and A2 are
first multiplied by --scale. With MSE over all blocks and channels:
  sigma_ours^2 = MSE(A1, A2) / 2          noise of one of our renders
  sigma_ref^2  = MSE(RA, RB) / 4          noise of the reference
  ratio        = MSE((A1 + A2)/2, R) / (sigma_ours^2 / 2 + sigma_ref^2)
Unbiased renders give a ratio near 1; a bias only adds to the numerator. Pass when
ratio <= --max-ratio and every channel mean of (A1 + A2)/2 over pixels is within --mean-tol
(relative) of the reference's. Exit status 0 on pass, 1 on fail, 2 on error.

--error-image writes |A - B| (bias test: |scale (A1 + A2)/2 - R|) per pixel and channel,
as float32 EXR (or 8-bit PNG when the name ends in .png).

)" << optionTable;
}

void printMetrics(std::ostream& out, const std::string& nameA, const std::string& nameB, const lp::ImageMetrics& m) {
  out << "A = " << nameA << "\nB = " << nameB << "\n"
      << m.width << "x" << m.height << ", " << m.channels << (m.channels == 1 ? " channel" : " channels") << "\n"
      << std::setprecision(8);
  out << "MSE     " << m.mse << "\nRMSE    " << m.rmse << "\nrelMSE  " << m.relativeMse << "\nMAE     " << m.mae
      << "\nmax     " << m.maxAbsError << "\n";
  const char* label[2] = {"mean A ", "mean B "};
  const std::vector<double>* means[2] = {&m.meanA, &m.meanB};
  for (int i = 0; i < 2; ++i) {
    out << label[i];
    for (double v : *means[i]) out << " " << v;
    out << "\n";
  }
  if (m.nonFiniteValues) out << "warning: " << m.nonFiniteValues << " NaN/Inf values in the inputs\n";
}

void printBiasResult(std::ostream& out, const lp::BiasTestResult& r) {
  out << r.report << "\n" << std::setprecision(8);
  out << "ratio " << r.ratio << "\nmse_avg_vs_ref " << r.mseAverageVsReference << "\nexpected_mse " << r.expectedMse
      << "\nsigma_ours2 " << r.sigmaOurs2 << "\nsigma_ref2 " << r.sigmaReference2 << "\nmean_ratio";
  for (double v : r.meanRatio) out << " " << v;
  out << "\nresult " << (r.pass ? "pass" : "fail") << "\n";
}

}  // namespace lpdiff
