#include "agreement.h"
#include "core/error.h"
#include "core/interrupt.h"
#include <sstream>

namespace lp::app {

int reportFailure(const std::exception& e, std::ostream& out) {
  if (dynamic_cast<const Interrupted*>(&e)) {
    out << "lightpath: " << e.what() << "; nothing was written\n";
    return 128 + (interruptSignal() != 0 ? interruptSignal() : 2);
  }
  if (const auto* load = dynamic_cast<const LoadError*>(&e)) out << load->describe() << "\n";
  else out << "lightpath: error: " << e.what() << "\n";
  return 1;
}

int runOnEveryRank(RenderGroup& group, std::ostream& err, const std::function<int(std::ostream& report)>& step) {
  std::ostringstream report;
  int code = 0;
  try {
    code = step(report);
  } catch (const std::exception& e) {
    code = reportFailure(e, report);
  }
  const int ranks = group.size(), me = group.rank();
  // The lowest failing rank as the largest of (ranks - rank): 0 when none failed.
  std::vector<int64_t> lowest = {code != 0 ? ranks - me : 0};
  group.maxOverRanks(lowest);
  if (lowest[0] == 0) return 0;
  const int reporter = ranks - int(lowest[0]);
  std::vector<int64_t> outcome = {me == reporter ? code : 0, code != 0 ? 1 : 0};
  group.sumOverRanks(outcome);
  if (me == reporter) {
    if (reporter != 0) err << "lightpath: " << group.describeRank() << " failed:\n";
    err << report.str();
    if (ranks > 1)
      err << "lightpath: " << outcome[1] << " of " << ranks << " ranks failed; the report above is rank " << reporter
          << "'s\n";
    err.flush();
  }
  return int(outcome[0]);
}

}  // namespace lp::app
