#include "core/render/pass_film.h"
#include <algorithm>
#include <tbb/parallel_for.h>

namespace lp {

std::vector<Tile> makeTiles(const Film& film) {
  std::vector<Tile> tiles;
  const Vec2i off = film.cropOffset(), size = film.cropSize();
  for (int y = 0; y < size.y; y += TileSize)
    for (int x = 0; x < size.x; x += TileSize) {
      const Vec2i o(off.x + x, off.y + y);
      const Vec2i s(std::min(TileSize, size.x - x), std::min(TileSize, size.y - y));
      tiles.push_back(Tile{o, s, ImageBlock(o, s, &film.filter()), {}, false});
    }
  return tiles;
}

PassFilm::PassFilm(const Film& film, const std::vector<Tile>& tiles) {
  size_t offset = 0;
  for (const Tile& t : tiles) {
    tileOffsets_.push_back(offset);
    offset += t.block.doubleCount();
  }
  lightImageOffset_ = offset;
  lightImageDoubles_ = film.lightImageDoubleCount();
}

bool PassFilm::store(const Film& film, const std::vector<Tile>& tiles, std::vector<double>& body) {
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) { tiles[i].block.copyTo(body.data() + tileOffsets_[i]); });
  double* light = body.data() + lightImageOffset_;
  if (lightImageDirty_) std::fill(light, light + lightImageDoubles_, 0.0);
  bool any = false;
  for (const Tile& t : tiles) {
    film.spreadSplats(t.splats, light);
    any = any || !t.splats.empty();
  }
  lightImageDirty_ = any;
  return any;
}

void PassFilm::addTo(const std::vector<double>& body, bool hasSplats, std::vector<ImageBlock>& sums, Film& film) const {
  // Each tile's sum is its own: adding them on several threads keeps every addition's order.
  tbb::parallel_for(size_t(0), sums.size(), [&](size_t i) { sums[i].add(body.data() + tileOffsets_[i]); });
  if (hasSplats) film.addLightImage(body.data() + lightImageOffset_);
}

}  // namespace lp
