#include "dem/system/run_control.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace beltsim::dem {

RunControl::RunControl(DemSystem& dem, std::ostream* progress, std::string label,
                       long planned_steps, double interval_seconds)
    : dem_(dem), out_(progress), label_(std::move(label)), planned_(planned_steps),
      interval_(interval_seconds), start_(clock::now()), last_(start_)
{
}

void RunControl::set_checkpoint(long every, long origin_step, std::function<void()> write)
{
  checkpoint_every_ = every;
  checkpoint_origin_ = origin_step;
  checkpoint_ = std::move(write);
}

void RunControl::set_stage(std::string stage, long stage_steps)
{
  stage_ = std::move(stage);
  stage_steps_ = stage_steps;
  stage_start_ = done_;
  stage_clock_ = clock::now();
}

double RunControl::elapsed_seconds() const
{
  return std::chrono::duration<double>(clock::now() - start_).count();
}

bool RunControl::advance(long steps)
{
  if (out_ && done_ == 0)
    *out_ << label_ << ": " << dem_.check_time_step().message << std::endl;
  advance_end_ = done_ + steps;
  for (long k = 0; k < steps; ++k) {
    if (interrupted())
      return false;
    dem_.step();
    ++done_;
    particle_steps_ += static_cast<double>(dem_.particles().n_owned());
    const long since = dem_.step_count() - checkpoint_origin_;
    if (checkpoint_every_ > 0 && since > 0 && since % checkpoint_every_ == 0 && checkpoint_)
      checkpoint_();
    // Reading the clock every step would cost more than it tells.
    if (out_ && done_ % 200 == 0 &&
        std::chrono::duration<double>(clock::now() - last_).count() >= interval_)
      report();
  }
  return true;
}

bool RunControl::advance_to(double t)
{
  return advance(std::max(0L, std::lround((t - dem_.time()) / dem_.settings().time_step)));
}

void RunControl::report()
{
  last_ = clock::now();
  const double elapsed = elapsed_seconds();
  const bool staged = stage_steps_ > 0;
  const long done = staged ? done_ - stage_start_ : done_;
  const long total = staged ? stage_steps_ : (planned_ > 0 ? planned_ : advance_end_);
  const double spent =
      staged ? std::chrono::duration<double>(last_ - stage_clock_).count() : elapsed;
  const double eta =
      done > 0 ? spent / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: %s%st = %.4g s, step %ld/%ld%s, %.3g particle-steps/s%s, ETA %.0f s%s",
                label_.c_str(), stage_.c_str(), stage_.empty() ? "" : ", ", dem_.time(), done,
                total, staged ? " of the stage" : "", particle_steps_ / elapsed,
                // The rate of this rank's particles: a total would need a reduction at a step
                // that the ranks, reporting by their own clocks, do not share.
                dem_.distributed() ? " on this rank" : "", std::max(0.0, eta),
                staged ? " (stage)" : "");
  *out_ << line;
  if (status_)
    *out_ << ", " << status_();
  if (dem_.wall_contacts_dropped() > 0)
    *out_ << "; WARNING: " << dem_.wall_contacts_dropped() << " particle-steps touched more than "
          << ParticleStore::max_wall_contacts << " walls, extra contacts left out";
  *out_ << std::endl;
}

} // namespace beltsim::dem
