#include "core/bidir/options.h"
#include "core/bidir/path_storage.h"
#include <algorithm>
#include <sstream>

namespace lp {
namespace bidir {

int BidirOptions::maxLength() const {
  // s + t - 1 <= (MaxSubpathVertices - 1) + MaxSubpathVertices - 1 for any two stored subpaths.
  return maxDepth < 0 ? 2 * MaxSubpathVertices : maxDepth;
}
int BidirOptions::sensorVertices() const {
  return maxDepth < 0 ? MaxSubpathVertices : std::min(maxDepth + 1, MaxSubpathVertices);
}
int BidirOptions::emitterVertices() const {
  return maxDepth < 0 ? MaxSubpathVertices - 1 : std::min(maxDepth, MaxSubpathVertices - 1);
}
int BidirOptions::strategyImageLength() const {
  return strategies ? std::min(strategyMaxDepth, maxLength()) : 0;
}

BidirOptions readBidirOptions(const Properties& props) {
  BidirOptions o;
  o.maxDepth = props.getInt32("maxDepth", -1);
  o.rrDepth = props.getInt32("rrDepth", 5);
  o.lightImage = props.getBool("lightImage", true);
  o.sampleDirect = props.getBool("sampleDirect", true);
  o.strategies = props.getBool("strategies", false);
  o.strategyMaxDepth = props.getInt32("strategyMaxDepth", 5);
  o.innerOnly = props.getBool("inner", false);
  const std::string h = props.getString("misHeuristic", "balance");
  if (!parseMisHeuristic(h, o.heuristic))
    props.fail("misHeuristic", "must be \"balance\" or \"power\", not \"" + h + "\"");
  if (o.maxDepth < -1 || o.maxDepth == 0) props.fail("maxDepth", "must be -1 (unbounded) or at least 1");
  if (o.rrDepth <= 0) props.fail("rrDepth", "must be at least 1");
  if (o.strategyMaxDepth < 1 || o.strategyMaxDepth > 12)
    props.fail("strategyMaxDepth", "must lie between 1 and 12 (each length adds length + 1 image pairs)");
  return o;
}

std::vector<std::pair<std::string, std::string>> BidirOptions::parameters() const {
  auto b = [](bool v) { return std::string(v ? "true" : "false"); };
  return {{"maxDepth", std::to_string(maxDepth)},     {"rrDepth", std::to_string(rrDepth)},
          {"lightImage", b(lightImage)},              {"sampleDirect", b(sampleDirect)},
          {"misHeuristic", misHeuristicName(heuristic)}, {"strategies", b(strategies)},
          {"inner", b(innerOnly)}};
}

std::string BidirOptions::describe() const {
  std::ostringstream os;
  os << "maxDepth=" << maxDepth << ", rrDepth=" << rrDepth << ", lightImage=" << (lightImage ? "true" : "false")
     << ", sampleDirect=" << (sampleDirect ? "true" : "false") << ", misHeuristic=" << misHeuristicName(heuristic)
     << (innerOnly ? ", inner" : "") << (strategies ? ", strategies" : "");
  return os.str();
}

}  // namespace bidir
}  // namespace lp
