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
  // Whether the Mitsuba reference renders (label slow) run it.
  bool againstReferences = true;
};

inline const std::vector<IntegratorUnderTest>& integratorsUnderTest() {
  static const std::vector<IntegratorUnderTest> integrators = {
      {"path", true},
      {"bdpt", false},
      {"pcbpt", false},
  };
  return integrators;
}

// For GoogleTest's names of parameterised cases.
inline std::ostream& operator<<(std::ostream& os, const IntegratorUnderTest& i) { return os << i.name; }

}  // namespace lptest
