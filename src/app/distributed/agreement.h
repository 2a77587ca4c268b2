// How the ranks of a distributed render agree that a step (loading the scene, checking the
// outputs, writing them) worked everywhere before they go on: a rank that failed must not leave
// the others waiting for it in the render's exchanges, and the user must get one message, not
// one per rank.
#pragma once
#include "core/render/render_group.h"
#include <functional>
#include <ostream>
#include <string>

namespace lp::app {

// Writes the message of an error as a single process prints it and returns its exit code:
// Interrupted 128 + the signal, any other 1 (LoadError with its file:line:col).
int reportFailure(const std::exception& e, std::ostream& out);

// Runs `step` on this rank, then agrees with the others: returns 0 when every rank's step
// returned 0, else the exit code of the lowest-numbered rank that failed, on every rank. That
// rank alone prints its report (what the step wrote to its stream, and the message of an
// exception it threw, as a single process prints them) to `err`, headed by which rank it is
// when it is not rank 0, and with the number of ranks that failed (reportFailure's codes).
int runOnEveryRank(RenderGroup& group, std::ostream& err, const std::function<int(std::ostream& report)>& step);

}  // namespace lp::app
