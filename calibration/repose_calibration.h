#pragma once
// Adjusts one DEM parameter (rolling or particle friction) until the simulated
// angle of repose falls inside a target range, by regula falsi (Illinois
// variant) on a bracket: the angle grows monotonically with either friction.

#include <functional>
#include <string>
#include <vector>

namespace beltsim::calibration {

struct ReposeTarget
{
  double angle_min; ///< [rad]
  double angle_max; ///< [rad]
};

struct ReposeTrial
{
  double value;        ///< the parameter tried
  double angle;        ///< angle of repose reached [rad]; 0 for a failed trial
  bool failed = false; ///< the heap could not be fitted (too flat); counts as below the range
  std::string note;    ///< why it failed
};

struct ReposeCalibrationResult
{
  bool converged;
  ReposeTrial best; ///< the trial inside the range, or the one closest to it
  std::vector<ReposeTrial> trials;
  std::string message;
};

/// `measure(value)` runs one angle-of-repose test and returns the angle [rad].  If it throws
/// HeapTooFlat, the trial is recorded as failed with angle 0 (flatter than any fit reads) and
/// the search goes on.
/// The search starts at `start`, stays inside [lower, upper] and stops after
/// `max_trials` tests.
ReposeCalibrationResult calibrate_repose_angle(const ReposeTarget& target, double start,
                                               double lower, double upper, int max_trials,
                                               const std::function<double(double)>& measure);

} // namespace beltsim::calibration
