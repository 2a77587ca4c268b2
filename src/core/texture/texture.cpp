#include "core/texture/texture.h"
#include <sstream>

namespace lp {

std::string ConstantTexture::toString() const {
  std::ostringstream os;
  os << "constant(" << value_.x << ", " << value_.y << ", " << value_.z << ")";
  return os.str();
}

TexturePtr getTexture(const Properties& props, const std::string& name) {
  if (props.has(name) && props.type(name) == PropertyType::Object) {
    auto tex = props.getObjectAs<Texture>(name);
    return tex;
  }
  return std::make_shared<ConstantTexture>(props.getColor(name));
}

TexturePtr getTexture(const Properties& props, const std::string& name, const Spectrum& def) {
  if (!props.has(name)) return std::make_shared<ConstantTexture>(def);
  return getTexture(props, name);
}

TexturePtr getTexture(const Properties& props, const std::string& name, float def) {
  return getTexture(props, name, Spectrum(def));
}

}  // namespace lp
