// Deterministic integration over the sphere of directions, for albedos (integrals of
// f |cos wo|) that Monte Carlo estimates are compared with.
//
// A product rule in polar coordinates (theta, phi) about an axis, in zones:
//  - the cap around the axis, where a lobe of angular scale `width` lives, in the variable x of
//    Chi2Options' lobeAlignedCells: tau = tan^2(theta / 2) = width^2 x / (1 - x),
//    cos theta = (1 - x - w^2 x) / (1 - x + w^2 x), |d cos / dx| = 2 w^2 / (1 - x + w^2 x)^2, for
//    x up to 0.9 (tau up to 9 w^2: a GGX lobe of alpha = w about the axis has 90% of its mass
//    there);
//  - the rest of the sphere, uniform in cos theta, where heavy tails lie.
// The plane perpendicular to the axis (theta = 90 degrees; the horizon when the axis is the
// normal, where densities of normals and one-sided BSDFs stop) is always a zone boundary: the cap
// ends there when the lobe is that wide (w > 1/3), else the rest is split there.
// In theta: composite Gauss-Legendre rules (panels of `order` nodes; nodes by Newton's method on
// the Legendre polynomial, weights by Abramowitz-Stegun 25.4.29). In phi: the trapezoid rule
// with `phiPoints` points, exact for trigonometric polynomials of degree below phiPoints. Kinks
// cost accuracy; callers check convergence by comparing two resolutions.
#pragma once
#include "core/math/frame.h"
#include "core/math/vec.h"
#include <cmath>
#include <functional>
#include <vector>

namespace lptest {

struct GaussLegendre {
  std::vector<double> nodes, weights;  // on [-1, 1]
  explicit GaussLegendre(int n) {
    for (int i = 0; i < n; ++i) {
      double x = std::cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;  // P_0, P_1, then the three-term recurrence up to P_n
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      nodes.push_back(x);
      weights.push_back(2.0 / ((1.0 - x * x) * dp * dp));
    }
  }
};

struct SphereRule {
  int capPanels = 32, restPanels = 64, order = 8, phiPoints = 256;
  SphereRule doubled() const { return {2 * capPanels, 2 * restPanels, order, 2 * phiPoints}; }
};

inline double integrateSphere(const std::function<double(const lp::Vec3&)>& f, const lp::Vec3& axis, double width,
                              const SphereRule& rule = SphereRule()) {
  const lp::Frame frame(glm::normalize(axis));
  const GaussLegendre gl(rule.order);
  const double w2 = width * width, twoPi = 6.283185307179586;
  auto ring = [&](double cosTheta) {
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    double sum = 0.0;
    for (int j = 0; j < rule.phiPoints; ++j) {
      const double phi = twoPi * (j + 0.5) / rule.phiPoints;
      const lp::Vec3 local(float(sinTheta * std::cos(phi)), float(sinTheta * std::sin(phi)), float(cosTheta));
      sum += f(frame.toWorld(local));
    }
    return sum * (twoPi / rule.phiPoints);
  };
  // Gauss-Legendre over [a, b] of g.
  auto gauss = [&](double a, double b, int panels, const std::function<double(double)>& g) {
    double sum = 0.0;
    const double half = 0.5 * (b - a) / panels;
    for (int p = 0; p < panels; ++p)
      for (int k = 0; k < rule.order; ++k) sum += half * gl.weights[k] * g(a + half * (2 * p + 1 + gl.nodes[k]));
    return sum;
  };
  const double xCap = std::min(0.9, 1.0 / (1.0 + w2));  // x = 1 / (1 + w^2) is theta = 90 degrees
  double sum = gauss(0.0, xCap, rule.capPanels, [&](double x) {
    const double d = 1.0 - x + w2 * x;
    return 2.0 * w2 / (d * d) * ring((1.0 - x - w2 * x) / d);
  });
  const double cosCap = (1.0 - xCap - w2 * xCap) / (1.0 - xCap + w2 * xCap);
  if (cosCap > 1e-12) {
    sum += gauss(0.0, cosCap, rule.restPanels, ring);
    sum += gauss(-1.0, 0.0, rule.restPanels, ring);
  } else {
    sum += gauss(-1.0, cosCap, rule.restPanels, ring);
  }
  return sum;
}

}  // namespace lptest
