#include "core/film/rfilter.h"
#include "core/plugin/builtin.h"
#include <cmath>

namespace lp {
namespace {

// A filter's support radius in pixels: at least half a pixel, so that every sample reaches some
// pixel (a box of radius 1e-30 catches none, a black image), and at most 8, beyond which a
// sample's splat costs hundreds of pixels (a radius of 300 is 60x slower) for no use.
void checkFilterRadius(const Properties& props, const char* name, float radius) {
  if (!(radius >= 0.5f && radius <= 8.f))
    props.fail(name, "gives a filter radius of " + std::to_string(radius) + " pixels; it must lie in [0.5, 8]");
}

// The filters' parameters are documented once, in the registrations at the end.
class BoxFilter final : public ReconstructionFilter {
 public:
  explicit BoxFilter(const Properties& props) {
    radius_ = props.getFloat("radius", 0.5f);
    checkFilterRadius(props, "radius", radius_);
  }
  float eval(float x) const override { return std::abs(x) <= radius_ ? 1.f : 0.f; }
  std::string toString() const override { return "box[radius=" + std::to_string(radius_) + "]"; }
};

class TentFilter final : public ReconstructionFilter {
 public:
  explicit TentFilter(const Properties& props) {
    radius_ = props.getFloat("radius", 1.f);
    checkFilterRadius(props, "radius", radius_);
  }
  float eval(float x) const override { return std::max(0.f, 1.f - std::abs(x) / radius_); }
  std::string toString() const override { return "tent[radius=" + std::to_string(radius_) + "]"; }
};

class GaussianFilter final : public ReconstructionFilter {
 public:
  explicit GaussianFilter(const Properties& props) {
    stddev_ = props.getFloat("stddev", 0.5f);
    radius_ = 4.f * stddev_;
    checkFilterRadius(props, "stddev", radius_);
    alpha_ = -1.f / (2.f * stddev_ * stddev_);
    floor_ = std::exp(alpha_ * radius_ * radius_);
  }
  float eval(float x) const override { return std::max(0.f, std::exp(alpha_ * x * x) - floor_); }
  std::string toString() const override { return "gaussian[stddev=" + std::to_string(stddev_) + "]"; }

 private:
  float stddev_, alpha_, floor_;
};

}  // namespace

LP_REGISTER_BUILTIN(RFilter, "box", BoxFilter, "Box filter.\n- radius (float, 0.5): half-width in pixels, in [0.5, 8]");
LP_REGISTER_BUILTIN(RFilter, "tent", TentFilter, "Tent (triangle) filter.\n- radius (float, 1): half-width in pixels, in [0.5, 8]");
LP_REGISTER_BUILTIN(RFilter, "gaussian", GaussianFilter, "Gaussian filter, cut at 4 stddev and shifted to reach zero there (the default filter).\n- stddev (float, 0.5): standard deviation in pixels, in [0.125, 2] (a radius of 4 stddev in [0.5, 8])");

}  // namespace lp
