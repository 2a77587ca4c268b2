// Texel storage and lookups shared by the `bitmap` texture and the `envmap` emitter: wrap
// modes, bilinear and nearest reconstruction, and the conversion of stored values to linear.
//
// Coordinates follow Mitsuba 0.6's bitmap texture: u grows with the column, v grows with the
// row, and row 0 is the top row of the image file; texel (x, y) is centred at
// ((x + 0.5) / width, (y + 0.5) / height). (Mitsuba's OBJ loader flips v on import,
// `flipTexCoords` = true, so in the OBJ file's own coordinates the top row sits at v = 1.)
#pragma once
#include "core/image/image.h"
#include "core/math/vec.h"
#include <string>
#include <vector>

namespace lp {

// What a lookup outside [0,1] sees (Mitsuba's wrapMode names).
enum class WrapMode { Repeat, Mirror, Clamp, Zero, One };

// Accepts Mitsuba's names, including the aliases black (= zero) and white (= one).
bool parseWrapMode(const std::string& name, WrapMode& mode);
const char* wrapModeName(WrapMode mode);

// How stored values become linear (Mitsuba's `gamma` parameter): 0 means automatic (sRGB
// decoding for display-encoded 8/16-bit files, values as stored for float files), -1 means the
// sRGB curve, a positive value g means value^g. The alpha channel (if any) stays as stored.
void linearizeImage(Image& image, float gamma);
// The sRGB curve or a power law, as linearizeImage applies it to one value.
float decodeStoredValue(float value, float gamma);

class TexelGrid {
 public:
  TexelGrid() = default;
  // Takes the image's pixels as they are (already linear).
  explicit TexelGrid(Image image);

  int width() const { return image_.width; }
  int height() const { return image_.height; }
  int channels() const { return image_.channels; }
  const Image& image() const { return image_; }

  // One texel; integer coordinates outside the grid are resolved by the wrap modes. Writes
  // channels() values.
  void fetch(int x, int y, WrapMode wrapU, WrapMode wrapV, float* out) const;
  // Bilinear interpolation between the four nearest texel centres.
  void bilinear(const Point2& uv, WrapMode wrapU, WrapMode wrapV, float* out) const;
  // The texel containing uv.
  void nearest(const Point2& uv, WrapMode wrapU, WrapMode wrapV, float* out) const;

  // Per-channel average and largest value over all texels.
  std::vector<float> channelMeans() const;
  std::vector<float> channelMaxima() const;

 private:
  Image image_;
};

// Resolves an integer texel index against [0, size) for one wrap mode. Returns -1 for Zero and
// -2 for One when the index lies outside.
int wrapTexelIndex(int index, int size, WrapMode mode);

}  // namespace lp
