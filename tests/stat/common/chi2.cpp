#include "stat/common/chi2.h"
#include "core/math/rng.h"
#include <boost/math/distributions/chi_squared.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace lptest {

using namespace lp;

namespace {

constexpr double TwoPi = 6.283185307179586;

Vec3 sphericalDirection(double cosTheta, double phi) {
  const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
  return Vec3(float(sinTheta * std::cos(phi)), float(sinTheta * std::sin(phi)), float(cosTheta));
}

// Adaptive Simpson quadrature (Lyness, "Notes on the adaptive Simpson quadrature routine",
// JACM 16(3), 1969): split an interval until the two halves agree with the whole to 15 eps.
template <typename F>
double adaptiveSimpson(const F& f, double a, double b, double fa, double fm, double fb, double whole, double eps,
                       int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  const double delta = left + right - whole;
  if (depth <= 0 || std::abs(delta) <= 15.0 * eps) return left + right + delta / 15.0;
  return adaptiveSimpson(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) +
         adaptiveSimpson(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
}

// Splits [a, b] into `splits` pieces first, so features narrower than the interval are found.
template <typename F>
double integrate1D(const F& f, double a, double b, int splits, double eps) {
  double sum = 0.0;
  const double h = (b - a) / splits;
  for (int i = 0; i < splits; ++i) {
    const double x0 = a + i * h, x1 = x0 + h, xm = 0.5 * (x0 + x1);
    const double f0 = f(x0), fm = f(xm), f1 = f(x1);
    const double whole = h / 6.0 * (f0 + 4.0 * fm + f1);
    sum += adaptiveSimpson(f, x0, x1, f0, fm, f1, whole, eps / splits, 14);
  }
  return sum;
}

// Integral of f over the cell [c0, c1] x [p0, p1] of (cos theta, phi): that is solid angle.
double integrateCell(const std::function<double(const Vec3&)>& f, double c0, double c1, double p0, double p1,
                     const Chi2Options& opts) {
  const double eps = opts.integrationTolerance;
  auto overPhi = [&](double c) {
    return integrate1D([&](double phi) { return f(sphericalDirection(c, phi)); }, p0, p1, opts.initialSplits,
                       eps / (c1 - c0));
  };
  return integrate1D(overPhi, c0, c1, opts.initialSplits, eps);
}

struct Cell {
  double observed = 0.0, expected = 0.0;
};

// The cells of Chi2Options: row edges in cos(theta) about the pole, and the frame of the pole.
// The default layout keeps the original arithmetic exactly (edges -1 + r * 2 / rows, no frame).
struct CellLayout {
  bool aligned = false;
  Frame frame;
  std::vector<double> rowEdges;  // rows + 1 increasing cosines from -1 to 1

  explicit CellLayout(const Chi2Options& opts) {
    aligned = bool(opts.cellCosEdge) || opts.cellAxis != Vec3(0.f, 0.f, 1.f);
    if (aligned) frame = Frame(glm::normalize(opts.cellAxis));
    const int rows = opts.cosThetaBins;
    const double dc = 2.0 / rows;
    rowEdges.resize(size_t(rows) + 1);
    for (int r = 0; r <= rows; ++r)
      rowEdges[r] = opts.cellCosEdge ? opts.cellCosEdge(double(r) / rows) : -1.0 + r * dc;
    if (opts.cellCosEdge) {
      rowEdges.front() = -1.0;
      rowEdges.back() = 1.0;
    }
  }
  // pdf() in the cells' frame (local directions about the pole).
  std::function<double(const Vec3&)> inCellFrame(const std::function<double(const Vec3&)>& f) const {
    if (!aligned) return f;
    const Frame fr = frame;
    return [f, fr](const Vec3& v) { return f(fr.toWorld(v)); };
  }
  Vec3 toCellFrame(const Vec3& dir) const { return aligned ? frame.toLocal(dir) : dir; }
  int row(double z, int rows) const {
    if (!aligned) return std::min(rows - 1, int((z + 1.0) * 0.5 * rows));
    const auto it = std::upper_bound(rowEdges.begin(), rowEdges.end(), z);
    return std::clamp(int(it - rowEdges.begin()) - 1, 0, rows - 1);
  }
};

std::string table(const std::vector<Cell>& cells, int rows, int cols, bool expected) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(0);
  for (int r = rows - 1; r >= 0; --r) {
    for (int c = 0; c < cols; ++c) {
      const Cell& cell = cells[size_t(r) * cols + c];
      out.width(7);
      out << (expected ? cell.expected : cell.observed);
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace

double integrateOverSphere(const std::function<double(const Vec3&)>& f, const Chi2Options& opts) {
  const CellLayout layout(opts);
  const std::function<double(const Vec3&)> g = layout.inCellFrame(f);
  double sum = 0.0;
  const double dp = TwoPi / opts.phiBins;
  for (int i = 0; i < opts.cosThetaBins; ++i)
    for (int j = 0; j < opts.phiBins; ++j)
      sum += integrateCell(g, layout.rowEdges[i], layout.rowEdges[i + 1], j * dp, (j + 1) * dp, opts);
  return sum;
}

Chi2Options lobeAlignedCells(Chi2Options opts, const Vec3& axis, double width) {
  opts.cellAxis = axis;
  const double w2 = width * width;
  // x = 1 - t = tau / (w^2 + tau) gives tau = w^2 x / (1 - x) and cos = (1 - tau) / (1 + tau).
  opts.cellCosEdge = [w2](double t) {
    const double x = 1.0 - t;
    return (t - w2 * x) / (t + w2 * x);
  };
  return opts;
}

Chi2Result chi2Test(const DirectionSampler& sampler, const Chi2Options& opts) {
  Chi2Result result;
  const int rows = opts.cosThetaBins, cols = opts.phiBins;
  const double n = double(opts.sampleCount);
  std::vector<Cell> cells(size_t(rows) * cols);
  const CellLayout layout(opts);

  // Histogram of the samples.
  PCG32 rng(opts.seed, 0x9e3779b97f4a7c15ULL);
  int64_t deltaCount = 0, failedCount = 0;
  for (int64_t s = 0; s < opts.sampleCount; ++s) {
    const Point2 u(rng.nextFloat(), rng.nextFloat());
    const float uLobe = rng.nextFloat();
    Vec3 dir;
    bool isDelta = false;
    if (!sampler.sample(u, uLobe, dir, isDelta)) {
      ++failedCount;
      continue;
    }
    if (isDelta) {
      ++deltaCount;
      continue;
    }
    const double len = std::sqrt(double(glm::dot(dir, dir)));
    if (!(std::abs(len - 1.0) < 1e-3)) {
      result.report = "sampled direction is not unit length (|wo| = " + std::to_string(len) + ")";
      return result;
    }
    const Vec3 v = layout.toCellFrame(dir);
    const double z = std::clamp(double(v.z) / len, -1.0, 1.0);
    double phi = std::atan2(double(v.y), double(v.x));
    if (phi < 0.0) phi += TwoPi;
    const int r = layout.row(z, rows);
    const int c = std::min(cols - 1, int(phi / TwoPi * cols));
    cells[size_t(r) * cols + c].observed += 1.0;
  }
  result.deltaFraction = deltaCount / n;
  result.failedFraction = failedCount / n;

  // Expected counts from the integrated pdf.
  const double dp = TwoPi / cols;
  const std::function<double(const Vec3&)> pdf = layout.inCellFrame(sampler.pdf);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double mass = integrateCell(pdf, layout.rowEdges[r], layout.rowEdges[r + 1], c * dp, (c + 1) * dp, opts);
      cells[size_t(r) * cols + c].expected = n * mass;
      result.pdfIntegral += mass;
    }

  std::ostringstream report;
  report << "pdf integral " << result.pdfIntegral << ", delta share " << result.deltaFraction << ", failed share "
         << result.failedFraction << "\n";

  // A sample where the pdf says none can be is a failure whatever the statistic says.
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Cell& cell = cells[size_t(r) * cols + c];
      if (cell.expected == 0.0 && cell.observed > 0.0) {
        report << "samples in cell (cos row " << r << ", phi column " << c << ") where the pdf integrates to 0\n";
        result.report = report.str() + "observed:\n" + table(cells, rows, cols, false);
        return result;
      }
    }

  std::vector<Cell> all = cells;
  all.push_back({double(deltaCount + failedCount), std::max(0.0, n * (1.0 - result.pdfIntegral))});
  std::sort(all.begin(), all.end(), [](const Cell& a, const Cell& b) { return a.expected < b.expected; });

  // Pool the smallest cells until each term expects at least minExpected samples.
  std::vector<Cell> terms;
  Cell pool;
  for (const Cell& cell : all) {
    pool.observed += cell.observed;
    pool.expected += cell.expected;
    if (pool.expected >= opts.minExpected) {
      terms.push_back(pool);
      pool = Cell{};
    }
  }
  if (pool.expected > 0.0 || pool.observed > 0.0) {
    if (terms.empty()) terms.push_back(pool);
    else {
      terms.back().observed += pool.observed;
      terms.back().expected += pool.expected;
    }
  }
  for (const Cell& t : terms) {
    if (t.expected <= 0.0) {
      result.report = report.str() + "a pooled cell expects no samples but received some\n";
      return result;
    }
    const double d = t.observed - t.expected;
    result.statistic += d * d / t.expected;
  }
  result.degreesOfFreedom = int(terms.size()) - 1;
  result.threshold = 1.0 - std::pow(1.0 - opts.significance, 1.0 / std::max(1, opts.testCount));
  if (result.degreesOfFreedom < 1) {
    result.pValue = 1.0;
  } else {
    boost::math::chi_squared dist(result.degreesOfFreedom);
    result.pValue = boost::math::cdf(boost::math::complement(dist, result.statistic));
  }
  result.passed = result.pValue >= result.threshold;
  report << "chi2 " << result.statistic << ", dof " << result.degreesOfFreedom << ", p-value " << result.pValue
         << " (threshold " << result.threshold << ")\n";
  if (!result.passed)
    report << "observed (rows: cos theta from +1 down to -1; columns: phi):\n" << table(cells, rows, cols, false)
           << "expected:\n" << table(cells, rows, cols, true);
  result.report = report.str();
  return result;
}

DirectionSampler bsdfSampler(const BSDF& bsdf, const SurfaceInteraction& si, const Vec3& wi, TransportMode mode) {
  DirectionSampler s;
  s.sample = [&bsdf, si, wi, mode](const Point2& u, float uLobe, Vec3& dir, bool& isDelta) {
    BSDFSample bs;
    if (!bsdf.sample(si, wi, uLobe, u, mode, bs)) return false;
    dir = bs.wo;
    isDelta = bs.isDelta();
    return true;
  };
  s.pdf = [&bsdf, si, wi, mode](const Vec3& dir) { return double(bsdf.pdf(si, wi, dir, mode)); };
  return s;
}

WeightCheckResult checkSampleWeights(const BSDF& bsdf, const SurfaceInteraction& si, const Vec3& wi,
                                     TransportMode mode, int64_t count, uint64_t seed, double tolerance) {
  WeightCheckResult result;
  PCG32 rng(seed, 12345);
  auto fail = [&](const std::string& what) {
    if (result.failures++ == 0) result.firstFailure = what;
  };
  for (int64_t i = 0; i < count; ++i) {
    const Point2 u(rng.nextFloat(), rng.nextFloat());
    const float uLobe = rng.nextFloat();
    BSDFSample s;
    if (!bsdf.sample(si, wi, uLobe, u, mode, s)) continue;
    std::ostringstream where;
    where << "wo = (" << s.wo.x << ", " << s.wo.y << ", " << s.wo.z << "), lobe " << s.sampledLobe << ": ";
    if (!isValidRadiance(s.weight)) fail(where.str() + "weight is negative or not finite");
    if (s.isDelta()) {
      ++result.deltaSamples;
      // Only a purely delta BSDF must return 0 in the delta direction; others add their smooth part.
      if (bsdf.isPurelyDelta() &&
          (!isBlack(bsdf.eval(si, wi, s.wo, mode)) || bsdf.pdf(si, wi, s.wo, mode) != 0.f))
        fail(where.str() + "eval() or pdf() is not 0 in a delta direction");
      continue;
    }
    ++result.checked;
    const float pdf = bsdf.pdf(si, wi, s.wo, mode);
    const Spectrum expected = bsdf.eval(si, wi, s.wo, mode) * std::abs(s.wo.z) / pdf;
    const double scale = std::max(double(maxComponent(expected)), 1e-20);
    for (int c = 0; c < 3; ++c)
      if (!(std::abs(double(s.weight[c]) - expected[c]) <= tolerance * scale)) {
        where << "weight " << s.weight[c] << " but eval*|cos|/pdf " << expected[c] << " (channel " << c << ")";
        fail(where.str());
        break;
      }
    if (!(std::abs(double(s.pdf) - pdf) <= tolerance * std::max(double(pdf), 1e-20)))
      fail(where.str() + "sample.pdf " + std::to_string(s.pdf) + " but pdf() " + std::to_string(pdf));
  }
  return result;
}

SurfaceInteraction makeTestInteraction(const Point2& uv) {
  SurfaceInteraction si;
  si.p = Point3(0.f);
  si.t = 1.f;
  si.ng = Normal3(0, 0, 1);
  si.shading = Frame();
  si.uv = uv;
  si.dpdu = Vec3(1, 0, 0);
  si.dpdv = Vec3(0, 1, 0);
  return si;
}

SurfaceInteraction makeTiltedInteraction(float tiltDegrees, const Point2& uv) {
  SurfaceInteraction si = makeTestInteraction(uv);
  si.shading = Frame(glm::normalize(Vec3(0.3f, -0.2f, 0.9f)));
  const float tilt = tiltDegrees * float(TwoPi / 360.0);
  const Vec3 towards = std::cos(0.7f) * si.shading.s + std::sin(0.7f) * si.shading.t;
  si.ng = glm::normalize(std::cos(tilt) * si.shading.n + std::sin(tilt) * towards);
  si.dpdu = si.shading.s;
  si.dpdv = si.shading.t;
  return si;
}

Vec3 directionFromCos(float cosTheta, float phi) {
  return sphericalDirection(cosTheta, phi);
}

}  // namespace lptest
