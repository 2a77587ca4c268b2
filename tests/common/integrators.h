// The integrators that the integrator-generic tests run: the furnace table
// (tests/regression/furnace) and the Mitsuba reference renders (tests/regression/references).
// A new integrator joins all of them with one line here.
#pragma once
#include <ostream>
#include <string>
#include <utility>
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
  // A variant of the plugin: its tests' name, and parameters set as -P name=value would.
  std::string label = "";
  std::vector<std::pair<std::string, std::string>> params = {};
  // The reference renders' scenes (bench keys) for a variant meant for some only; empty: all.
  std::vector<std::string> referenceScenes = {};
  std::string testName() const { return label.empty() ? name : label; }
};

inline const std::vector<IntegratorUnderTest>& integratorsUnderTest() {
  static const std::vector<IntegratorUnderTest> integrators = {
      {"path", true},
      {"bdpt", false},
      {"pcbpt", false},  // its defaults: autoSelect
      // The thesis's pcbpt (counts one, cacheRatio 0.04, the kd-tree's own nearest records) on every scene, and the MIS count and
      // cache ratio that autoSelect chooses on veach-ajar's bench file, there (autoSelect itself
      // renders exactly what it chooses: tests/regression/pcbpt). On the scenes where the cache
      // samples badly the count 64 makes the fireflies autoSelect avoids: at CI's spp its two
      // seed groups' block ratios were 1.22 and 1.34 on the Cornell box and 1.20 and 1.00 on
      // veach-bidir (bound 1.15), with channel means within tolerance on both sides of the
      // reference (0.993-0.995, then 1.005-1.006 on the Cornell box): heavy tails that 8 renders
      // of 4 spp cannot estimate, not an offset; on the area-light dining room they passed but
      // could not see 2%. Its furnace cases run everywhere (docs/pcbpt.md, "Automatic selection").
      {"pcbpt", false, true, "pcbpt_thesis", {{"autoSelect", "false"}, {"recordLookup", "kdtree"}}},
      {"pcbpt", false, true, "pcbpt_count64", {{"autoSelect", "false"}, {"misCounts", "64"}, {"cacheRatio", "0.01"}},
       {"veach-ajar"}},
      // Cache-guided next-event estimation (cacheDirect): the cache's own technique of s = 1,
      // on every scene (its emitters: surface emitters and the dining room's sky at infinity).
      {"pcbpt", false, true, "pcbpt_direct", {{"autoSelect", "false"}, {"cacheDirect", "true"}}},
      // The cache for next-event estimation alone, instead of it (the inner paths bdpt's), one
      // draw a vertex: on the sky-lit dining room, veach-ajar's area light behind the door and
      // the Cornell box.
      {"pcbpt", false, true, "pcbpt_nee",
       {{"autoSelect", "false"}, {"cacheDirect", "true"}, {"cacheInner", "false"}, {"plainDirect", "false"},
        {"connections", "1"}},
       {"dining-room", "veach-ajar", "cornell-box"}},
  };
  return integrators;
}

// The plugins alone, without their variants: for the tests whose scenes do not exercise what
// a variant changes, so that CI does not render them twice.
inline std::vector<IntegratorUnderTest> pluginsUnderTest() {
  std::vector<IntegratorUnderTest> out;
  for (const IntegratorUnderTest& i : integratorsUnderTest())
    if (i.label.empty()) out.push_back(i);
  return out;
}

// For GoogleTest's names of parameterised cases.
inline std::ostream& operator<<(std::ostream& os, const IntegratorUnderTest& i) { return os << i.testName(); }

}  // namespace lptest
