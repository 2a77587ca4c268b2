#include "bdpt.h"
#include "core/plugin/plugin.h"
#include "core/scene/scene.h"
#include <sstream>

namespace lp {

BidirectionalPathTracer::BidirectionalPathTracer(const Properties& props) : options_(readBdptOptions(props)) {}

void BidirectionalPathTracer::preprocess(const Scene& scene, const Sampler&) {
  const Film& film = scene.sensor().film();
  const Vec2i full = film.size(), crop = film.cropSize();
  splatScale_ = float(double(full.x) * full.y / (double(crop.x) * crop.y));
  int lengths = options_.strategyMaxDepth;
  if (options_.maxDepth > 0) lengths = std::min(lengths, options_.maxDepth);
  images_.configure(film.cropOffset(), crop, options_.strategies ? lengths : 0);
}

double BidirectionalPathTracer::weight(const bidir::MisVertex* mis, int n, int s, double* counts) const {
  if (options_.lightImage) return bidir::misWeight(mis, n, s, nullptr, options_.heuristic);
  for (int i = 0; i <= n; ++i) counts[i] = 1.0;
  counts[n - 1] = 0.0;  // t = 1 is not sampled
  return bidir::misWeight(mis, n, s, counts, options_.heuristic);
}

std::string BidirectionalPathTracer::toString() const {
  std::ostringstream os;
  os << "bdpt[maxDepth=" << options_.maxDepth << ", rrDepth=" << options_.rrDepth
     << ", lightImage=" << (options_.lightImage ? "true" : "false")
     << ", sampleDirect=" << (options_.sampleDirect ? "true" : "false")
     << ", misHeuristic=" << bidir::misHeuristicName(options_.heuristic) << (options_.innerOnly ? ", inner" : "")
     << (options_.strategies ? ", strategies" : "") << "]";
  return os.str();
}

}  // namespace lp

LP_EXPORT_PLUGIN(integrator, "bdpt", lp::BidirectionalPathTracer,
                 "Bidirectional path tracer: every strategy (s, t), combined by multiple importance sampling.\n"
                 "- maxDepth (integer, -1): longest path in segments; 1 = emitters seen directly, -1 = unbounded\n"
                 "- rrDepth (integer, 5): path depth from which Russian roulette starts (both subpaths)\n"
                 "- lightImage (boolean, true): connect emitter subpaths to the sensor (t = 1, splatted)\n"
                 "- sampleDirect (boolean, true): s = 1 by direct emitter sampling instead of the emitter subpath\n"
                 "- misHeuristic (string, balance): balance or power\n"
                 "- strategies (boolean, false): write per-(s, t) weighted and unweighted images\n"
                 "- strategyMaxDepth (integer, 5): longest path length with per-strategy images\n"
                 "- inner (boolean, false): keep only strategies with s >= 2 and t >= 2 (weights over all)")
