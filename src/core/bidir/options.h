// The parameters every bidirectional integrator (bdpt, pcbpt) shares: Mitsuba 0.6's names,
// defaults and meaning, plus the inner-path mode and the per-strategy debug images.
#pragma once
#include "core/bidir/mis.h"
#include "core/properties.h"
#include <string>
#include <utility>
#include <vector>

namespace lp {
namespace bidir {

struct BidirOptions {
  int maxDepth = -1;         // longest path in segments, as the scene gave it; -1 = unbounded
  int rrDepth = 5;           // Russian roulette from this depth on
  bool lightImage = true;    // strategies t = 1 (emitter subpaths connected to the sensor)
  bool sampleDirect = true;  // s = 1 by next-event estimation instead of the emitter subpath's y_0
  MisHeuristic heuristic = MisHeuristic::Balance;
  bool strategies = false;   // per-(s, t) images through extraImages()
  int strategyMaxDepth = 5;  // path lengths that get per-strategy images
  bool innerOnly = false;    // only s >= 2 and t >= 2 contribute (weights still over all strategies)

  // maxDepth in the three units its users need, converted here only:
  // the longest path in segments (unbounded: longer than any two stored subpaths can make),
  int maxLength() const;
  // the vertices each walk may make: z_0 .. z_maxDepth and y_0 .. y_{maxDepth-1},
  int sensorVertices() const;
  int emitterVertices() const;
  // and the longest path that gets per-strategy images (0: none).
  int strategyImageLength() const;

  // (name, value) pairs for the EXR header, and the "maxDepth=..., ..." part of toString().
  std::vector<std::pair<std::string, std::string>> parameters() const;
  std::string describe() const;
};

// Reads and validates the shared parameters (file:line errors through Properties::fail).
BidirOptions readBidirOptions(const Properties& props);

// The plugin-description lines of the shared parameters, for LP_EXPORT_PLUGIN.
#define LP_BIDIR_OPTIONS_DOC                                                                                  \
  "- maxDepth (integer, -1): longest path in segments; 1 = emitters seen directly, -1 = unbounded\n"          \
  "- rrDepth (integer, 5): path depth from which Russian roulette starts (both subpaths)\n"                   \
  "- lightImage (boolean, true): connect emitter subpaths to the sensor (t = 1, splatted)\n"                  \
  "- sampleDirect (boolean, true): s = 1 by direct emitter sampling instead of the emitter subpath\n"         \
  "- misHeuristic (string, balance): balance or power\n"                                                      \
  "- strategies (boolean, false): write per-(s, t) weighted and unweighted images\n"                          \
  "- strategyMaxDepth (integer, 5): longest path length with per-strategy images\n"                           \
  "- inner (boolean, false): keep only strategies with s >= 2 and t >= 2 (weights over all)"

}  // namespace bidir
}  // namespace lp
