// Named optical constants: dielectric indices of refraction and conductor complex IORs, under the
// names Mitsuba 0.6 documents, so scenes can say intIOR="bk7" or material="Au".
#pragma once
#include "core/math/vec.h"
#include "core/properties.h"
#include <string>
#include <vector>

namespace lp {

// Reads an index of refraction: a number, or one of Mitsuba 0.6's material names ("bk7", "water",
// "air", ...). When the key is absent, `defaultName` (a name or a number as text) is used.
// An unknown name is a LoadError that lists the known names.
float lookupIOR(const Properties& props, const std::string& key, const std::string& defaultName);
// The IOR of a named material; false when the name is unknown.
bool lookupIOR(const std::string& name, float& ior);
std::vector<std::string> knownIORNames();

// Complex IOR eta + i k of a named conductor as linear RGB (see ior.cpp for the data sources and
// how the RGB values were derived). "none" is a perfect mirror (eta 0, k 1 gives F = 1 at every
// angle). Returns false when the name is unknown.
bool lookupConductor(const std::string& name, Spectrum& eta, Spectrum& k);
std::vector<std::string> knownConductorNames();

}  // namespace lp
