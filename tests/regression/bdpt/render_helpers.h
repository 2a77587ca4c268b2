// Rendering scene files with extra integrator parameters through the core API, for the bdpt
// regression tests.
#pragma once
#include "core/image/image.h"
#include "core/scene/scene.h"
#include "core/xml/xml.h"
#include <memory>
#include <string>

namespace bdpttest {

// Loads `path` with `defines`; `integratorXml` (e.g. `<boolean name="strategies" value="true"/>`)
// is added inside the file's <integrator> element. Errors are LoadErrors, as for any scene.
std::shared_ptr<lp::Scene> loadScene(const std::string& path, const lp::Defines& defines,
                                     const std::string& integratorXml);

// Renders `spp` passes with `seed`; the scene's own sampler count is ignored. A sample that was
// NaN, Inf or negative fails the test (lptest::renderExpectingValidSamples).
lp::Image render(lp::Scene& scene, uint32_t spp, uint64_t seed);

// The integrator's extra image `name` (e.g. "part-inner") after `passes` passes; empty if it has
// none of that name.
lp::Image extraImage(const lp::Scene& scene, uint32_t passes, const std::string& name);

}  // namespace bdpttest
