// `bitmap`: an image file as a texture (Mitsuba 0.6's bitmap plugin).
#include "core/image/image.h"
#include "core/plugin/builtin.h"
#include "core/file_cache.h"
#include "core/texture/bitmap_texels.h"
#include "core/texture/bitmap_uv.h"
#include "core/texture/texture.h"
#include "core/xml/paths.h"
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

namespace lp {
namespace {

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// Mitsuba names the channels Y (grey), Y A, R G B, R G B A.
std::vector<std::string> channelNames(int channels) {
  switch (channels) {
    case 1: return {"y"};
    case 2: return {"y", "a"};
    case 3: return {"r", "g", "b"};
    default: return {"r", "g", "b", "a"};
  }
}

enum class Filter { Bilinear, Nearest };

class BitmapTexture final : public Texture {
 public:
  explicit BitmapTexture(const Properties& props) {
    filename_ = resolvePath(props, "filename");
    gamma_ = props.getFloat("gamma", 0.f);
    if (!(gamma_ == 0.f || gamma_ == -1.f || gamma_ > 0.f))
      props.fail("gamma", "\"gamma\" must be positive, or -1 for sRGB (got " + std::to_string(gamma_) + ")");
    channel_ = lowerCase(props.getString("channel", ""));
    // One decode per file, gamma and channel while the scene builds (file_cache.h): textures
    // that name the same file share its texels (living-room-2 names Frame.jpg four times).
    char gammaKey[32];
    std::snprintf(gammaKey, sizeof gammaKey, "%a", double(gamma_));
    texels_ = cachedLoad<Texels>(std::string("bitmap\n") + gammaKey + "\n" + channel_ + "\n" + filename_,
                                 [&] { return decode(props); });

    const std::string filter = lowerCase(props.getString("filterType", "ewa"));
    if (filter == "ewa" || filter == "trilinear" || filter == "bilinear") filter_ = Filter::Bilinear;
    else if (filter == "nearest") filter_ = Filter::Nearest;
    else props.fail("filterType", "unknown filterType \"" + filter + "\"; use ewa, trilinear, bilinear or nearest");
    filterName_ = filter;
    props.markRead("maxAnisotropy");
    props.markRead("cache");

    const std::string both = props.getString("wrapMode", "repeat");
    wrapU_ = readWrapMode(props, "wrapModeU", props.getString("wrapModeU", both), "wrapMode");
    wrapV_ = readWrapMode(props, "wrapModeV", props.getString("wrapModeV", both), "wrapMode");
    uv_ = UvTransform::fromProperties(props);

  }

  Spectrum eval(const SurfaceInteraction& si) const override {
    float texel[4];
    lookup(uv_.apply(si.uv), texel);
    return texels_->monochrome ? Spectrum(texel[0]) : Spectrum(texel[0], texel[1], texel[2]);
  }

  float evalFloat(const SurfaceInteraction& si) const override {
    float texel[4];
    lookup(uv_.apply(si.uv), texel);
    return texels_->monochrome ? texel[0] : (texel[0] + texel[1] + texel[2]) / 3.f;
  }

  Spectrum mean() const override { return texels_->mean; }
  float maximum() const override { return texels_->maximum; }

  std::string toString() const override {
    std::ostringstream os;
    os << "bitmap[filename=\"" << filename_ << "\", " << texels_->grid.width() << "x" << texels_->grid.height() << "x"
       << texels_->grid.channels() << ", gamma=" << (gamma_ == 0.f ? std::string("auto") : std::to_string(gamma_))
       << ", filterType=" << filterName_ << (filter_ == Filter::Bilinear ? " (bilinear, full resolution)" : "")
       << ", wrapModeU=" << wrapModeName(wrapU_) << ", wrapModeV=" << wrapModeName(wrapV_) << ", " << uv_.toString();
    if (!channel_.empty()) os << ", channel=" << channel_;
    os << "]";
    return os.str();
  }

 private:
  // The file's texels as the texture reads them (linear, the chosen channel) and their statistics.
  struct Texels {
    TexelGrid grid;
    bool monochrome = false;
    Spectrum mean{0.f};
    float maximum = 0.f;
  };

  Texels decode(const Properties& props) const {
    const SourceLocation& where = props.location("filename");
    Image image = readSceneImage(filename_, where);
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4)
      throw LoadError(where, "\"" + filename_ + "\" has " + std::to_string(image.channels) +
                                 " channels; a bitmap texture needs 1 to 4");
    linearizeImage(image, gamma_);
    if (!channel_.empty()) image = extractChannel(image, props);
    Texels t;
    t.monochrome = image.channels < 3;
    // A grey+alpha image without a channel choice is used as grey; RGBA as RGB.
    t.grid = TexelGrid(std::move(image));
    const std::vector<float> means = t.grid.channelMeans(), maxima = t.grid.channelMaxima();
    t.mean = t.monochrome ? Spectrum(means[0]) : Spectrum(means[0], means[1], means[2]);
    t.maximum = t.monochrome ? maxima[0] : std::max(maxima[0], std::max(maxima[1], maxima[2]));
    return t;
  }

  void lookup(const Point2& uv, float* texel) const {
    if (filter_ == Filter::Nearest) texels_->grid.nearest(uv, wrapU_, wrapV_, texel);
    else texels_->grid.bilinear(uv, wrapU_, wrapV_, texel);
  }

  Image extractChannel(const Image& image, const Properties& props) const {
    const std::vector<std::string> names = channelNames(image.channels);
    auto found = std::find(names.begin(), names.end(), channel_);
    // Grey images answer to r, g and b too: all three are the grey value.
    int index = found == names.end() ? -1 : int(found - names.begin());
    if (index < 0 && image.channels <= 2 && (channel_ == "r" || channel_ == "g" || channel_ == "b")) index = 0;
    if (index < 0) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      props.fail("channel", "\"" + filename_ + "\" has no channel \"" + channel_ + "\"; it has: " + list);
    }
    Image single(image.width, image.height, 1);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) single.at(x, y, 0) = image.at(x, y, index);
    return single;
  }

  static WrapMode readWrapMode(const Properties& props, const std::string& key, const std::string& value,
                               const std::string& fallbackKey) {
    WrapMode mode;
    if (!parseWrapMode(lowerCase(value), mode)) {
      const std::string where = props.has(key) ? key : fallbackKey;
      props.fail(where, "unknown wrap mode \"" + value + "\"; use repeat, mirror, clamp, zero or one");
    }
    return mode;
  }

  std::string filename_, channel_, filterName_;
  float gamma_ = 0.f;
  std::shared_ptr<const Texels> texels_;
  Filter filter_ = Filter::Bilinear;
  WrapMode wrapU_ = WrapMode::Repeat, wrapV_ = WrapMode::Repeat;
  UvTransform uv_;
};

}  // namespace

LP_REGISTER_BUILTIN(Texture, "bitmap", BitmapTexture,
                    "Image texture (PNG, JPEG, OpenEXR, Radiance HDR), Mitsuba 0.6 conventions.\n"
                    "- filename (string): the image, relative to the scene file\n"
                    "- gamma (float, automatic): 1 linear, -1 sRGB, g > 0 decodes value^g; automatic = sRGB for "
                    "8/16-bit PNG/JPEG, linear for EXR/HDR\n"
                    "- filterType (string, ewa): ewa | trilinear | bilinear -> bilinear at full resolution; nearest\n"
                    "- wrapMode, wrapModeU, wrapModeV (string, repeat): repeat | mirror | clamp | zero | one\n"
                    "- uscale, vscale, uoffset, voffset (float, 1 1 0 0): uv' = uv * scale + offset\n"
                    "- channel (string, all): r | g | b | a | y: a monochrome texture from one channel\n"
                    "- maxAnisotropy, cache: accepted and ignored");

}  // namespace lp
