#include "core/render/progress.h"
#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace lp {

Progress::Progress(bool enabled, double total, double timeLimit)
    : enabled_(enabled), terminal_(isatty(2) != 0), total_(total), timeLimit_(timeLimit) {}

void Progress::update(double done, double seconds) {
  done_ = done;
  if (!enabled_) return;
  double fraction = total_ > 0.0 ? done / total_ : 0.0;
  if (timeLimit_ > 0.0) fraction = std::max(fraction, seconds / timeLimit_);
  fraction = std::min(1.0, fraction);
  if (terminal_) {
    if (seconds - lastDraw_ < 0.1 && fraction < 1.0) return;
    lastDraw_ = seconds;
    const int width = 40, filled = int(fraction * width);
    std::fprintf(stderr, "\rRendering [%.*s%*s] %3d%% %6.1f s, %.0f spp", filled,
                 "########################################", width - filled, "", int(fraction * 100.0), seconds, done);
    std::fflush(stderr);
  } else {
    const int decile = int(fraction * 10.0);
    if (decile <= lastDecile_) return;
    lastDecile_ = decile;
    std::fprintf(stderr, "Rendering: %3d%% (%.0f spp, %.1f s)\n", decile * 10, done, seconds);
  }
}

void Progress::finish(double seconds) {
  if (enabled_ && terminal_) std::fprintf(stderr, "\n");
}

}  // namespace lp
