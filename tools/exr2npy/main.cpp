// exr2npy: writes an image's float pixels as a NumPy .npy array (height x width x channels,
// little-endian float32), so that scripts (tools/bench/equal_time.py) read lightpath's EXRs
// with numpy alone, and prints the EXR's string attributes (lightpath.spp, lightpath.renderTime,
// ...) as name<TAB>value lines. Format: NumPy's NEP 1 (".npy" version 1.0).
//   exr2npy in.exr out.npy
// Exit status 0, or 2 on any error (unreadable input, unwritable output).
#include "core/image/exr_io.h"
#include "core/image/image.h"
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: exr2npy in.exr out.npy\n";
    return 2;
  }
  try {
    const lp::Image img = lp::readImage(argv[1]);
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(img.height) + ", " +
                         std::to_string(img.width) + ", " + std::to_string(img.channels) + "), }";
    // Magic, version, header length; the header is padded with spaces to a multiple of 64 bytes
    // (counting the 10 bytes before it) and ends in a newline.
    const size_t total = 10 + header.size() + 1;
    header.append((64 - total % 64) % 64, ' ');
    header += '\n';
    // Written to a temporary and renamed into place, except onto a device or FIFO (out.npy =
    // /dev/null), which the rename would replace with a regular file.
    std::error_code ec;
    const auto status = std::filesystem::status(argv[2], ec);
    const bool special = !ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status);
    const std::string tmp = special ? std::string(argv[2]) : std::string(argv[2]) + ".part";
    {
      std::ofstream out(tmp, std::ios::binary);
      const unsigned char magic[8] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
      out.write(reinterpret_cast<const char*>(magic), 8);
      const unsigned char len[2] = {static_cast<unsigned char>(header.size() & 0xFF),
                                    static_cast<unsigned char>(header.size() >> 8)};
      out.write(reinterpret_cast<const char*>(len), 2);
      out << header;
      out.write(reinterpret_cast<const char*>(img.pixels.data()), std::streamsize(img.pixels.size() * sizeof(float)));
      if (!out) throw std::runtime_error(std::string("cannot write ") + tmp);
    }
    if (!special && std::rename(tmp.c_str(), argv[2]) != 0) throw std::runtime_error(std::string("cannot write ") + argv[2]);
    const std::string in = argv[1];
    if (in.size() > 4 && in.substr(in.size() - 4) == ".exr")
      for (const auto& [name, value] : lp::readEXRMetadata(in)) std::cout << name << '\t' << value << '\n';
  } catch (const std::exception& e) {
    std::cerr << "exr2npy: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
