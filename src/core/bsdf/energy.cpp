#include "core/bsdf/energy.h"
#include "core/log.h"
#include <sstream>

namespace lp {

bool readEnsureEnergyConservation(const Properties& props) {
  return props.getBool("ensureEnergyConservation", true);
}

TexturePtr ensureEnergyConservation(const Properties& props, const std::string& key, const TexturePtr& texture,
                                    float bound) {
  if (!readEnsureEnergyConservation(props)) return texture;
  const float peak = texture->maximum();
  if (!(peak > bound)) return texture;
  // The margin of 1% keeps the result strictly below the bound, as Mitsuba 0.6 does.
  const float factor = 0.99f * bound / peak;
  std::ostringstream message;
  message << "\"" << key << "\" of \"" << props.pluginType() << "\" reaches " << peak << ", above " << bound
          << ", and would create energy; it is scaled by " << factor
          << " (set ensureEnergyConservation to false to keep it)";
  logWarning(props.location(key), message.str());
  return std::make_shared<ScaledTexture>(texture, factor);
}

std::string ScaledTexture::toString() const {
  std::ostringstream os;
  os << "scaled[factor=" << factor_ << ", " << nested_->toString() << "]";
  return os.str();
}

}  // namespace lp
