// The uv remapping every 2D texture of Mitsuba 0.6 shares: uv' = uv * (uscale, vscale) +
// (uoffset, voffset), with `uvscale` setting both scales at once.
#pragma once
#include "core/math/vec.h"
#include "core/properties.h"
#include <sstream>
#include <string>

namespace lp {

struct UvTransform {
  Point2 scale{1.f, 1.f};
  Point2 offset{0.f, 0.f};

  static UvTransform fromProperties(const Properties& props) {
    UvTransform t;
    const float both = props.getFloat("uvscale", 1.f);
    t.scale = Point2(props.getFloat("uscale", both), props.getFloat("vscale", both));
    t.offset = Point2(props.getFloat("uoffset", 0.f), props.getFloat("voffset", 0.f));
    return t;
  }
  Point2 apply(const Point2& uv) const { return uv * scale + offset; }
  bool isIdentity() const { return scale == Point2(1.f) && offset == Point2(0.f); }
  std::string toString() const {
    std::ostringstream os;
    os << "uvScale=(" << scale.x << ", " << scale.y << "), uvOffset=(" << offset.x << ", " << offset.y << ")";
    return os.str();
  }
};

}  // namespace lp
