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
  // Images over the film's rendered crop window for path lengths 1 .. maxLength (0: none),
  // plus one weighted image of every length for each name in `parts` (an integrator's split of
  // its samples by where they come from, e.g. pcbpt's cache connections and bdpt strategies).
  void configure(const Film& film, int maxLength, std::vector<std::string> parts = {});
  bool enabled() const { return maxLength_ > 0; }
  // Thread-safe: each thread writes its own buffers. Contributions of longer paths are ignored.
  // Light-image samples (splat) are scaled like the film scales them (Film::lightImageScale).
  void add(int s, int t, const Point2& raster, const Spectrum& weighted, const Spectrum& unweighted, bool splat) const;
  // A weighted sample of part `part` (an index into configure's names; -1: none).
  void addToPart(int part, const Point2& raster, const Spectrum& weighted, bool splat) const;
  // Images normalised by 1 / passes, named "s<s>-t<t>-weighted" and "s<s>-t<t>-unweighted", and
  // "part-<name>" for the parts.
  std::vector<std::pair<std::string, Image>> images(uint32_t passes) const;

 private:
  int strategyIndex(int s, int t) const;  // -1 outside the recorded lengths
  int strategyCount() const;
  Vec2i offset_{0}, size_{0};
  int maxLength_ = 0;
  float splatScale_ = 1.f;
  std::vector<std::string> parts_;
  mutable tbb::enumerable_thread_specific<std::vector<double>> buffers_, partBuffers_;
  // Sums the threads' buffers at `offset` (one rgb image) into an image scaled by `scale`.
  Image merged(const tbb::enumerable_thread_specific<std::vector<double>>& buffers, size_t offset, double scale) const;
};

}  // namespace bidir
}  // namespace lp
