// libFuzzer target: a scene file through the whole loading path, as `lightpath scene.xml` takes
// it up to the first rendered pixel: the XML reader with <default>/$-substitution, includes and
// nesting limits, then every plugin the file names built from its parameters (value and
// transform checks, mesh and texture loading relative to the file). Rendering is left out: it
// is not input handling, and it would make each run seconds long.
#include "core/error.h"
#include "core/image/image.h"
#include "core/scene/builder.h"
#include "core/xml/xml.h"
#include "fuzz_input_file.h"
#include <filesystem>
#include <fstream>

namespace {

// The files the seed scenes (tests/fuzz/seeds/scene_xml) name, beside the input: a mesh, a
// texture and an include, so that mutated scenes reach the loaders behind them.
void writeCompanionFiles() {
  const std::string folder = lpfuzz::scratchFolder();
  std::filesystem::create_directories(folder + "/models");
  std::filesystem::create_directories(folder + "/textures");
  std::ofstream(folder + "/models/quad.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                                "f 1/1 2/2 3/3 4/4\n";
  std::ofstream(folder + "/include.xml")
      << "<scene version=\"0.6.0\"><bsdf type=\"diffuse\" id=\"grey\"/>"
         "<shape type=\"sphere\"><float name=\"radius\" value=\"0.1\"/><ref id=\"grey\"/></shape></scene>\n";
  lp::Image grid(4, 4, 3);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) grid.at(x, y, c) = ((x + y) % 2) ? 0.8f : 0.1f;
  lp::writePNG(folder + "/textures/grid.png", grid);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool ready = (writeCompanionFiles(), true);
  (void)ready;
  const std::string path = lpfuzz::writeInput(data, size, "xml");
  try {
    // One -D value, so that inputs can exercise the override of a <default> as well.
    lp::Defines defines{{"spp", "2"}};
    lp::XmlNodePtr root = lp::parseSceneFile(path, defines);
    (void)lp::buildScene(root);
  } catch (const lp::LoadError&) {
    // the expected refusal: a located message
  }
  return 0;
}
