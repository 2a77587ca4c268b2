// Truncation checks for PNG and JPEG. stb_image decodes a JPEG that stops mid-scan without a
// complaint (the missing rows come out grey), so the container is walked here first. The walk
// also checks the JPEG Huffman tables, which stb_image trusts: a table that declares more than
// 256 codes made it write past its arrays (found by the bitmap fuzz target).
#include "core/error.h"
#include "core/image/image_io_internal.h"
#include <algorithm>

namespace lp::image_io {

namespace {

uint32_t bigEndian32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

[[noreturn]] void truncated(const std::string& path, const std::string& format, const std::string& detail) {
  throw LoadError(format + " file '" + path + "' is truncated or corrupt: " + detail);
}

// A define-Huffman-tables segment (T.81, B.2.4.2): tables of a class/destination byte, 16 counts
// of codes per length, and as many symbol bytes as the counts sum to, at most 256 of them.
void checkHuffmanTables(const std::string& path, const std::vector<uint8_t>& bytes, size_t begin, size_t end) {
  size_t offset = begin;
  while (offset < end) {
    const uint8_t classAndDestination = bytes[offset];
    if ((classAndDestination >> 4) > 1 || (classAndDestination & 15) > 3)
      truncated(path, "JPEG", "bad Huffman table id at byte " + std::to_string(offset));
    if (offset + 17 > end) truncated(path, "JPEG", "Huffman table at byte " + std::to_string(offset) + " is cut short");
    size_t symbols = 0;
    for (size_t i = 1; i <= 16; ++i) symbols += bytes[offset + i];
    if (symbols > 256)
      truncated(path, "JPEG", "Huffman table at byte " + std::to_string(offset) + " declares " +
                                  std::to_string(symbols) + " codes (at most 256)");
    offset += 17 + symbols;
  }
  if (offset != end) truncated(path, "JPEG", "Huffman tables run past their segment");
}

}  // namespace

// PNG (ISO/IEC 15948, section 5): an 8-byte signature, then chunks of (length, type, data, CRC);
// the image is complete only when the IEND chunk is reached.
void requireCompletePNG(const std::string& path, const std::vector<uint8_t>& bytes) {
  static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() < 8 || !std::equal(signature, signature + 8, bytes.begin()))
    throw LoadError("image file '" + path + "' is not a PNG file (bad signature)");
  size_t offset = 8;
  while (offset + 12 <= bytes.size()) {
    const uint64_t length = bigEndian32(&bytes[offset]);
    const std::string type(reinterpret_cast<const char*>(&bytes[offset + 4]), 4);
    if (offset + 12 + length > bytes.size()) truncated(path, "PNG", "chunk '" + type + "' runs past the end of the file");
    if (type == "IEND") return;
    offset += 12 + length;
  }
  truncated(path, "PNG", "no IEND chunk");
}

// JPEG (ITU-T T.81, annex B): marker segments with 16-bit lengths; after each start-of-scan
// (FFDA) comes entropy-coded data in which 0xFF is always followed by 0x00 (stuffing) or a
// restart marker FFD0..FFD7, so the next other marker ends the scan. The image is complete
// when the end-of-image marker FFD9 is reached.
void requireCompleteJPEG(const std::string& path, const std::vector<uint8_t>& bytes) {
  if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8)
    throw LoadError("image file '" + path + "' is not a JPEG file (no start-of-image marker)");
  size_t offset = 2;
  while (offset < bytes.size()) {
    if (bytes[offset] != 0xFF) truncated(path, "JPEG", "expected a marker at byte " + std::to_string(offset));
    while (offset < bytes.size() && bytes[offset] == 0xFF) ++offset;  // fill bytes
    if (offset >= bytes.size()) break;
    const uint8_t marker = bytes[offset++];
    if (marker == 0xD9) return;
    const bool standalone = marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7);
    if (standalone) continue;
    if (offset + 2 > bytes.size()) break;
    const size_t length = size_t(bytes[offset]) << 8 | bytes[offset + 1];
    if (length < 2 || offset + length > bytes.size()) break;
    if (marker == 0xC4) checkHuffmanTables(path, bytes, offset + 2, offset + length);
    offset += length;
    if (marker != 0xDA) continue;
    // Skip the entropy-coded scan up to the next real marker.
    while (offset + 1 < bytes.size()) {
      if (bytes[offset] == 0xFF && bytes[offset + 1] != 0x00 && !(bytes[offset + 1] >= 0xD0 && bytes[offset + 1] <= 0xD7))
        break;
      ++offset;
    }
    if (offset + 1 >= bytes.size()) break;
  }
  truncated(path, "JPEG", "no end-of-image marker");
}

}  // namespace lp::image_io
