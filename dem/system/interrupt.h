#pragma once
// Ctrl-C during a long run: the handler only raises a flag; the run loop (RunControl) polls it
// between steps and stops, and the command then writes everything measured so far and a
// restart file.  SIGTERM is taken the same way: OpenMPI's mpirun turns a Ctrl-C into a SIGTERM
// to every rank (and a SIGKILL after odls_base_sigkill_timeout seconds).

#include <stdexcept>

namespace beltsim::dem {

// Installs the SIGINT and SIGTERM handlers for its lifetime and restores the previous ones
// afterwards.  Guards nest: only the outermost installs the handlers and clears the flags, so
// an interrupt seen inside an inner scope is still seen by the command around it.
//
// On MPI ranks a signal reaches the ranks at different steps (or only one of them), yet all must
// stop after the same step, or the others wait forever in the next collective call.  A
// distributed DemSystem therefore folds signalled() into its per-step reduction and calls
// agree() on every rank once any rank was signalled; from require_agreement() on, requested()
// is that agreed stop.
class InterruptGuard
{
public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // Whether to stop: the signal itself, or on ranks the stop agreed on.
  static bool requested();
  static void request(); // what the handler does; also for tests
  // This process received the signal (on ranks: not yet a stop).
  static bool signalled();
  static void require_agreement();
  static void agree();

private:
  void (*previous_int_)(int) = nullptr;
  void (*previous_term_)(int) = nullptr;
};

// Thrown by a scene that cannot return partial results when its run was interrupted.
struct Interrupted : std::runtime_error
{
  Interrupted() : std::runtime_error("interrupted (Ctrl-C)") {}
};

} // namespace beltsim::dem
