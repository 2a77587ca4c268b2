#include "core/film/rfilter.h"
#include "core/plugin/builtin.h"
#include <cmath>

namespace lp {
namespace {

// The filters' parameters are documented once, in the registrations at the end.
class BoxFilter final : public ReconstructionFilter {
 public:
  explicit BoxFilter(const Properties& props) {
    radius_ = props.getFloat("radius", 0.5f);
    if (!(radius_ > 0.f)) props.fail("radius", "must be positive");
  }
  float eval(float x) const override { return std::abs(x) <= radius_ ? 1.f : 0.f; }
  std::string toString() const override { return "box[radius=" + std::to_string(radius_) + "]"; }
};

class TentFilter final : public ReconstructionFilter {
 public:
  explicit TentFilter(const Properties& props) {
    radius_ = props.getFloat("radius", 1.f);
    if (!(radius_ > 0.f)) props.fail("radius", "must be positive");
  }
  float eval(float x) const override { return std::max(0.f, 1.f - std::abs(x) / radius_); }
  std::string toString() const override { return "tent[radius=" + std::to_string(radius_) + "]"; }
};

class GaussianFilter final : public ReconstructionFilter {
 public:
  explicit GaussianFilter(const Properties& props) {
    stddev_ = props.getFloat("stddev", 0.5f);
    if (!(stddev_ > 0.f)) props.fail("stddev", "must be positive");
    radius_ = 4.f * stddev_;
    alpha_ = -1.f / (2.f * stddev_ * stddev_);
    floor_ = std::exp(alpha_ * radius_ * radius_);
  }
  float eval(float x) const override { return std::max(0.f, std::exp(alpha_ * x * x) - floor_); }
  std::string toString() const override { return "gaussian[stddev=" + std::to_string(stddev_) + "]"; }

 private:
  float stddev_, alpha_, floor_;
};

}  // namespace

LP_REGISTER_BUILTIN(RFilter, "box", BoxFilter, "Box filter.\n- radius (float, 0.5): half-width in pixels");
LP_REGISTER_BUILTIN(RFilter, "tent", TentFilter, "Tent (triangle) filter.\n- radius (float, 1): half-width in pixels");
LP_REGISTER_BUILTIN(RFilter, "gaussian", GaussianFilter, "Gaussian filter, cut at 4 stddev and shifted to reach zero there (the default filter).\n- stddev (float, 0.5): standard deviation in pixels");

}  // namespace lp
