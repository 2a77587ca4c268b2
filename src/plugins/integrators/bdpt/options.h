// The parameters of `bdpt` (Mitsuba 0.6's names, defaults and meaning, plus the debug outputs).
#pragma once
#include "core/bidir/mis.h"
#include "core/properties.h"
#include <string>
#include <utility>
#include <vector>

namespace lp {

struct BdptOptions {
  int maxDepth = -1;         // longest path in segments; -1 = unbounded
  int rrDepth = 5;           // Russian roulette from this depth on
  bool lightImage = true;    // strategies t = 1 (emitter subpaths connected to the sensor)
  bool sampleDirect = true;  // s = 1 by next-event estimation instead of the emitter subpath's y_0
  bidir::MisHeuristic heuristic = bidir::MisHeuristic::Balance;
  bool strategies = false;   // per-(s, t) images through extraImages()
  int strategyMaxDepth = 5;  // path lengths that get per-strategy images
  bool innerOnly = false;    // only s >= 2 and t >= 2 contribute (weights still over all strategies)

  // Vertices each walk may make: z_0 .. z_maxDepth and y_0 .. y_{maxDepth-1}.
  int sensorVertices() const;
  int emitterVertices() const;
  std::vector<std::pair<std::string, std::string>> parameters() const;
};

BdptOptions readBdptOptions(const Properties& props);

}  // namespace lp
