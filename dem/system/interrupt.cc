#include "dem/system/interrupt.h"

#include <csignal>

namespace beltsim::dem {
namespace {

volatile std::sig_atomic_t interrupted = 0;
// Set and read on the main thread only.
int depth = 0; // guards alive
bool agreement_required = false, agreed = false;

extern "C" void on_interrupt(int)
{
  interrupted = 1;
}

} // namespace

InterruptGuard::InterruptGuard()
{
  if (depth++ > 0)
    return;
  previous_int_ = std::signal(SIGINT, on_interrupt);
  previous_term_ = std::signal(SIGTERM, on_interrupt);
  interrupted = 0;
  agreed = false;
}

InterruptGuard::~InterruptGuard()
{
  if (--depth > 0)
    return;
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

bool InterruptGuard::requested()
{
  return agreement_required ? agreed : interrupted != 0;
}

void InterruptGuard::request()
{
  interrupted = 1;
}

bool InterruptGuard::signalled()
{
  return interrupted != 0;
}

void InterruptGuard::require_agreement()
{
  agreement_required = true;
}

void InterruptGuard::agree()
{
  agreed = true;
}

} // namespace beltsim::dem
