#include "rig/progress.h"

#include <cstdio>
#include <ostream>

namespace beltsim::rig {

Progress::Progress(std::ostream* out, long total_steps, double interval_seconds)
    : out_(out), total_(total_steps), interval_(interval_seconds), start_(clock::now()),
      last_(start_)
{
}

double Progress::elapsed_seconds() const
{
  return std::chrono::duration<double>(clock::now() - start_).count();
}

void Progress::step(double simulated_time, std::size_t particles)
{
  ++done_;
  particle_steps_ += static_cast<double>(particles);
  if (!out_ || done_ % 200 != 0)
    return; // reading the clock every step would cost more than it tells
  const auto now = clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_)
    return;
  last_ = now;
  const double elapsed = elapsed_seconds();
  const double eta = elapsed / done_ * static_cast<double>(total_ - done_);
  char line[256];
  std::snprintf(line, sizeof line,
                "rig: %s, t = %.3f s, step %ld/%ld, %.3g particle-steps/s, ETA %.0f s\n",
                stage_.c_str(), simulated_time, done_, total_, particle_steps_ / elapsed, eta);
  *out_ << line << std::flush;
}

} // namespace beltsim::rig
