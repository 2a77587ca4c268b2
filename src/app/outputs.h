// Where a render's files go, decided and checked before the scene is built, so that a render is
// never lost to an output that cannot be written and no input of the scene is ever overwritten.
//
// Extension rules for -o (and for the default, <scene stem>.exr in the current folder):
//   name.exr          the EXR, with name.png beside it
//   name.png, name    name.exr and name.png
//   a folder (or a name ending in '/')  <folder>/<scene stem>.exr and .png
//   any other extension (name.jpg)      an error: lightpath writes OpenEXR and PNG only
#pragma once
#include "core/xml/xml.h"
#include <string>
#include <vector>

namespace lp::app {

struct OutputPaths {
  std::string exr, png;
};

// The EXR and PNG paths for `scene` given -o (empty: the default). Throws std::runtime_error
// for an unsupported extension.
OutputPaths outputPathsFor(const std::string& scene, const std::string& output);

// Throws std::runtime_error when an output's folder is missing or not writable, an output path
// is a folder, or an output is a file the scene reads (the scene file, an include, a mesh, a
// texture: every file named by a node's location or a `filename` parameter under `root`).
void checkOutputs(const OutputPaths& out, const XmlNode& root);

// Throws std::runtime_error when two scenes of one command would write the same file.
void checkDistinct(const std::vector<std::string>& scenes, const std::vector<OutputPaths>& outputs);

}  // namespace lp::app
