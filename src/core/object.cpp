#include "core/object.h"

namespace lp {

namespace {
struct KindEntry {
  ObjectKind kind;
  const char* name;
};
constexpr KindEntry kinds[] = {
    {ObjectKind::Scene, "scene"},     {ObjectKind::Integrator, "integrator"}, {ObjectKind::BSDF, "bsdf"},
    {ObjectKind::Texture, "texture"}, {ObjectKind::Shape, "shape"},           {ObjectKind::Emitter, "emitter"},
    {ObjectKind::Sensor, "sensor"},   {ObjectKind::Film, "film"},             {ObjectKind::RFilter, "rfilter"},
    {ObjectKind::Sampler, "sampler"},
};
}  // namespace

const char* kindName(ObjectKind kind) {
  for (const auto& k : kinds)
    if (k.kind == kind) return k.name;
  return "unknown";
}

ObjectKind kindFromTag(const std::string& tag) {
  for (const auto& k : kinds)
    if (tag == k.name) return k.kind;
  return ObjectKind::Unknown;
}

}  // namespace lp
