#pragma once
// One progress line on stderr every few seconds of wall-clock time: stage, simulated time,
// steps, particle-steps per second and the ETA of the whole run.

#include <chrono>
#include <iosfwd>
#include <string>

namespace beltsim::rig {

class Progress
{
public:
  // `total_steps`: of the whole run, for the ETA; null stream: silent.
  Progress(std::ostream* out, long total_steps, double interval_seconds = 10.0);

  void set_stage(const std::string& stage) { stage_ = stage; }
  // After each step.
  void step(double simulated_time, std::size_t particles);
  double elapsed_seconds() const;

private:
  using clock = std::chrono::steady_clock;
  std::ostream* out_;
  long total_, done_ = 0;
  double interval_;
  double particle_steps_ = 0.0;
  std::string stage_;
  clock::time_point start_, last_;
};

} // namespace beltsim::rig
