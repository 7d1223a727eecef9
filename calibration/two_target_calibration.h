#pragma once
// Adjusts two DEM parameters at once (particle friction and rolling friction) until both the
// angle of repose and the internal friction angle fall inside their target bands.
//
// Method: a small design and a planar response surface, refitted after every trial.  The start
// and one step in each parameter give three trials, enough for a plane per response; each
// further trial is the point of the parameter box where the planes come closest to both
// targets.  A secant or Broyden step through the last two or three trials would follow the
// +-1 deg packing noise of single DEM tests; a least-squares plane over all trials (weighted
// towards the best one, so that curvature does not bias the step) averages it, and its points
// are the trade-off curve between the two angles when the targets cannot both be reached.

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace beltsim::calibration {

/// The two adjusted parameters: [0] particle (sliding) friction, [1] rolling friction [-].
using FrictionPair = std::array<double, 2>;

struct TwoTargets
{
  double repose_min;         ///< [rad]
  double repose_max;         ///< [rad]
  double friction_angle;     ///< internal friction angle [rad]
  double friction_tolerance; ///< half width of its band [rad]
};

struct FrictionBox
{
  FrictionPair lower;
  FrictionPair upper;
};

/// What one trial measures.
struct TwoTargetAngles
{
  double repose;         ///< angle of repose [rad]
  double friction_angle; ///< internal friction angle [rad]
};

struct TwoTargetTrial
{
  FrictionPair value;
  TwoTargetAngles angles{0.0, 0.0}; ///< 0 for a failed trial
  bool failed = false;              ///< the heap could not be fitted (too flat)
  std::string note;                 ///< why it failed
};

struct TwoTargetResult
{
  bool converged;
  TwoTargetTrial best; ///< inside both bands, or the one with the least miss
  std::vector<TwoTargetTrial> trials;
  std::string message;
};

/// The miss of `angles` [deg^2]: the squared distances outside each band, in degrees, summed.
/// Zero inside both bands.  It ranks the trials, so it decides the best one.
double two_target_miss(const TwoTargets& targets, const TwoTargetAngles& angles);

/// `measure(value)` runs one trial.  If it throws HeapTooFlat, the trial is recorded as failed
/// and left out of the response surface.  The search starts at `start`, stays inside `box` and
/// stops at the first trial inside both bands, after `max_trials` trials, or when the response
/// surface points back to a measured trial (the targets are then out of reach, or finer than
/// the noise).
TwoTargetResult
calibrate_two_targets(const TwoTargets& targets, const FrictionPair& start, const FrictionBox& box,
                      int max_trials,
                      const std::function<TwoTargetAngles(const FrictionPair&)>& measure);

} // namespace beltsim::calibration
