// Progress on stderr: a redrawn bar on a terminal, a plain line every ~10% otherwise.
#pragma once

namespace lp {

class Progress {
 public:
  // total: number of passes (0 when only a time limit bounds the render).
  Progress(bool enabled, double total, double timeLimit);
  void update(double done, double seconds);
  void finish(double seconds);

 private:
  bool enabled_, terminal_;
  double total_, timeLimit_;
  int lastDecile_ = -1;
  double lastDraw_ = -1.0;
  double done_ = 0.0;
};

}  // namespace lp
