// Reconstruction filters, as Mitsuba 0.6 defines them (box radius 0.5, tent radius 1,
// gaussian stddev 0.5 truncated at 4 stddev). Separable: weight(x, y) = eval(x) * eval(y).
#pragma once
#include "core/object.h"

namespace lp {

class ReconstructionFilter : public Object {
 public:
  ObjectKind kind() const override { return ObjectKind::RFilter; }
  float radius() const { return radius_; }
  virtual float eval(float x) const = 0;

 protected:
  float radius_ = 0.5f;
};

}  // namespace lp
