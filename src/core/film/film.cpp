#include "core/film/film.h"
#include "core/plugin/builtin.h"
#include "core/plugin/plugin.h"
#include <cmath>
#include <sstream>

namespace lp {

ImageBlock::ImageBlock(const Vec2i& offset, const Vec2i& size, const ReconstructionFilter* filter) : filter_(filter) {
  // Pixels whose centre lies within the filter radius of a sample inside the block.
  border_ = filter ? std::max(0, int(std::ceil(filter->radius() - 0.5f))) : 0;
  reset(offset, size);
}

void ImageBlock::reset(const Vec2i& offset, const Vec2i& size) {
  offset_ = offset;
  size_ = size;
  data_.assign(size_t(size.x + 2 * border_) * size_t(size.y + 2 * border_), glm::dvec4(0.0));
}

void ImageBlock::clear() { std::fill(data_.begin(), data_.end(), glm::dvec4(0.0)); }

void ImageBlock::copyTo(double* out) const {
  for (const glm::dvec4& v : data_)
    for (int c = 0; c < 4; ++c) *out++ = v[c];
}

void ImageBlock::add(const double* sums) {
  for (glm::dvec4& v : data_)
    for (int c = 0; c < 4; ++c) v[c] += *sums++;
}

namespace {

// A filter reaches at most 2 * 8 + 1 pixels along an axis (its radius is at most 8,
// rfilter.cpp), one more or two where float rounding of raster -/+ radius crosses an integer
// (film coordinates are below 65536 + 8, where a float's step is 1/128).
constexpr int MaxFootprint = 19;
// A footprint wider than that comes only from a raster position far outside any film (where
// float steps exceed a pixel): such a sample is dropped rather than written past the tables.
bool footprintFits(int x0, int x1, int y0, int y1) {
  return x1 >= x0 && y1 >= y0 && x1 - x0 < MaxFootprint && y1 - y0 < MaxFootprint;
}

// The filter's values at the pixel centres first + 0.5 .. last + 0.5 relative to coordinate c,
// computed once per axis and sample: a separable filter's 2D weight is their product, which
// put() and spreadSplats() used to evaluate again for every pixel (20 and 64 exponentials a
// sample for the default Gaussian instead of 8). The values are the same floats, so the sums
// are the same bit for bit.
void filterValues(const ReconstructionFilter& filter, int first, int last, float c, float* out) {
  for (int i = first; i <= last; ++i) out[i - first] = filter.eval(float(i) + 0.5f - c);
}

}  // namespace

void ImageBlock::put(const Point2& raster, const Spectrum& value) {
  const float r = filter_->radius();
  const int w = size_.x + 2 * border_, h = size_.y + 2 * border_;
  // Pixel x has its centre at x + 0.5. The half-open test (-r, r] gives every sample exactly
  // one pixel under the box filter.
  const int x0 = std::max(int(std::floor(raster.x - 0.5f - r)) + 1, offset_.x - border_);
  const int x1 = std::min(int(std::floor(raster.x - 0.5f + r)), offset_.x + size_.x + border_ - 1);
  const int y0 = std::max(int(std::floor(raster.y - 0.5f - r)) + 1, offset_.y - border_);
  const int y1 = std::min(int(std::floor(raster.y - 0.5f + r)), offset_.y + size_.y + border_ - 1);
  if (!footprintFits(x0, x1, y0, y1)) return;
  float wx[MaxFootprint], wy[MaxFootprint];
  filterValues(*filter_, x0, x1, raster.x, wx);
  filterValues(*filter_, y0, y1, raster.y, wy);
  for (int y = y0; y <= y1; ++y) {
    if (wy[y - y0] == 0.f) continue;
    for (int x = x0; x <= x1; ++x) {
      const double weight = double(wy[y - y0]) * wx[x - x0];
      if (weight == 0.0) continue;
      const int lx = x - offset_.x + border_, ly = y - offset_.y + border_;
      if (lx < 0 || ly < 0 || lx >= w || ly >= h) continue;
      data_[size_t(ly) * w + lx] += glm::dvec4(glm::dvec3(value) * weight, weight);
    }
  }
}

Film::Film(const Properties& props) {
  typeName_ = props.pluginType();
  hdr_ = typeName_ != "ldrfilm";
  size_.x = props.getInt32("width", 768, 1, 65536);
  size_.y = props.getInt32("height", 576, 1, 65536);
  cropOffset_ = Vec2i(props.getInt32("cropOffsetX", 0, 0, size_.x - 1), props.getInt32("cropOffsetY", 0, 0, size_.y - 1));
  cropSize_ = Vec2i(props.getInt32("cropWidth", size_.x, 1, size_.x), props.getInt32("cropHeight", size_.y, 1, size_.y));
  // Each part is within the film now, so these sums cannot overflow.
  if (cropOffset_.x + cropSize_.x > size_.x || cropOffset_.y + cropSize_.y > size_.y)
    throw LoadError(props.location(), "the crop window lies outside the film");
  // Output-format keys: lightpath always writes float32 RGB EXR plus an sRGB PNG, so these
  // are read (and checked where it matters) but do not change the files.
  for (const char* key : {"banner", "attachLog", "highQualityEdges", "fileFormat", "pixelFormat", "componentFormat",
                          "tonemapMethod", "gamma", "exposure", "key", "burn", "label[0]"})
    props.markRead(key);
  auto filters = props.children(ObjectKind::RFilter);
  if (filters.size() > 1) throw LoadError(props.location(), "a film takes one <rfilter>");
  if (!filters.empty()) {
    filter_ = std::dynamic_pointer_cast<ReconstructionFilter>(filters[0]);
  } else {
    // Mitsuba 0.6's default reconstruction filter is the Gaussian (stddev 0.5).
    Properties fp("gaussian");
    fp.setLocation(props.location());
    filter_ = std::dynamic_pointer_cast<ReconstructionFilter>(
        PluginRegistry::instance().create(ObjectKind::RFilter, "gaussian", fp));
  }
  clear();
}

float Film::lightImageScale() const {
  return float(double(size_.x) * size_.y / (double(cropSize_.x) * cropSize_.y));
}

void Film::setCropWindow(const Vec2i& offset, const Vec2i& size) {
  cropOffset_ = offset;
  cropSize_ = size;
  clear();
}

void Film::clear() {
  pixels_.assign(size_t(cropSize_.x) * cropSize_.y, glm::dvec4(0.0));
  splats_.assign(size_t(cropSize_.x) * cropSize_.y, glm::dvec3(0.0));
}

void Film::clearPixels() { std::fill(pixels_.begin(), pixels_.end(), glm::dvec4(0.0)); }

void Film::merge(const ImageBlock& block) {
  const int b = block.border();
  const int w = block.size().x + 2 * b;
  const auto& data = block.data();
  for (int ly = 0; ly < block.size().y + 2 * b; ++ly) {
    const int y = block.offset().y - b + ly - cropOffset_.y;
    if (y < 0 || y >= cropSize_.y) continue;
    for (int lx = 0; lx < w; ++lx) {
      const int x = block.offset().x - b + lx - cropOffset_.x;
      if (x < 0 || x >= cropSize_.x) continue;
      pixels_[size_t(y) * cropSize_.x + x] += data[size_t(ly) * w + lx];
    }
  }
}

void Film::addSplats(const SplatList& splats) { spreadSplats(splats, &splats_[0].x); }

void Film::addLightImage(const double* lightImage) {
  for (glm::dvec3& v : splats_)
    for (int c = 0; c < 3; ++c) v[c] += *lightImage++;
}

void Film::spreadSplats(const SplatList& splats, double* lightImage) const {
  const float r = filter_->radius();
  float wx[MaxFootprint], wy[MaxFootprint];
  for (const Splat& s : splats) {
    // Spread with the reconstruction filter, normalised so each splat keeps its energy.
    const int x0 = int(std::floor(s.raster.x - 0.5f - r)) + 1, x1 = int(std::floor(s.raster.x - 0.5f + r));
    const int y0 = int(std::floor(s.raster.y - 0.5f - r)) + 1, y1 = int(std::floor(s.raster.y - 0.5f + r));
    if (!footprintFits(x0, x1, y0, y1)) continue;
    filterValues(*filter_, x0, x1, s.raster.x, wx);
    filterValues(*filter_, y0, y1, s.raster.y, wy);
    double total = 0.0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) total += double(wy[y - y0]) * wx[x - x0];
    if (!(total > 0.0)) continue;
    for (int y = y0; y <= y1; ++y) {
      const int cy = y - cropOffset_.y;
      if (cy < 0 || cy >= cropSize_.y) continue;
      for (int x = x0; x <= x1; ++x) {
        const int cx = x - cropOffset_.x;
        if (cx < 0 || cx >= cropSize_.x) continue;
        const double w = double(wy[y - y0]) * wx[x - x0];
        if (w == 0.0) continue;
        double* p = lightImage + (size_t(cy) * cropSize_.x + cx) * 3;
        for (int c = 0; c < 3; ++c) p[c] += double(s.value[c]) * (w / total);
      }
    }
  }
}

Image Film::develop(double splatScale) const {
  Image img(cropSize_.x, cropSize_.y, 3);
  for (size_t i = 0; i < pixels_.size(); ++i) {
    const glm::dvec4& p = pixels_[i];
    const glm::dvec3 v = (p.w > 0.0 ? glm::dvec3(p) / p.w : glm::dvec3(0.0)) + splats_[i] * splatScale;
    for (int c = 0; c < 3; ++c) img.pixels[i * 3 + c] = float(v[c]);
  }
  return img;
}

std::string Film::toString() const {
  std::ostringstream os;
  os << typeName_ << "[" << size_.x << "x" << size_.y;
  if (cropSize_ != size_) os << ", crop " << cropSize_.x << "x" << cropSize_.y << "+" << cropOffset_.x << "+" << cropOffset_.y;
  os << ", rfilter=" << filter_->toString() << "]";
  return os.str();
}

namespace {
// hdrfilm and ldrfilm: the same film (their parameters are documented in the registrations).
class HDRFilm final : public Film {
 public:
  using Film::Film;
};
}  // namespace

LP_REGISTER_BUILTIN(Film, "hdrfilm", HDRFilm, "Film: float32 RGB EXR output with a PNG preview beside it.\n"
                    "- width (integer, 768), height (integer, 576): resolution\n"
                    "- cropOffsetX, cropOffsetY, cropWidth, cropHeight (integer): render a window only\n"
                    "- (rfilter child, gaussian): reconstruction filter\n"
                    "- fileFormat, pixelFormat, componentFormat, banner, attachLog, highQualityEdges, and ldrfilm's "
                    "tonemapMethod, gamma, exposure, key, burn: accepted, ignored");
LP_REGISTER_BUILTIN(Film, "ldrfilm", HDRFilm, "Same as hdrfilm (lightpath writes EXR and PNG for both).\n"
                    "- width, height, crop window, rfilter: as hdrfilm\n"
                    "- tonemapMethod, gamma, exposure, key, burn, and hdrfilm's fileFormat, pixelFormat, "
                    "componentFormat, banner, attachLog, highQualityEdges: accepted, ignored");

}  // namespace lp
