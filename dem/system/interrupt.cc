#include "dem/system/interrupt.h"

#include <csignal>

namespace beltsim::dem {
namespace {

volatile std::sig_atomic_t interrupted = 0;
int depth = 0; // guards alive; set and read on the main thread only

extern "C" void on_interrupt(int)
{
  interrupted = 1;
}

} // namespace

InterruptGuard::InterruptGuard()
{
  if (depth++ > 0)
    return;
  previous_ = std::signal(SIGINT, on_interrupt);
  interrupted = 0;
}

InterruptGuard::~InterruptGuard()
{
  if (--depth == 0)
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

} // namespace beltsim::dem
