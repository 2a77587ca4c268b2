// Turns a parsed XML tree into live objects: children first, then the object itself through
// the plugin registry; then every parameter the object never read is reported at its
// file:line (a warning, or an error under -w).
#pragma once
#include "core/scene/scene.h"
#include "core/xml/xml.h"
#include <memory>
#include <string>
#include <vector>

namespace lp {

// How a build went, for the load report of the statistics block.
struct BuildReport {
  double seconds = 0.0;   // wall time of the whole build, the scene's acceleration structure included
  bool parallel = false;  // the objects were built in parallel (false: one after another, as
                          // after any error or warning under -w, a reference cycle, an unknown
                          // plugin or an emitter shared by shapes; see Builder::prebuild)
};

// Builds the scene the tree describes, as it is: nothing is added, so a scene that names no
// integrator has none (the command line gives such a scene its default before building).
// Objects that do not depend on each other are built at the same time, on the threads that
// tbb allows (lightpath -p); the scene, the warnings and the errors are those of a build one
// object after another.
std::shared_ptr<Scene> buildScene(const XmlNodePtr& root, BuildReport* report = nullptr);
// The same, going on after an error (lightpath --check): each top-level object of the scene is
// built in turn and the first error of each is added to `errors`; objects that only fail
// because they use a failed one add nothing. Then the scene itself. Returns the scene, or null
// when `errors` is not empty.
std::shared_ptr<Scene> buildSceneReportingAll(const XmlNodePtr& root, std::vector<LoadError>& errors);
// Creates a single object from a node (and its children); for tests and tools.
ObjectPtr buildObject(const XmlNodePtr& node);

// Every plugin the tree names that cannot be found, once each, at its first file:line, with
// the names that are available: so a user sees all that is missing at once.
std::vector<LoadError> missingPlugins(const XmlNode& root);

// Parses a scene file and builds it (buildScene: as written).
std::shared_ptr<Scene> loadScene(const std::string& path, const Defines& defines = {});

}  // namespace lp
