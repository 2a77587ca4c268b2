#include "core/bsdf/ior.h"
#include <cctype>
#include <cstdlib>

namespace lp {

namespace {

struct NamedIOR {
  const char* name;
  float ior;
};

// The named dielectrics of Mitsuba 0.6's documentation (dielectric plugin, IOR table), with the
// values that table lists.
const NamedIOR kDielectrics[] = {
    {"vacuum", 1.0f},          {"helium", 1.00004f},    {"hydrogen", 1.00013f},
    {"air", 1.00028f},         {"carbon dioxide", 1.00045f}, {"water", 1.3330f},
    {"acetone", 1.36f},        {"ethanol", 1.361f},     {"carbon tetrachloride", 1.461f},
    {"glycerol", 1.4729f},     {"benzene", 1.501f},     {"silicone oil", 1.52045f},
    {"bromine", 1.661f},       {"water ice", 1.31f},    {"fused quartz", 1.458f},
    {"pyrex", 1.470f},         {"acrylic glass", 1.49f}, {"polypropylene", 1.49f},
    {"bk7", 1.5046f},          {"sodium chloride", 1.544f}, {"amber", 1.55f},
    {"pet", 1.5750f},          {"diamond", 2.419f},
};

struct NamedConductor {
  const char* name;
  Spectrum eta, k;
};

// Conductors: tabulated (n, k) of the cited measurements, linearly interpolated at one
// representative wavelength per sRGB channel, close to the dominant wavelengths of the Rec. 709
// primaries: R = 610 nm, G = 550 nm, B = 465 nm. (Averaging against the CIE matching functions
// would blur sharp absorption edges such as copper's near 580 nm into darker, less saturated
// colours; single wavelengths keep the measured normal-incidence reflectance per channel.)
// Data: the refractiveindex.info database (public domain, CC0), from these sources:
//   Ag, Au, Cu: P. B. Johnson and R. W. Christy, Phys. Rev. B 6, 4370 (1972).
//   Cr:         P. B. Johnson and R. W. Christy, Phys. Rev. B 9, 5056 (1974).
//   Al:         A. D. Rakic, Appl. Opt. 34, 4755 (1995).
//   W:          J. H. Weaver, C. G. Olson, D. W. Lynch, Phys. Rev. B 12, 1293 (1975).
// Mitsuba 0.6 ships further names (Be, Hg, Ir, Mo, Rh, Ta, ...) that are not tabulated here yet.
const NamedConductor kConductors[] = {
    {"Ag", {0.05804f, 0.05958f, 0.04688f}, {4.094f, 3.597f, 2.803f}},
    {"Al", {1.314f, 1.015f, 0.686f}, {7.296f, 6.627f, 5.635f}},
    {"Au", {0.2257f, 0.4241f, 1.332f}, {3.192f, 2.472f, 1.869f}},
    {"Cr", {3.18f, 3.181f, 2.456f}, {3.3f, 3.329f, 3.21f}},
    {"Cu", {0.3784f, 1.007f, 1.247f}, {3.107f, 2.582f, 2.456f}},
    {"W", {3.576f, 3.522f, 3.325f}, {2.879f, 2.741f, 2.574f}},
    // Perfect mirror: with eta = 0 and k = 1 the exact conductor Fresnel term is 1 at every angle.
    {"none", {0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}},
};

std::string lowercase(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + ("\"" + n + "\"");
  return out;
}

// A number written as text ("1.5"), as a default name may be.
bool parseNumber(const std::string& text, float& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return false;
  value = v;
  return true;
}

}  // namespace

bool lookupIOR(const std::string& name, float& ior) {
  const std::string key = lowercase(name);
  for (const auto& d : kDielectrics)
    if (key == d.name) {
      ior = d.ior;
      return true;
    }
  return false;
}

std::vector<std::string> knownIORNames() {
  std::vector<std::string> names;
  for (const auto& d : kDielectrics) names.push_back(d.name);
  return names;
}

float lookupIOR(const Properties& props, const std::string& key, const std::string& defaultName) {
  float ior = 0.f;
  if (props.has(key) && props.type(key) != PropertyType::String) {
    ior = props.getFloat(key);
    if (!(ior > 0.f) || !std::isfinite(ior)) props.fail(key, "\"" + key + "\" must be a positive index of refraction");
    return ior;
  }
  const std::string name = props.getString(key, defaultName);
  if (lookupIOR(name, ior) || parseNumber(name, ior)) {
    if (!(ior > 0.f)) props.fail(key, "\"" + key + "\" must be a positive index of refraction");
    return ior;
  }
  const std::string message = "\"" + key + "\": unknown material \"" + name +
                              "\"; give a number or one of " + joinNames(knownIORNames());
  if (props.has(key)) props.fail(key, message);
  throw LoadError(props.location(), message);
}

bool lookupConductor(const std::string& name, Spectrum& eta, Spectrum& k) {
  // Case-insensitive, so "none", "None", "au" and "Au" all work.
  const std::string key = lowercase(name);
  for (const auto& c : kConductors)
    if (key == lowercase(c.name)) {
      eta = c.eta;
      k = c.k;
      return true;
    }
  return false;
}

std::vector<std::string> knownConductorNames() {
  std::vector<std::string> names;
  for (const auto& c : kConductors) names.push_back(c.name);
  return names;
}

}  // namespace lp
