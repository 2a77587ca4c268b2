// Debug output of the bidirectional integrators (strategies = true): for every strategy (s, t) of the path lengths
// 1 .. maxLength, the MIS-weighted and the unweighted contributions as separate images, like
// Mitsuba 0.6's bdpt debug mode. Contributions land in the pixel that contains their film
// position (box reconstruction), so with a box film filter the weighted images of all
// strategies add up to the rendered image. Accumulated per thread, merged at the end.
#pragma once
#include "core/film/film.h"
#include "core/image/image.h"
#include "core/math/vec.h"
#include <string>
#include <tbb/enumerable_thread_specific.h>
#include <utility>
#include <vector>

namespace lp {
namespace bidir {

class StrategyImages {
 public:
  // Images over the film's rendered crop window for path lengths 1 .. maxLength (0: none).
  void configure(const Film& film, int maxLength);
  bool enabled() const { return maxLength_ > 0; }
  // Thread-safe: each thread writes its own buffers. Contributions of longer paths are ignored.
  // Light-image samples (splat) are scaled like the film scales them (Film::lightImageScale).
  void add(int s, int t, const Point2& raster, const Spectrum& weighted, const Spectrum& unweighted, bool splat) const;
  // Images normalised by 1 / passes, named "s<s>-t<t>-weighted" and "s<s>-t<t>-unweighted".
  std::vector<std::pair<std::string, Image>> images(uint32_t passes) const;

 private:
  int strategyIndex(int s, int t) const;  // -1 outside the recorded lengths
  int strategyCount() const;
  Vec2i offset_{0}, size_{0};
  int maxLength_ = 0;
  float splatScale_ = 1.f;
  mutable tbb::enumerable_thread_specific<std::vector<double>> buffers_;
};

}  // namespace bidir
}  // namespace lp
