// Ctrl-C and SIGTERM: a process-wide flag that the signal handlers set and the render loop and
// the scene builder read (between tiles, between objects), and the signal that set it.
#pragma once
#include <exception>

namespace lp {

// Thrown when an interrupt arrives while a scene loads (there is no image to write yet).
struct Interrupted : std::exception {
  const char* what() const noexcept override { return "interrupted while loading the scene"; }
};

// Installs SIGINT/SIGTERM handlers that set the flag; a second signal ends the process at once.
void installInterruptHandler();
void requestInterrupt();
bool interruptRequested();
// The signal that asked for the interrupt (SIGINT, SIGTERM), 0 if none did: the exit code is
// 128 + it, as shells report a process ended by that signal (130 for Ctrl-C, 143 for SIGTERM).
int interruptSignal();
void clearInterrupt();
// For the long loops of loaders (a mesh file of millions of lines): throws Interrupted when an
// interrupt has arrived, so that Ctrl-C is answered inside one large file too.
inline void throwIfInterrupted() {
  if (interruptRequested()) throw Interrupted();
}

}  // namespace lp
