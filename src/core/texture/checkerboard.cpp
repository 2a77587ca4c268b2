// `checkerboard`: a procedural two-colour checkerboard (Mitsuba 0.6's checkerboard plugin).
#include "core/plugin/builtin.h"
#include "core/texture/bitmap_uv.h"
#include "core/texture/texture.h"
#include <sstream>

namespace lp {
namespace {

class Checkerboard final : public Texture {
 public:
  explicit Checkerboard(const Properties& props) {
    color0_ = props.getColor("color0", Spectrum(0.4f));
    color1_ = props.getColor("color1", Spectrum(0.2f));
    uv_ = UvTransform::fromProperties(props);
  }

  // Each unit square of uv holds 2 x 2 cells. The cell index truncates towards zero (as
  // Mitsuba's integer cast does), so the cells straddling u = 0 or v = 0 are twice as wide;
  // scenes that keep uv >= 0 never notice.
  Spectrum eval(const SurfaceInteraction& si) const override {
    const Point2 uv = uv_.apply(si.uv);
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return color1_;
    const bool oddU = parity(uv.x), oddV = parity(uv.y);
    return oddU == oddV ? color0_ : color1_;
  }
  Spectrum mean() const override { return 0.5f * (color0_ + color1_); }
  float maximum() const override { return std::max(maxComponent(color0_), maxComponent(color1_)); }
  std::string toString() const override {
    std::ostringstream os;
    os << "checkerboard[color0=(" << color0_.x << ", " << color0_.y << ", " << color0_.z << "), color1=("
       << color1_.x << ", " << color1_.y << ", " << color1_.z << "), " << uv_.toString() << "]";
    return os.str();
  }

 private:
  static bool parity(float coordinate) {
    // Clamp before the integer cast so huge values stay defined behaviour.
    const double scaled = std::max(-1e9, std::min(1e9, double(coordinate) * 2.0));
    const long long cell = (long long)scaled;  // truncation towards zero
    return ((cell % 2) + 2) % 2 == 1;
  }

  Spectrum color0_, color1_;
  UvTransform uv_;
};

}  // namespace

LP_REGISTER_BUILTIN(Texture, "checkerboard", Checkerboard,
                    "Procedural checkerboard, 2 x 2 cells per unit of uv (Mitsuba 0.6 conventions).\n"
                    "- color0 (spectrum, 0.4): cells where the u and v cell indices have equal parity\n"
                    "- color1 (spectrum, 0.2): the other cells\n"
                    "- uscale, vscale, uoffset, voffset (float, 1 1 0 0): uv' = uv * scale + offset");

}  // namespace lp
