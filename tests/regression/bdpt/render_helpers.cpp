#include "render_helpers.h"
#include "core/error.h"
#include "common/render.h"
#include "core/render/renderer.h"
#include "core/scene/builder.h"
#include <fstream>
#include <sstream>

namespace bdpttest {

std::shared_ptr<lp::Scene> loadScene(const std::string& path, const lp::Defines& defines,
                                     const std::string& integratorXml) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  if (!integratorXml.empty()) {
    const size_t open = xml.find("<integrator");
    const size_t close = open == std::string::npos ? open : xml.find('>', open);
    if (close == std::string::npos) throw lp::LoadError(path + ": no <integrator> element to add parameters to");
    if (xml[close - 1] == '/') {  // <integrator type="..."/>
      xml.replace(close - 1, 2, ">" + integratorXml + "</integrator>");
    } else {
      xml.insert(close + 1, integratorXml);
    }
  }
  return lp::buildScene(lp::parseSceneString(xml, path, defines));
}

lp::Image render(lp::Scene& scene, uint32_t spp, uint64_t seed) {
  scene.sensor().sampler().setSeed(seed);
  scene.sensor().sampler().setSampleCount(int(spp));
  lp::RenderOptions options;
  options.progress = false;
  return lptest::renderExpectingValidSamples(scene, options, scene.integrator().toString()).image;
}

lp::Image extraImage(const lp::Scene& scene, uint32_t passes, const std::string& name) {
  for (auto& [imageName, image] : scene.integrator().extraImages(passes))
    if (imageName == name) return image;
  return {};
}

}  // namespace bdpttest
