// JPEG through libjpeg-turbo (Debian's libjpeg62-turbo), the library Mitsuba 0.6 reads JPEG
// textures with. It decodes a large progressive photograph (veach-ajar's 2000x3008 texture)
// several times faster than stb_image, which was the longest single step of that scene's
// load (docs/performance.md). Files libjpeg does not turn into grey or RGB (CMYK, YCCK) go to
// stb_image as before.
#include "core/error.h"
#include "core/image/image_io_internal.h"
#include <csetjmp>
#include <cstdio>
#include <jpeglib.h>
#include <jerror.h>
#include <new>

namespace lp::image_io {

namespace {

// libjpeg reports errors through a callback that must not return: it jumps back to decode(),
// which turns the message into a LoadError once no libjpeg frame is left on the stack.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] void onError(j_common_ptr info) {
  auto* manager = reinterpret_cast<ErrorManager*>(info->err);
  info->err->format_message(info, manager->message);
  std::longjmp(manager->jump, 1);
}

// Warnings (level -1) about damaged entropy-coded data, which libjpeg would go on to decode into
// a partly wrong image without saying so, end the decode as errors do. The other warnings (an
// unknown JFIF version, an Adobe transform code, a bad ICC profile) leave the pixels as the
// file means them and are ignored, as are trace messages.
void onMessage(j_common_ptr info, int level) {
  if (level >= 0) return;
  switch (info->err->msg_code) {
    case JWRN_EXTRANEOUS_DATA:   // bytes in the scan that no marker accounts for
    case JWRN_HIT_MARKER:        // the scan ended early
    case JWRN_JPEG_EOF:          // the file ended early
    case JWRN_HUFF_BAD_CODE:     // an invalid Huffman code
    case JWRN_ARITH_BAD_CODE:    // an invalid arithmetic code
    case JWRN_MUST_RESYNC:       // a lost restart marker
    case JWRN_NOT_SEQUENTIAL:    // restart markers out of order
    case JWRN_BOGUS_PROGRESSION: // a progressive scan out of sequence
    case JWRN_TOO_MUCH_DATA:     // more scan data than the image holds
      onError(info);
    default:
      return;
  }
}

enum class Outcome { Decoded, Unsupported, Failed };

// Decodes into `pixels` (8-bit samples, `channels` per texel). Only plain data lives in this
// frame, because a longjmp skips destructors; `pixels` is the caller's. `message` gets the
// reason of a failure.
Outcome decode(const uint8_t* data, size_t size, std::vector<uint8_t>& pixels, int& width, int& height, int& channels,
               char* message) {
  jpeg_decompress_struct cinfo;
  ErrorManager errors;
  cinfo.err = jpeg_std_error(&errors.base);
  errors.base.error_exit = onError;
  errors.base.emit_message = onMessage;
  if (setjmp(errors.jump)) {
    std::snprintf(message, JMSG_LENGTH_MAX, "%s", errors.message);
    jpeg_destroy_decompress(&cinfo);
    return Outcome::Failed;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK || cinfo.num_components == 4) {
    jpeg_destroy_decompress(&cinfo);
    return Outcome::Unsupported;
  }
  cinfo.out_color_space = cinfo.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&cinfo);
  width = int(cinfo.output_width);
  height = int(cinfo.output_height);
  channels = int(cinfo.output_components);
  const size_t row = size_t(width) * size_t(channels);
  // The header alone claims the size: the limit stb_image applied before (2^31 - 1 bytes of
  // samples), so a small hostile file cannot ask for gigabytes.
  if (row * size_t(height) > size_t(0x7fffffff)) {
    std::snprintf(message, JMSG_LENGTH_MAX, "the image is too large (%d x %d x %d)", width, height, channels);
    jpeg_destroy_decompress(&cinfo);
    return Outcome::Failed;
  }
  try {
    resizeZeroed(pixels, row * size_t(height));
  } catch (const std::bad_alloc&) {
    std::snprintf(message, JMSG_LENGTH_MAX, "not enough memory for %d x %d x %d samples", width, height, channels);
    jpeg_destroy_decompress(&cinfo);
    return Outcome::Failed;
  }
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW rows[1] = {pixels.data() + row * cinfo.output_scanline};
    jpeg_read_scanlines(&cinfo, rows, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return Outcome::Decoded;
}

}  // namespace

bool readJpegBytes(const std::string& path, const std::vector<uint8_t>& bytes, Image& image) {
  std::vector<uint8_t> pixels;
  int width = 0, height = 0, channels = 0;
  char message[JMSG_LENGTH_MAX] = {};
  const Outcome outcome = decode(bytes.data(), bytes.size(), pixels, width, height, channels, message);
  if (outcome == Outcome::Unsupported) return false;
  if (outcome == Outcome::Failed) throw LoadError("cannot decode image file '" + path + "': " + message);
  image = Image(width, height, channels);
  // The scaling of the other 8-bit readers (stb_io.cpp): linearizeImage's table expects it.
  for (size_t i = 0; i < pixels.size(); ++i) image.pixels[i] = float(pixels[i]) * (1.f / 255.f);
  image.displayEncoded = true;
  return true;
}

}  // namespace lp::image_io
