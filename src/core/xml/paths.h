// File names in scene files are relative to the file that names them (Mitsuba resolves them
// against the scene's folder; with <include>, against the including file's folder).
#pragma once
#include "core/properties.h"
#include <string>

namespace lp {

// The string parameter `key` as a path: absolute ones unchanged, relative ones against the
// folder of the XML file where the parameter stands. With mustExist, a missing or unreadable
// file is a LoadError at the parameter's file:line.
std::string resolvePath(const Properties& props, const std::string& key, bool mustExist = true);

}  // namespace lp
