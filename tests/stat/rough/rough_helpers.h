// Shared pieces of the rough-BSDF statistical tests: building the plugins and the parameter grid.
#pragma once
#include "core/bsdf/bsdf.h"
#include "core/plugin/plugin.h"
#include "stat/bsdf/bsdf_helpers.h"
#include "stat/common/chi2.h"
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace roughtest {

// Upper bound of the number of chi-square tests in this executable (for the Sidak correction).
constexpr int kChi2Tests = 800;

// BSDFs are built by name from the plugin directory: lptest::makeBSDF (stat/bsdf/bsdf_helpers.h).
using lptest::makeBSDF;

// One roughness setting: isotropic alpha, or alphaU != alphaV.
struct Roughness {
  float alphaU, alphaV;
  bool anisotropic() const { return alphaU != alphaV; }
};

inline std::vector<Roughness> roughnessGrid(bool withAnisotropic) {
  std::vector<Roughness> r = {{0.05f, 0.05f}, {0.2f, 0.2f}, {0.5f, 0.5f}, {1.0f, 1.0f}};
  if (withAnisotropic) r.push_back({0.1f, 0.4f});
  return r;
}

inline const std::vector<std::string>& distributions() {
  static const std::vector<std::string> d = {"beckmann", "ggx", "phong"};
  return d;
}

inline lp::Properties roughProps(const std::string& distribution, const Roughness& r, bool sampleVisible = true) {
  lp::Properties p;
  p.setString("distribution", distribution);
  if (r.anisotropic()) {
    p.setFloat("alphaU", r.alphaU);
    p.setFloat("alphaV", r.alphaV);
  } else {
    p.setFloat("alpha", r.alphaU);
  }
  p.setBool("sampleVisible", sampleVisible);
  return p;
}

inline std::string describe(const std::string& plugin, const std::string& distribution, const Roughness& r,
                            float cosThetaI, lp::TransportMode mode) {
  return plugin + " " + distribution + " alpha=(" + std::to_string(r.alphaU) + ", " + std::to_string(r.alphaV) +
         ") cos_i=" + std::to_string(cosThetaI) + (mode == lp::TransportMode::Radiance ? " radiance" : " importance");
}

}  // namespace roughtest
