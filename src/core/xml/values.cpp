#include <cmath>
#include "core/xml/values.h"
#include "core/xml/color.h"
#include "core/xml/numbers.h"
#include <algorithm>
#include <cctype>

namespace lp::xml {

namespace {
constexpr const char* ValueTags[] = {"integer", "float",  "boolean", "string",    "rgb",      "srgb",
                                     "spectrum", "point", "vector",  "transform", "blackbody"};

bool isHexColor(const std::string& s) {
  return s.size() == 7 && s[0] == '#' &&
         std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

std::string lowercase(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "550:0.3, 600:0.5, ..." into sorted pairs; a LoadError at the attribute otherwise.
std::vector<std::pair<double, double>> readSpectrumPairs(const Element& e, const std::string& text) {
  std::vector<std::pair<double, double>> pairs;
  std::string_view rest = text;
  while (true) {
    const size_t comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    const size_t colon = item.find(':');
    const auto w = colon == std::string_view::npos ? std::nullopt : parseDouble(item.substr(0, colon));
    const auto v = colon == std::string_view::npos ? std::nullopt : parseDouble(item.substr(colon + 1));
    if (!w || !v)
      e.failAt("value", "attribute value=\"" + text + "\" of " + e.describe() + ": \"" + std::string(item) +
                            "\" is not a wavelength:value pair (expected e.g. \"400:0.5, 700:0.8\")");
    if (*w <= 0 || (!pairs.empty() && *w <= pairs.back().first))
      e.failAt("value", "attribute value=\"" + text + "\" of " + e.describe() +
                            ": wavelengths must be positive and strictly increasing");
    pairs.emplace_back(*w, *v);
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return pairs;
}

Spectrum readSpectrum(const Element& e) {
  e.allowAttributes({"name", "value", "intent", "filename"});
  if (e.has("filename")) e.failAt("filename", e.describe() + ": spectra from .spd files are not supported");
  const std::string text = e.attribute("value");
  if (text.find(':') == std::string::npos) {
    const auto grey = parseDouble(text);
    if (!grey)
      e.failAt("value", "attribute value=\"" + text + "\" of " + e.describe() +
                            " is neither a number nor a list of wavelength:value pairs");
    return Spectrum(float(*grey));
  }
  return spectrumToLinearRgb(readSpectrumPairs(e, text));
}

Spectrum readBlackbody(const Element& e) {
  e.allowAttributes({"name", "temperature", "scale"});
  // Mitsuba writes temperatures as "5000" or "5000K".
  std::string text = e.attribute("temperature");
  if (!text.empty() && (text.back() == 'K' || text.back() == 'k')) text.pop_back();
  const auto kelvin = parseDouble(text);
  if (!kelvin || *kelvin <= 0)
    e.failAt("temperature", "attribute temperature=\"" + e.attribute("temperature") + "\" of " + e.describe() +
                                " is not a positive temperature in Kelvin");
  const double scale = e.number("scale", 1.0);
  if (!(scale >= 0.0)) e.failAt("scale", e.describe() + " has a negative scale");
  const Spectrum rgb = blackbodyToLinearRgb(*kelvin, scale);
  if (!isFinite(rgb))
    e.fail(e.describe() + " is brighter than a 32-bit float holds");
  return rgb;
}

// <point>/<vector>: x, y, z attributes (each 0 when absent) or value="x, y, z".
Vec3 readTriple(const Element& e) {
  e.allowAttributes({"name", "value", "x", "y", "z"});
  if (e.has("value")) {
    if (e.has("x") || e.has("y") || e.has("z")) e.failAt("value", e.describe() + " takes either value or x, y, z, not both");
    return e.vector3("value");
  }
  return Vec3(float(e.number("x", 0)), float(e.number("y", 0)), float(e.number("z", 0)));
}
}  // namespace

bool isValueTag(const std::string& tag) {
  return std::find_if(std::begin(ValueTags), std::end(ValueTags), [&](const char* t) { return tag == t; }) !=
         std::end(ValueTags);
}

Spectrum readColor(const Element& e, const char* attr, bool srgbEncoded) {
  const std::string text = e.attribute(attr);
  if (isHexColor(text)) {
    const unsigned long packed = std::stoul(text.substr(1), nullptr, 16);
    Spectrum c;
    for (int i = 0; i < 3; ++i) c[i] = float(srgbToLinear(double((packed >> (16 - 8 * i)) & 0xff) / 255.0));
    return c;
  }
  const auto v = e.numbers(attr, {1, 3});
  Vec3d c = v.size() == 1 ? Vec3d(v[0]) : Vec3d(v[0], v[1], v[2]);
  if (srgbEncoded)
    for (int i = 0; i < 3; ++i) c[i] = srgbToLinear(c[i]);
  return Spectrum(float(c.x), float(c.y), float(c.z));
}

void readValue(const Element& e, Properties& props) {
  const std::string tag = e.tag();
  const std::string name = e.attribute("name");
  if (name.empty()) e.failAt("name", e.describe() + " has an empty name");
  const SourceLocation loc = e.location();
  if (tag == "transform") {
    e.allowAttributes({"name"});
    props.setTransform(name, readTransform(e), loc);
    return;
  }
  e.requireEmpty();
  if (tag == "integer") {
    e.allowAttributes({"name", "value"});
    props.setInt(name, e.integer("value"), loc);
  } else if (tag == "float") {
    e.allowAttributes({"name", "value"});
    props.setFloat(name, e.number("value"), loc);
  } else if (tag == "boolean") {
    e.allowAttributes({"name", "value"});
    const std::string text = e.attribute("value");
    const std::string lower = lowercase(std::string(trim(text)));
    if (lower != "true" && lower != "false")
      e.failAt("value", "attribute value=\"" + text + "\" of " + e.describe() + " is not \"true\" or \"false\"");
    props.setBool(name, lower == "true", loc);
  } else if (tag == "string") {
    e.allowAttributes({"name", "value"});
    props.setString(name, e.attribute("value"), loc);
  } else if (tag == "rgb" || tag == "srgb") {
    e.allowAttributes({"name", "value", "intent"});
    props.setColor(name, readColor(e, "value", tag == "srgb"), loc);
  } else if (tag == "spectrum") {
    props.setColor(name, readSpectrum(e), loc);
  } else if (tag == "blackbody") {
    props.setColor(name, readBlackbody(e), loc);
  } else if (tag == "point") {
    props.setPoint(name, readTriple(e), loc);
  } else if (tag == "vector") {
    props.setVector(name, readTriple(e), loc);
  } else {
    e.fail("internal: " + e.describe() + " is not a value tag");
  }
}

}  // namespace lp::xml
