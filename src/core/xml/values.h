// The value tags of Mitsuba 0.6 (integer, float, boolean, string, rgb, srgb, spectrum,
// blackbody, point, vector, transform): each becomes one typed entry of the parent's Properties.
#pragma once
#include "core/properties.h"
#include "core/xml/element.h"

namespace lp::xml {

// True for the tags readValue() understands.
bool isValueTag(const std::string& tag);
// Reads one value tag into `props` under its name="...", with the tag's location.
void readValue(const Element& element, Properties& props);
// The children of <transform>, composed in file order: each one is applied after the others.
Transform readTransform(const Element& element);
// "0.2, 0.4, 0.6", "0.5" (grey) or "#rrggbb"; hex is always sRGB-decoded, numbers only when
// `srgbEncoded` is set (the <srgb> tag).
Spectrum readColor(const Element& element, const char* attribute, bool srgbEncoded);

}  // namespace lp::xml
