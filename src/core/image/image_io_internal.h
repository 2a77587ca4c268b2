// Private helpers shared by the image readers and writers (not part of the core interface).
#pragma once
#include "core/image/image.h"
#include <cstdint>
#include <string>
#include <vector>

namespace lp::image_io {

// The whole file as bytes. Throws LoadError naming the path (and the system's reason) when the
// file is missing or unreadable.
std::vector<uint8_t> readFileBytes(const std::string& path);

// Writes `bytes` to "<path>.tmp-<pid>" and renames it over `path`, so a reader never sees a
// half-written file and a failed write leaves the old file untouched. Throws LoadError naming
// the path when the folder is not writable or the disk is full; no temporary file is left behind.
void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);

// Lower-case extension without the dot ("exr", "png", ...), "" when there is none.
std::string lowerCaseExtension(const std::string& path);

// Format readers; the caller picked the format from the extension.
Image readEXRFile(const std::string& path);
Image readStbFile(const std::string& path, const std::string& extension);
// A whole JPEG file through libjpeg into `image`; false (nothing decoded) for colour spaces it
// does not turn into grey or RGB, which stb_image then decodes. Throws LoadError for a corrupt file.
bool readJpegBytes(const std::string& path, const std::vector<uint8_t>& bytes, Image& image);

// Container checks that catch a truncated file before stb decodes part of it. Each throws a
// LoadError naming the path when the file ends before its final chunk / marker.
void requireCompletePNG(const std::string& path, const std::vector<uint8_t>& bytes);
void requireCompleteJPEG(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace lp::image_io
