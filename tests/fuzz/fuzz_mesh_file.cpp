// libFuzzer target: one mesh file format (FUZZ_MESH_TYPE: "obj", "ply" or "serialized"), loaded
// by its shape plugin as a scene's <shape type="..."><string name="filename" .../></shape> is.
#include "core/error.h"
#include "core/plugin/plugin.h"
#include "core/properties.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = lpfuzz::writeInput(data, size, FUZZ_MESH_TYPE);
  lp::Properties props(FUZZ_MESH_TYPE);
  props.setString("filename", path);
  try {
    (void)lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, FUZZ_MESH_TYPE, props);
  } catch (const lp::LoadError&) {
  }
  return 0;
}
