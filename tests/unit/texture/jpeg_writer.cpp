// A JPEG writer for the tests (the renderer itself never writes JPEG).
#include "texture_helpers.h"
#include <fstream>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace lptest {

namespace {
void append(void* context, void* data, int size) {
  auto* bytes = static_cast<std::vector<char>*>(context);
  bytes->insert(bytes->end(), static_cast<char*>(data), static_cast<char*>(data) + size);
}
}  // namespace

void writeTestJPEG(const std::string& path, int width, int height, size_t keepBytes) {
  std::vector<unsigned char> rgb(size_t(width) * height * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<unsigned char>((i * 37) % 256);
  std::vector<char> file;
  stbi_write_jpg_to_func(append, &file, width, height, 3, rgb.data(), 90);
  if (keepBytes < file.size()) file.resize(keepBytes);
  std::ofstream(path, std::ios::binary).write(file.data(), std::streamsize(file.size()));
}

}  // namespace lptest
