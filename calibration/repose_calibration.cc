#include "calibration/repose_calibration.h"

#include "calibration/search_trial.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace beltsim::calibration {

ReposeCalibrationResult calibrate_repose_angle(const ReposeTarget& target, double start,
                                               double lower, double upper, int max_trials,
                                               const std::function<double(double)>& measure)
{
  if (!(lower < upper) || start < lower || start > upper || max_trials < 1)
    throw std::invalid_argument("repose calibration: need lower < upper, start in between and "
                                "at least one trial");
  ReposeCalibrationResult result{false, {start, 0.0}, {}, ""};
  const double aim = 0.5 * (target.angle_min + target.angle_max);
  const auto miss = [&](const ReposeTrial& t) {
    return t.angle < target.angle_min   ? target.angle_min - t.angle
           : t.angle > target.angle_max ? t.angle - target.angle_max
                                        : 0.0;
  };
  const auto run = [&](double value) {
    const ReposeTrial trial = measured_or_failed(ReposeTrial{value, 0.0},
                                                 [&](ReposeTrial& t) { t.angle = measure(value); });
    record_trial(result.trials, result.best, trial, miss);
    return trial;
  };

  const auto finish = [&](bool converged, std::string message) {
    result.converged = converged;
    result.message = std::move(message);
    return result;
  };

  const ReposeTrial first = run(start);
  if (miss(first) == 0.0)
    return finish(true, "the start value already lies in the range");
  // Bracket [low, high] with angle(low) < aim < angle(high).
  ReposeTrial low = first, high = first;
  const bool too_flat = first.angle < aim;
  if (static_cast<int>(result.trials.size()) < max_trials) {
    const ReposeTrial end = run(too_flat ? upper : lower);
    if (miss(end) == 0.0)
      return finish(true, "converged");
    if (too_flat ? end.angle < aim : end.angle > aim) {
      std::ostringstream m;
      m << "the target range cannot be reached inside [" << lower << ", " << upper
        << "]: the bound gives "
        << (end.failed ? "a heap too flat to fit"
                       : std::to_string(end.angle * 180 / std::numbers::pi) + " deg");
      return finish(false, m.str());
    }
    (too_flat ? high : low) = end;
  }
  // Illinois: halve the weight of an end that stays put twice, so the
  // bracket shrinks from both sides despite the angle's curvature.
  double weight_low = 1.0, weight_high = 1.0;
  int stuck = 0; // +1 low stayed, -1 high stayed
  while (static_cast<int>(result.trials.size()) < max_trials) {
    const double fl = (low.angle - aim) * weight_low, fh = (high.angle - aim) * weight_high;
    double value = low.value - fl * (high.value - low.value) / (fh - fl);
    // Stay well inside the bracket: DEM angles are noisy.
    const double a = std::min(low.value, high.value), b = std::max(low.value, high.value);
    value = std::clamp(value, a + 0.1 * (b - a), b - 0.1 * (b - a));
    const ReposeTrial trial = run(value);
    if (miss(trial) == 0.0)
      return finish(true, "converged");
    if (trial.angle < aim) {
      low = trial;
      weight_low = 1.0;
      weight_high = stuck == -1 ? 0.5 * weight_high : 1.0;
      stuck = -1;
    } else {
      high = trial;
      weight_high = 1.0;
      weight_low = stuck == 1 ? 0.5 * weight_low : 1.0;
      stuck = 1;
    }
  }
  return finish(false, "no trial inside the range after " + std::to_string(max_trials) + " trials");
}

} // namespace beltsim::calibration
