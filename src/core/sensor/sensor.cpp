#include "core/sensor/sensor.h"
#include "core/plugin/plugin.h"

namespace lp {

void Sensor::readFilmAndSampler(const Properties& props) {
  auto films = props.children(ObjectKind::Film);
  auto samplers = props.children(ObjectKind::Sampler);
  if (films.size() > 1 || samplers.size() > 1)
    throw LoadError(props.location(), "a sensor takes one <film> and one <sampler>");
  if (films.empty()) {
    Properties fp("hdrfilm");
    fp.setLocation(props.location());
    films.push_back(PluginRegistry::instance().create(ObjectKind::Film, "hdrfilm", fp));
  }
  if (samplers.empty()) {
    Properties sp("independent");
    sp.setLocation(props.location());
    samplers.push_back(PluginRegistry::instance().create(ObjectKind::Sampler, "independent", sp));
  }
  film_ = std::dynamic_pointer_cast<Film>(films[0]);
  sampler_ = std::dynamic_pointer_cast<Sampler>(samplers[0]);
}

float Sensor::farClip() const { return Infinity; }

}  // namespace lp
