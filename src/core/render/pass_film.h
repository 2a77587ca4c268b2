// One pass's share of the image as one flat array of doubles, so that it travels between the
// processes of a distributed render as it is (render_group.h): every tile's block sums (border
// included) in tile order, then the pass's light image over the crop window.
//
// The image is the sum of the passes' films, added in pass order by rank 0 whoever rendered
// them, and each pass's film depends only on (pixel, pass, seed) and the fixed tile order. So
// the image is the same bit for bit for any number of processes and threads.
#pragma once
#include "core/film/film.h"
#include <vector>

namespace lp {

// A film rectangle rendered by one thread at a time; its block holds the current pass only.
struct Tile {
  Vec2i offset, size;
  ImageBlock block;
  SplatList splats;
  bool renderedThisPass = false;
};

constexpr int TileSize = 32;

std::vector<Tile> makeTiles(const Film& film);

class PassFilm {
 public:
  PassFilm(const Film& film, const std::vector<Tile>& tiles);
  size_t doubleCount() const { return lightImageOffset_ + lightImageDoubles_; }
  // Writes the tiles' blocks and spreads their splats (in tile order) into `body`, which has
  // doubleCount() elements. Returns whether the pass has any splat (else the light image part
  // is zero and adding it can be skipped).
  bool store(const Film& film, const std::vector<Tile>& tiles, std::vector<double>& body);
  // Adds a body that store() wrote (here or on another rank) to the sums of the passes: the
  // per-tile `sums` (shaped like the tiles' blocks) and the film's light image.
  void addTo(const std::vector<double>& body, bool hasSplats, std::vector<ImageBlock>& sums, Film& film) const;

 private:
  std::vector<size_t> tileOffsets_;
  size_t lightImageOffset_ = 0, lightImageDoubles_ = 0;
  bool lightImageDirty_ = true;  // the body's light image part may hold an earlier pass's splats
};

}  // namespace lp
