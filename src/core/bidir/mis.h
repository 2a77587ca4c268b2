// Multiple importance sampling weights over all strategies (s, t) of one bidirectional path,
// by the ratio sweep of Veach and Guibas ("Optimally Combining Sampling Techniques for Monte
// Carlo Rendering", SIGGRAPH 1995; Veach's thesis, sec. 10.2): with p_s the density of the
// full path under the strategy that takes s vertices from the emitter side,
//   p_{s+1} / p_s = pLight(x_s) / pSensor(x_s),
// so every p_i / p_s follows from one pass in each direction, in O(n), without ever forming
// the (tiny) absolute path densities. The sweep runs in double precision.
//
// Per-strategy sample counts implement the generalised (and the correlated) balance heuristic
// of Popov et al., "Probabilistic Connections for Bidirectional Path Tracing" (EGSR 2015), as
// written in the PCBPT thesis, eq. 3.7 and 3.8: w_s = c_s p_s / sum_i c_i p_i, where c_i = N_i
// for uncorrelated strategies and 1 for correlated ones. BDPT passes c_i = 1 everywhere.
#pragma once
#include <cstdint>
#include <string>

namespace lp {
namespace bidir {

enum class MisHeuristic : uint8_t { Balance, Power };

// Parses "balance" / "power"; returns false for anything else.
bool parseMisHeuristic(const std::string& name, MisHeuristic& out);
const char* misHeuristicName(MisHeuristic h);

// One vertex x_i of the full path x_0 (on the emitter) ... x_{n-1} (on the sensor), as the MIS
// weights see it: the area-measure densities with which the emitter-side walk (pdfLight) and
// the sensor-side walk (pdfSensor) would have generated it. pdfSensor(x_0) = 0 marks an
// emitter that the sensor walk cannot hit (delta position or direction); pdfLight(x_{n-1}) = 0
// a sensor that light paths cannot hit (pinhole). `delta` marks a vertex scattered by a delta
// lobe: no strategy may connect at it (Veach's thesis, sec. 10.3.5).
struct MisVertex {
  double pdfLight = 0.0;
  double pdfSensor = 0.0;
  bool delta = false;
};

// Whether the strategy with s emitter-side vertices can produce the path at all.
bool strategyFeasible(const MisVertex* path, int n, int s);

// The weight of strategy s (0 <= s <= n) for the path of n vertices. `counts` holds n + 1 sample
// counts indexed by s (nullptr: all one). Infeasible strategies weigh 0 and contribute nothing
// to the denominator. The weights of all strategies of a path sum to one.
double misWeight(const MisVertex* path, int n, int s, const double* counts = nullptr,
                 MisHeuristic heuristic = MisHeuristic::Balance);

// The terms of misWeight's sum for strategy s, split into the inner strategies (s >= 2 and
// n - s >= 2, the ones pcbpt's cache makes) and the rest, so that the weight under any count c
// of the inner strategies follows without another sweep: with f = c (balance) or c^2 (power),
//   w(c) = own * (inner(s) ? f : 1) / (other + f * inner).
// `counts` are those of every inner and direct count one (StrategyCounts with innerCount = 1 and
// no cached direct technique). own = 0:
// the strategy cannot produce the path (or takes no samples).
//
// The term of s = 1 with t >= 2 (next-event estimation, and pcbpt's cache joining emitter
// vertices, StrategyCounts in strategies.h) is kept apart too, with its count one: with the
// techniques' counts a (next-event estimation) and b (the cache) it becomes g = a + b (balance)
// or a^2 + b^2 (power), and a sample of technique x in {a, b} takes the share x / (a + b)
// (x^2 / (a^2 + b^2)).
struct MisTerms {
  double own = 0.0, inner = 0.0, direct = 0.0, other = 0.0;
  bool ownIsInner = false, ownIsDirect = false;
  double weight(double innerCount, MisHeuristic h) const { return weight(innerCount, 1.0, 0.0, false, h); }
  // `cachedSample`: the sample is the cache's technique of s = 1 (b), else next-event estimation (a).
  double weight(double innerCount, double plainDirect, double cachedDirect, bool cachedSample, MisHeuristic h) const;
};
MisTerms misTerms(const MisVertex* path, int n, int s, const double* counts = nullptr,
                  MisHeuristic heuristic = MisHeuristic::Balance);

}  // namespace bidir
}  // namespace lp
