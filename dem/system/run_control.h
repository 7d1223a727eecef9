#pragma once
// The one run loop of every scene.  A scene describes its walls, motions and sensors on a
// DemSystem and hands it to a RunControl, which advances it, prints one progress line every few
// seconds (stage, simulated time, steps, particle-steps per second, ETA of the whole run), stops
// on Ctrl-C and writes checkpoints at a cadence.  No scene writes its own step loop.

#include "dem/system/dem_system.h"
#include "dem/system/interrupt.h"

#include <chrono>
#include <functional>
#include <iosfwd>
#include <string>

namespace beltsim::dem {

class RunControl
{
public:
  // `label` starts every progress line ("rig", "shear", ...); `planned_steps` are those of the
  // whole run, for the ETA (0: the ETA of the current advance); a null stream is silent.
  RunControl(DemSystem& dem, std::ostream* progress, std::string label, long planned_steps = 0,
             double interval_seconds = 10.0);

  void set_stage(std::string stage) { set_stage(std::move(stage), 0); }
  // A stage of known length: the progress line then counts its steps and gives its ETA, for
  // runs whose total is open (a coupling that iterates until it converges).
  void set_stage(std::string stage, long stage_steps);
  void set_planned_steps(long steps) { planned_ = steps; }
  // Appended to every progress line, e.g. the cycle of an oscillation or a servo's stress.
  void set_status(std::function<std::string()> status) { status_ = std::move(status); }
  // Calls `write` after every step at which the steps since `origin_step` are a positive
  // multiple of `every` (0: never).
  void set_checkpoint(long every, long origin_step, std::function<void()> write);

  // Runs `steps` steps; false if Ctrl-C stopped it first.
  bool advance(long steps);
  // Runs to the step nearest to simulated time t [s].
  bool advance_to(double t);
  static bool interrupted() { return InterruptGuard::requested(); }

  double elapsed_seconds() const;
  long steps_done() const { return done_; }

private:
  void report();

  using clock = std::chrono::steady_clock;
  DemSystem& dem_;
  InterruptGuard guard_;
  std::ostream* out_;
  std::string label_, stage_;
  long planned_;
  double interval_;
  std::function<std::string()> status_;
  long checkpoint_every_ = 0, checkpoint_origin_ = 0;
  std::function<void()> checkpoint_;
  long done_ = 0, advance_end_ = 0;
  long stage_steps_ = 0, stage_start_ = 0;
  clock::time_point stage_clock_;
  double particle_steps_ = 0.0;
  clock::time_point start_, last_;
};

} // namespace beltsim::dem
