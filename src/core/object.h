// Base of every scene object created from XML (plugins and built-ins alike).
#pragma once
#include <memory>
#include <string>

namespace lp {

enum class ObjectKind { Scene, Integrator, BSDF, Texture, Shape, Emitter, Sensor, Film, RFilter, Sampler, Unknown };
const char* kindName(ObjectKind kind);
// "bsdf" -> ObjectKind::BSDF, as the XML tags name them; Unknown when no tag matches.
ObjectKind kindFromTag(const std::string& tag);

class Object {
 public:
  virtual ~Object() = default;
  virtual ObjectKind kind() const = 0;
  // One line (or a short indented block) describing the object and its resolved parameters.
  virtual std::string toString() const = 0;
};

using ObjectPtr = std::shared_ptr<Object>;

}  // namespace lp
