#include "core/bidir/mis.h"

namespace lp {
namespace bidir {

bool parseMisHeuristic(const std::string& name, MisHeuristic& out) {
  if (name == "balance") out = MisHeuristic::Balance;
  else if (name == "power") out = MisHeuristic::Power;
  else return false;
  return true;
}

const char* misHeuristicName(MisHeuristic h) { return h == MisHeuristic::Power ? "power" : "balance"; }

bool strategyFeasible(const MisVertex* x, int n, int s) {
  if (s < 0 || s > n || n < 2) return false;
  // s = 0: the sensor walk found the emitter by itself; s = n: the emitter walk hit the sensor.
  if (s == 0) return x[0].pdfSensor > 0.0 && !x[0].delta;
  if (s == n) return x[n - 1].pdfLight > 0.0 && !x[n - 1].delta;
  // Otherwise the deterministic connection x_{s-1} -- x_s needs two non-delta ends.
  return !x[s - 1].delta && !x[s].delta;
}

namespace {

// A density that is zero in a denominator only arises for degenerate vertices of the sampled
// strategy itself; treating it as one keeps the sweep finite (the strategy's own weight is
// still decided by its feasibility).
inline double nonZero(double p) { return p != 0.0 ? p : 1.0; }

inline double term(double countTimesRatio, MisHeuristic h) {
  return h == MisHeuristic::Power ? countTimesRatio * countTimesRatio : countTimesRatio;
}

}  // namespace

double misWeight(const MisVertex* x, int n, int s, const double* counts, MisHeuristic h) {
  if (!strategyFeasible(x, n, s)) return 0.0;
  auto count = [&](int i) { return counts ? counts[i] : 1.0; };
  const double own = term(count(s), h);
  if (!(own > 0.0)) return 0.0;  // a strategy that takes no samples
  double sum = own;
  // Towards more emitter-side vertices: p_i = p_{i-1} * pLight(x_{i-1}) / pSensor(x_{i-1}).
  double ratio = 1.0;
  for (int i = s + 1; i <= n; ++i) {
    ratio *= x[i - 1].pdfLight / nonZero(x[i - 1].pdfSensor);
    if (ratio == 0.0) break;  // no later strategy can produce the path either
    if (strategyFeasible(x, n, i)) sum += term(count(i) * ratio, h);
  }
  // Towards more sensor-side vertices: p_i = p_{i+1} * pSensor(x_i) / pLight(x_i).
  ratio = 1.0;
  for (int i = s - 1; i >= 0; --i) {
    ratio *= x[i].pdfSensor / nonZero(x[i].pdfLight);
    if (ratio == 0.0) break;
    if (strategyFeasible(x, n, i)) sum += term(count(i) * ratio, h);
  }
  return own / sum;
}

MisTerms misTerms(const MisVertex* x, int n, int s, const double* counts, MisHeuristic h) {
  MisTerms m;
  if (!strategyFeasible(x, n, s)) return m;
  auto count = [&](int i) { return counts ? counts[i] : 1.0; };
  auto isInner = [n](int i) { return i >= 2 && n - i >= 2; };
  auto isDirect = [n](int i) { return i == 1 && n >= 3; };
  auto add = [&](int i, double value) { (isInner(i) ? m.inner : isDirect(i) ? m.direct : m.other) += value; };
  m.own = term(count(s), h);
  if (!(m.own > 0.0)) return MisTerms{};
  m.ownIsInner = isInner(s);
  m.ownIsDirect = isDirect(s);
  add(s, m.own);
  // The same two sweeps as misWeight, in the same order.
  double ratio = 1.0;
  for (int i = s + 1; i <= n; ++i) {
    ratio *= x[i - 1].pdfLight / nonZero(x[i - 1].pdfSensor);
    if (ratio == 0.0) break;
    if (strategyFeasible(x, n, i)) add(i, term(count(i) * ratio, h));
  }
  ratio = 1.0;
  for (int i = s - 1; i >= 0; --i) {
    ratio *= x[i].pdfSensor / nonZero(x[i].pdfLight);
    if (ratio == 0.0) break;
    if (strategyFeasible(x, n, i)) add(i, term(count(i) * ratio, h));
  }
  return m;
}

double MisTerms::weight(double innerCount, double a, double b, bool cachedSample, MisHeuristic h) const {
  if (!(own > 0.0)) return 0.0;
  const double f = term(innerCount, h);
  const double g = term(a, h) + term(b, h);
  const double ownFactor = ownIsInner ? f : ownIsDirect ? term(cachedSample ? b : a, h) : 1.0;
  if (!(ownFactor > 0.0)) return 0.0;
  return own * ownFactor / (other + f * inner + g * direct);
}

}  // namespace bidir
}  // namespace lp
