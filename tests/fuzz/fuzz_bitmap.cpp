// libFuzzer target: an image file read by the bitmap texture (PNG, JPEG, OpenEXR or Radiance
// HDR), through readSceneImage's checks and the texture's own (gamma, channels). The file gets
// the extension its first bytes announce, so that each decoder sees its own format's damage;
// input without a known signature goes to the PNG reader, which must refuse it.
#include "core/error.h"
#include "core/plugin/plugin.h"
#include "core/properties.h"
#include "fuzz_input_file.h"
#include <cstring>

namespace {

const char* extensionFor(const uint8_t* data, size_t size) {
  auto startsWith = [&](const char* magic, size_t n) { return size >= n && std::memcmp(data, magic, n) == 0; };
  if (startsWith("\xff\xd8", 2)) return "jpg";
  if (startsWith("\x76\x2f\x31\x01", 4)) return "exr";
  if (startsWith("#?", 2)) return "hdr";
  return "png";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = lpfuzz::writeInput(data, size, extensionFor(data, size));
  lp::Properties props("bitmap");
  props.setString("filename", path);
  try {
    (void)lp::PluginRegistry::instance().create(lp::ObjectKind::Texture, "bitmap", props);
  } catch (const lp::LoadError&) {
  }
  return 0;
}
