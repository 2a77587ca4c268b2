// `scale`: a nested texture (or a constant `value`) multiplied by a float or spectrum
// (Mitsuba 0.6's scale plugin).
#include "core/plugin/builtin.h"
#include "core/texture/texture.h"
#include <sstream>

namespace lp {
namespace {

class ScaleTexture final : public Texture {
 public:
  explicit ScaleTexture(const Properties& props) {
    const std::vector<ObjectPtr> nested = props.children(ObjectKind::Texture);
    if (nested.size() > 1)
      throw LoadError(props.location(), "the scale texture takes one nested texture, but " +
                                            std::to_string(nested.size()) + " are given");
    if (!nested.empty()) nested_ = std::dynamic_pointer_cast<const Texture>(nested.front());
    else if (props.has("value")) nested_ = getTexture(props, "value");  // checked as every constant texture
    else throw LoadError(props.location(), "the scale texture needs a nested texture (or a \"value\")");
    scale_ = props.getColor("scale", Spectrum(1.f));  // a float becomes grey
    if (!isValidRadiance(scale_)) props.fail("scale", "\"scale\" must be finite and not negative");
  }

  Spectrum eval(const SurfaceInteraction& si) const override { return nested_->eval(si) * scale_; }
  float evalFloat(const SurfaceInteraction& si) const override {
    if (scale_.x == scale_.y && scale_.y == scale_.z) return nested_->evalFloat(si) * scale_.x;
    return Texture::evalFloat(si);
  }
  Spectrum mean() const override { return nested_->mean() * scale_; }
  bool isConstant() const override { return nested_->isConstant(); }
  // An upper bound: exact when the scale is grey.
  float maximum() const override { return nested_->maximum() * maxComponent(scale_); }
  std::string toString() const override {
    std::ostringstream os;
    os << "scale[scale=(" << scale_.x << ", " << scale_.y << ", " << scale_.z << "), nested=" << nested_->toString()
       << "]";
    return os.str();
  }

 private:
  TexturePtr nested_;
  Spectrum scale_{1.f};
};

}  // namespace

LP_REGISTER_BUILTIN(Texture, "scale", ScaleTexture,
                    "Multiplies a nested texture by a constant (Mitsuba 0.6 conventions).\n"
                    "- (nested texture) or value (spectrum): what is scaled\n"
                    "- scale (float or spectrum, 1): the factor");

}  // namespace lp
