// `envmap`: an environment emitter from a latitude-longitude image (Mitsuba 0.6's envmap).
// Orientation and sampling: see sunsky/latlong_map.h.
#include "core/emitter/sunsky/latlong_emitter.h"
#include "core/image/image.h"
#include "core/plugin/builtin.h"
#include "core/xml/paths.h"
#include <sstream>

namespace lp {
namespace {

LatLongMap loadMap(const Properties& props) {
  const std::string path = resolvePath(props, "filename");
  const SourceLocation& where = props.location("filename");
  Image image = readSceneImage(path, where);
  const float gamma = props.getFloat("gamma", 0.f);
  if (!(gamma == 0.f || gamma == -1.f || gamma > 0.f))
    props.fail("gamma", "\"gamma\" must be positive, or -1 for sRGB");
  linearizeImage(image, gamma);
  const float scale = props.getFloat("scale", 1.f);
  if (!(scale >= 0.f) || !std::isfinite(scale)) props.fail("scale", "\"scale\" must be finite and not negative");
  if (props.has("intensityScale"))
    props.fail("intensityScale", "\"intensityScale\" was renamed \"scale\" in Mitsuba 0.5; use scale");
  props.markRead("cache");
  const Transform toWorld = props.getTransform("toWorld", Transform());
  try {
    LatLongMap map(std::move(image), toWorld, scale);
    const Spectrum total = map.integral();
    if (!isFinite(total)) throw LoadError(where, "\"" + path + "\" contains NaN or infinite values");
    if (!(maxComponent(total) > 0.f)) throw LoadError(where, "the environment map \"" + path + "\" is black");
    return map;
  } catch (const LoadError& e) {
    if (e.where().valid()) throw;
    throw LoadError(where, e.what());
  }
}

class EnvMapEmitter final : public LatLongEmitter {
 public:
  explicit EnvMapEmitter(const Properties& props)
      : LatLongEmitter(loadMap(props), readSamplingWeight(props)), filename_(props.getString("filename")) {}

  std::string toString() const override {
    std::ostringstream os;
    os << "envmap[filename=\"" << filename_ << "\", " << map_.width() << "x" << map_.height()
       << ", scale=" << map_.scale() << ", toWorld=" << (map_.toWorld().isIdentity() ? "identity" : "set") << "]";
    return os.str();
  }

 private:
  std::string filename_;
};

}  // namespace

LP_REGISTER_BUILTIN(Emitter, "envmap", EnvMapEmitter,
                    "Environment emitter from a latitude-longitude image (Mitsuba 0.6 orientation: +Y up, "
                    "u = 0 towards -Z, u = 1/4 towards +X).\n"
                    "- filename (string): EXR or HDR (PNG/JPEG accepted), relative to the scene file\n"
                    "- scale (float, 1): multiplies the radiance\n"
                    "- toWorld (transform, identity): a rotation of the map\n"
                    "- gamma (float, automatic): as for the bitmap texture\n"
                    "- samplingWeight (float, 1): multiplies this emitter's share in light selection\n"
                    "- cache: accepted and ignored");

}  // namespace lp
