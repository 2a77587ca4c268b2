// OpenEXR specifics beyond image.h: reading back the string attributes that writeEXR stores
// (integrator, spp, seed, ... in a render's header).
#pragma once
#include "core/image/image.h"
#include <string>

namespace lp {

// Every string attribute of the file's header, in the header's (alphabetical) order. Attributes
// of other types (compression, data window, ...) are not listed. Throws LoadError naming the
// file when it is missing or not an OpenEXR file.
ImageMetadata readEXRMetadata(const std::string& path);

}  // namespace lp
