// Small scenes written for the render tests: a floor and a back wall lit by a square light
// under the ceiling that faces down, seen by a camera that also sees the light's emitting side.
#pragma once
#include "core/scene/builder.h"
#include "core/xml/xml.h"
#include <fstream>
#include <memory>
#include <string>

namespace lptest {

// Parameters (as <default>s, so -D or Defines can change them): hide (boolean), radiance,
// radianceScale, spp, width, height, seed. The light's radiance is radiance x radianceScale,
// formed when the light is evaluated: radiance=1e30 radianceScale=1e30 is two finite inputs whose
// product overflows to Inf during the render (Inf itself is refused when the scene loads).
inline std::string litRoomXml() {
  return R"(<scene version="0.6.0">
  <default name="hide" value="false"/>
  <default name="radiance" value="10"/>
  <default name="radianceScale" value="1"/>
  <default name="spp" value="4"/>
  <default name="width" value="32"/>
  <default name="height" value="32"/>
  <integrator type="path"><boolean name="hideEmitters" value="$hide"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="60"/>
    <transform name="toWorld"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm"><integer name="width" value="$width"/><integer name="height" value="$height"/>
      <rfilter type="box"/></film>
  </sensor>
  <shape type="rectangle"> <!-- back wall, normal +z -->
    <transform name="toWorld"><scale value="2"/><translate z="-1"/></transform>
  </shape>
  <shape type="rectangle"> <!-- floor, normal +y -->
    <transform name="toWorld"><scale value="2"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
  </shape>
  <shape type="rectangle"> <!-- light, normal -y, black so that it reflects nothing -->
    <transform name="toWorld"><scale value="0.5"/><rotate x="1" angle="90"/><translate y="0.8"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    <emitter type="area"><texture type="scale" name="radiance"><float name="scale" value="$radianceScale"/>
      <rgb name="value" value="$radiance"/></texture></emitter>
  </shape>
</scene>
)";
}

inline std::shared_ptr<lp::Scene> buildFromXml(const std::string& xml, const lp::Defines& defines = {}) {
  return lp::buildScene(lp::parseSceneString(xml, "test-scene.xml", defines));
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

}  // namespace lptest
