#pragma once
// Ctrl-C during a long run: the handler only raises a flag; the run loop (RunControl) polls it
// between steps and stops, and the command then writes everything measured so far and a
// restart file.

#include <stdexcept>

namespace beltsim::dem {

// Installs the SIGINT handler for its lifetime and restores the previous one afterwards.
// Guards nest: only the outermost installs the handler and clears the flag, so an interrupt
// seen inside an inner scope is still seen by the command around it.
class InterruptGuard
{
public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  static bool requested();
  static void request(); // what the handler does; also for tests

private:
  void (*previous_)(int) = nullptr;
};

// Thrown by a scene that cannot return partial results when its run was interrupted.
struct Interrupted : std::runtime_error
{
  Interrupted() : std::runtime_error("interrupted (Ctrl-C)") {}
};

} // namespace beltsim::dem
