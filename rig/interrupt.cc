#include "rig/interrupt.h"

#include <csignal>

namespace beltsim::rig {
namespace {

volatile std::sig_atomic_t interrupted = 0;

extern "C" void on_interrupt(int)
{
  interrupted = 1;
}

} // namespace

InterruptGuard::InterruptGuard() : previous_(std::signal(SIGINT, on_interrupt))
{
  interrupted = 0;
}

InterruptGuard::~InterruptGuard()
{
  std::signal(SIGINT, previous_);
}

bool InterruptGuard::requested()
{
  return interrupted != 0;
}

void InterruptGuard::request()
{
  interrupted = 1;
}

} // namespace beltsim::rig
