#include "core/render/render_group.h"
#include <cstdlib>

namespace lp {

namespace {

class SoloGroup final : public RenderGroup {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::string describeRank() const override { return ""; }
  void gatherAtRoot(const Parcel& mine, const std::function<void(int, const Parcel&)>& atRoot) override {
    atRoot(0, mine);
  }
  // With one rank every reduction is the rank's own values.
  void broadcastFromRoot(std::vector<int64_t>&) override {}
  void sumOverRanks(std::vector<int64_t>&) override {}
  void maxOverRanks(std::vector<int64_t>&) override {}
  void sumAtRoot(std::vector<double>&) override {}
  [[noreturn]] void abortAll(int exitCode) override { std::exit(exitCode); }
};

}  // namespace

RenderGroup& soloGroup() {
  static SoloGroup group;
  return group;
}

}  // namespace lp
