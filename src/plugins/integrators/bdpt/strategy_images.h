// Debug output of `bdpt` (strategies = true): for every strategy (s, t) of the path lengths
// 1 .. maxLength, the MIS-weighted and the unweighted contributions as separate images, like
// Mitsuba 0.6's bdpt debug mode. Contributions land in the pixel that contains their film
// position (box reconstruction), so with a box film filter the weighted images of all
// strategies add up to the rendered image. Accumulated per thread, merged at the end.
#pragma once
#include "core/image/image.h"
#include "core/math/vec.h"
#include <string>
#include <tbb/enumerable_thread_specific.h>
#include <utility>
#include <vector>

namespace lp {

class StrategyImages {
 public:
  // Film size (light-image positions) and the rendered crop window.
  void configure(const Vec2i& cropOffset, const Vec2i& cropSize, int maxLength);
  bool enabled() const { return maxLength_ > 0; }
  // Thread-safe: each thread writes its own buffers. Contributions of longer paths are ignored.
  void add(int s, int t, const Point2& raster, const Spectrum& weighted, const Spectrum& unweighted) const;
  // Images normalised by 1 / passes, named "s<s>-t<t>-weighted" and "s<s>-t<t>-unweighted".
  std::vector<std::pair<std::string, Image>> images(uint32_t passes) const;

 private:
  int strategyIndex(int s, int t) const;  // -1 outside the recorded lengths
  int strategyCount() const;
  Vec2i offset_{0}, size_{0};
  int maxLength_ = 0;
  mutable tbb::enumerable_thread_specific<std::vector<double>> buffers_;
};

}  // namespace lp
