// Per-thread storage for the subpaths and the MIS view of one pixel sample: allocated once per
// thread, reused by every sample, so the inner loop never touches the heap.
#pragma once
#include "core/bidir/mis.h"
#include "core/bidir/vertex.h"

namespace lp {
namespace bidir {

// Longest subpath the storage holds (vertices). With maxDepth = -1 (unbounded) the walks stop
// here; Russian roulette makes paths of this length vanishingly rare.
constexpr int MaxSubpathVertices = 256;

struct PathStorage {
  PathVertex sensor[MaxSubpathVertices];
  PathVertex emitter[MaxSubpathVertices];
  MisVertex mis[2 * MaxSubpathVertices + 1];
  double counts[2 * MaxSubpathVertices + 2];
};

// This thread's storage (created on first use, kept for the thread's lifetime).
PathStorage& threadPathStorage();

}  // namespace bidir
}  // namespace lp
