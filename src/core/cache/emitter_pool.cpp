#include "core/cache/emitter_pool.h"
#include "core/bidir/connect.h"

namespace lp {
namespace cache {

void EmitterPool::reset(size_t paths) {
  paths_.assign(paths, {});
  pool_.clear();
}

void EmitterPool::setPath(size_t m, const bidir::PathVertex* vertices, int count) {
  paths_[m].assign(vertices, vertices + count);
}

void EmitterPool::collect(bool emitterVertices, bool innerVertices) {
  pool_.clear();
  for (size_t m = 0; m < paths_.size(); ++m) {
    if (emitterVertices && !paths_[m].empty()) {
      const bidir::PathVertex& y0 = paths_[m][0];
      if (bidir::cacheCanJoinEmitter(y0.emitter) && !isBlack(y0.beta)) pool_.push_back(PoolVertex{uint32_t(m), 1});
    }
    for (size_t i = 1; innerVertices && i < paths_[m].size(); ++i) {
      const bidir::PathVertex& v = paths_[m][i];
      if (bidir::canScatterSmoothly(v) && !isBlack(v.beta)) pool_.push_back(PoolVertex{uint32_t(m), uint32_t(i + 1)});
    }
  }
}

size_t EmitterPool::bytes() const {
  size_t b = pool_.size() * sizeof(PoolVertex);
  for (const auto& p : paths_) b += p.size() * sizeof(bidir::PathVertex);
  return b;
}

}  // namespace cache
}  // namespace lp
