#include "core/bidir/vertex.h"
#include "core/emitter/emitter.h"

namespace lp {
namespace bidir {

bool PathVertex::atInfinity() const {
  return kind == VertexKind::Environment || (kind == VertexKind::Emitter && emitter && emitter->isInfinite());
}

Vec3 directionBetween(const PathVertex& from, const PathVertex& to) {
  if (to.atInfinity()) return to.toSky;
  if (from.atInfinity()) return -from.toSky;
  const Vec3 d = to.p() - from.p();
  const float len = glm::length(d);
  return len > 0.f ? d / len : Vec3(0.f);
}

double solidAngleToArea(double pdfSolidAngle, const PathVertex& from, const PathVertex& to) {
  if (to.atInfinity()) return pdfSolidAngle;
  const Vec3 d = to.p() - from.p();
  const double dist2 = double(glm::dot(d, d));
  if (!(dist2 > 0.0)) return 0.0;
  double cosTo = 1.0;
  if (to.hasNormal()) cosTo = std::abs(double(glm::dot(to.ng(), d))) / std::sqrt(dist2);
  return pdfSolidAngle * cosTo / dist2;
}

}  // namespace bidir
}  // namespace lp
