#include "core/interrupt.h"
#include <atomic>
#include <csignal>

namespace lp {

namespace {
std::atomic<bool> interruptFlag{false};
std::atomic<int> interruptSignalNumber{0};

extern "C" void onInterruptSignal(int sig) {
  interruptSignalNumber.store(sig);
  interruptFlag.store(true);
  // A second Ctrl-C ends the program at once.
  std::signal(sig, SIG_DFL);
}
}  // namespace

void installInterruptHandler() {
  std::signal(SIGINT, onInterruptSignal);
  std::signal(SIGTERM, onInterruptSignal);
}
void requestInterrupt() { interruptFlag.store(true); }
bool interruptRequested() { return interruptFlag.load(); }
int interruptSignal() { return interruptSignalNumber.load(); }
void clearInterrupt() { interruptFlag.store(false); }

}  // namespace lp
