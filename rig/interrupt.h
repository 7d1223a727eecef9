#pragma once
// Ctrl-C during a long rig run: the handler only raises a flag; the time loop polls it between
// steps, stops, and the command then writes everything measured so far (and a restart file).

namespace beltsim::rig {

// Installs the SIGINT handler for its lifetime and restores the previous one afterwards.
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
  void (*previous_)(int);
};

} // namespace beltsim::rig
