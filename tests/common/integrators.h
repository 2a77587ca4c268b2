// The integrators that the integrator-generic tests run: the furnace table
// (tests/regression/furnace) and the Mitsuba reference renders (tests/regression/references).
// A new integrator joins all of them with one line here.
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace lptest {

struct IntegratorUnderTest {
  std::string name;  // the plugin's name, as in <integrator type="...">
  // Whether each pixel is estimated from its own camera samples alone. Then a pixel whose camera
  // rays see nothing but emission is exact; an integrator that also splats light-tracing samples
  // onto the film (bdpt's t = 1 strategies) estimates the same value with noise.
  bool cameraSamplesOnly;
  // Whether the Mitsuba reference renders (label slow) run it. pcbpt does not yet: its samples
  // within a pass share one cache of M emitter subpaths, so the two renders' errors are
  // correlated across the image and the bias test's noise estimate is unreliable at the spp CI
  // can afford (measured: cornell-box at 16 spp ratio 1.52 with means within 0.26%, veach-mis at
  // 64 spp 1.72, as bdpt has there at 64 spp). Open in docs/pcbpt.md.
  bool againstReferences = true;
};

inline const std::vector<IntegratorUnderTest>& integratorsUnderTest() {
  static const std::vector<IntegratorUnderTest> integrators = {
      {"path", true},
      {"bdpt", false},
      {"pcbpt", false, false},
  };
  return integrators;
}

// For GoogleTest's names of parameterised cases.
inline std::ostream& operator<<(std::ostream& os, const IntegratorUnderTest& i) { return os << i.name; }

}  // namespace lptest
