// The film: resolution, crop window, reconstruction filter, and the accumulation buffers.
// Pixels hold filter-weighted sums (ImageBlock); light tracing adds to a separate splat
// buffer that is normalised by the number of samples per pixel when the image is developed.
#pragma once
#include "core/film/rfilter.h"
#include "core/image/image.h"
#include "core/math/vec.h"
#include "core/object.h"
#include "core/properties.h"
#include <memory>
#include <vector>

namespace lp {

// A rectangle of pixels with a border as wide as the filter, owned by one thread at a time.
class ImageBlock {
 public:
  ImageBlock() = default;
  ImageBlock(const Vec2i& offset, const Vec2i& size, const ReconstructionFilter* filter);
  void reset(const Vec2i& offset, const Vec2i& size);
  // Adds a radiance sample at a raster position of the full film.
  void put(const Point2& raster, const Spectrum& value);
  const Vec2i& offset() const { return offset_; }
  const Vec2i& size() const { return size_; }
  int border() const { return border_; }
  // Weighted sums (r, g, b, weight) including the border.
  const std::vector<glm::dvec4>& data() const { return data_; }
  void clear();
  // The sums as flat doubles (r, g, b, weight per pixel, border included): how one pass's block
  // is stored in a pass film and added to the sum of the passes (core/render/pass_film.h).
  size_t doubleCount() const { return data_.size() * 4; }
  void copyTo(double* out) const;
  void add(const double* sums);

 private:
  Vec2i offset_{0}, size_{0};
  int border_ = 0;
  const ReconstructionFilter* filter_ = nullptr;
  std::vector<glm::dvec4> data_;
};

// Light-image contributions recorded by one tile in order, merged in a fixed order so the
// result does not depend on which thread ran which tile.
struct Splat {
  Point2 raster;
  Spectrum value;
};
using SplatList = std::vector<Splat>;

class Film : public Object {
 public:
  explicit Film(const Properties& props);
  ObjectKind kind() const override { return ObjectKind::Film; }
  std::string toString() const override;

  Vec2i size() const { return size_; }             // full film resolution
  Vec2i cropOffset() const { return cropOffset_; }  // rendered window
  Vec2i cropSize() const { return cropSize_; }
  // Light tracing starts one emitter subpath per rendered pixel, but the sensor's importance is
  // normalised over the full film: each light-image sample is scaled by full / rendered pixels.
  float lightImageScale() const;
  const ReconstructionFilter& filter() const { return *filter_; }
  bool isHDR() const { return hdr_; }
  const std::string& typeName() const { return typeName_; }
  void setCropWindow(const Vec2i& offset, const Vec2i& size);

  // Accumulation (not thread-safe: the render loop merges blocks one at a time).
  void clear();
  // Clears the pixel sums but keeps the splats (pixels are re-merged from tile blocks).
  void clearPixels();
  void merge(const ImageBlock& block);
  void addSplats(const SplatList& splats);
  // The same spreading into another light image over the crop window (3 doubles per pixel), and
  // adding such an image to the film's: one pass's splats travel as an image, not as a list.
  void spreadSplats(const SplatList& splats, double* lightImage) const;
  void addLightImage(const double* lightImage);
  size_t lightImageDoubleCount() const { return size_t(cropSize_.x) * cropSize_.y * 3; }
  // The developed image over the crop window: sum / weight, plus splats * splatScale.
  Image develop(double splatScale) const;

 private:
  Vec2i size_{768, 576}, cropOffset_{0}, cropSize_{768, 576};
  std::shared_ptr<ReconstructionFilter> filter_;
  bool hdr_ = true;
  std::string typeName_;
  std::vector<glm::dvec4> pixels_;  // crop window: weighted rgb sums and weight
  std::vector<glm::dvec3> splats_;
};

}  // namespace lp
