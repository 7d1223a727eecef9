#include "calibration/two_target_calibration.h"

#include "calibration/search_trial.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace beltsim::calibration {
namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

// The design's step in each parameter, as a fraction of its range: large enough that the angles
// move by more than their +-1 deg noise (measured: 0.3 in rolling friction moves the heap 2-5 deg).
constexpr double design_step = 0.25;
// A proposal closer than this to a measured trial (in every parameter, as a fraction of its
// range) would measure the same angles again within the noise.
constexpr double resolution = 0.02;
// A trial's weight in the plane fit is 1 / (1 + (d / weight_radius)^2), d its distance from the
// best trial in fractions of the ranges: the plane is the local slope where the search is.
constexpr double weight_radius = 0.25;
// The proposal is the best node of a grid over the box, grid_cells per parameter: 1 % of the
// range, below the resolution.
constexpr int grid_cells = 100;
// Inside both bands the miss is zero; this small pull towards the bands' centres picks one
// point there.
constexpr double centre_pull = 1e-3;

double outside(double x, double lo, double hi)
{
  return x < lo ? lo - x : x > hi ? x - hi : 0.0;
}

// The miss plus the pull towards the centres [deg^2].
double proposal_cost(const TwoTargets& t, const TwoTargetAngles& a)
{
  const double dr = (a.repose - 0.5 * (t.repose_min + t.repose_max)) * degrees_per_radian;
  const double df = (a.friction_angle - t.friction_angle) * degrees_per_radian;
  return two_target_miss(t, a) + centre_pull * (dr * dr + df * df);
}

// Parameters scaled to [0, 1] over the box.
FrictionPair to_unit(const FrictionBox& box, const FrictionPair& p)
{
  return {(p[0] - box.lower[0]) / (box.upper[0] - box.lower[0]),
          (p[1] - box.lower[1]) / (box.upper[1] - box.lower[1])};
}

FrictionPair from_unit(const FrictionBox& box, const FrictionPair& u)
{
  return {box.lower[0] + u[0] * (box.upper[0] - box.lower[0]),
          box.lower[1] + u[1] * (box.upper[1] - box.lower[1])};
}

double unit_distance(const FrictionBox& box, const FrictionPair& a, const FrictionPair& b)
{
  const FrictionPair ua = to_unit(box, a), ub = to_unit(box, b);
  return std::hypot(ua[0] - ub[0], ua[1] - ub[1]);
}

// Both angles as planes in the unit parameters: angle = c[0] + c[1] u + c[2] v.
struct ResponseSurface
{
  std::array<double, 3> repose, friction_angle;

  TwoTargetAngles at(const FrictionPair& u) const
  {
    return {repose[0] + repose[1] * u[0] + repose[2] * u[1],
            friction_angle[0] + friction_angle[1] * u[0] + friction_angle[2] * u[1]};
  }
};

// Solves the 3x3 system a x = b by Cramer's rule; nothing if a is singular.
std::optional<std::array<double, 3>> solve3(const std::array<std::array<double, 3>, 3>& a,
                                            const std::array<double, 3>& b)
{
  const auto det = [](const std::array<std::array<double, 3>, 3>& m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  // The entries are sums of weights (at most one each) times unit coordinates: a determinant
  // this small means the trials lie on a line.
  if (std::abs(d) < 1e-9)
    return std::nullopt;
  std::array<double, 3> x{};
  for (int k = 0; k < 3; ++k) {
    auto m = a;
    for (int i = 0; i < 3; ++i)
      m[i][k] = b[i];
    x[k] = det(m) / d;
  }
  return x;
}

// Weighted least-squares planes through the measured trials.
std::optional<ResponseSurface> fit_surface(const std::vector<TwoTargetTrial>& trials,
                                           const FrictionBox& box, const FrictionPair& best)
{
  std::array<std::array<double, 3>, 3> normal{};
  std::array<double, 3> rhs_repose{}, rhs_friction{};
  for (const auto& t : trials) {
    if (t.failed)
      continue;
    const double d = unit_distance(box, t.value, best) / weight_radius;
    const double w = 1.0 / (1.0 + d * d);
    const FrictionPair u = to_unit(box, t.value);
    const std::array<double, 3> row{1.0, u[0], u[1]};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        normal[i][j] += w * row[i] * row[j];
      rhs_repose[i] += w * row[i] * t.angles.repose;
      rhs_friction[i] += w * row[i] * t.angles.friction_angle;
    }
  }
  const auto repose = solve3(normal, rhs_repose);
  const auto friction = solve3(normal, rhs_friction);
  if (!repose || !friction)
    return std::nullopt;
  return ResponseSurface{*repose, *friction};
}

// The node of a grid over the unit box where the surface comes closest to the targets.
FrictionPair closest_point(const ResponseSurface& surface, const TwoTargets& targets)
{
  FrictionPair best{};
  double cost = INFINITY;
  for (int i = 0; i <= grid_cells; ++i)
    for (int j = 0; j <= grid_cells; ++j) {
      const FrictionPair u{static_cast<double>(i) / grid_cells,
                           static_cast<double>(j) / grid_cells};
      const double c = proposal_cost(targets, surface.at(u));
      if (c < cost) {
        cost = c;
        best = u;
      }
    }
  return best;
}

std::string describe(const FrictionPair& p)
{
  std::ostringstream s;
  s << "(particle friction " << p[0] << ", rolling friction " << p[1] << ")";
  return s.str();
}

std::string describe(const TwoTargetAngles& a)
{
  std::ostringstream s;
  s << "angle of repose " << a.repose * degrees_per_radian << " deg, internal friction "
    << a.friction_angle * degrees_per_radian << " deg";
  return s.str();
}

} // namespace

double two_target_miss(const TwoTargets& t, const TwoTargetAngles& a)
{
  const double mr = outside(a.repose, t.repose_min, t.repose_max) * degrees_per_radian;
  const double mf = outside(a.friction_angle, t.friction_angle - t.friction_tolerance,
                            t.friction_angle + t.friction_tolerance) *
                    degrees_per_radian;
  return mr * mr + mf * mf;
}

TwoTargetResult
calibrate_two_targets(const TwoTargets& targets, const FrictionPair& start, const FrictionBox& box,
                      int max_trials,
                      const std::function<TwoTargetAngles(const FrictionPair&)>& measure)
{
  for (int k = 0; k < 2; ++k)
    if (!(box.lower[k] < box.upper[k]) || start[k] < box.lower[k] || start[k] > box.upper[k])
      throw std::invalid_argument("two-target calibration: need lower < upper and the start in "
                                  "between for both parameters");
  if (max_trials < 1)
    throw std::invalid_argument("two-target calibration: need at least one trial");

  TwoTargetResult result{false, {start, {0.0, 0.0}, false, ""}, {}, ""};
  const auto miss = [&](const TwoTargetTrial& t) { return two_target_miss(targets, t.angles); };
  const auto run = [&](const FrictionPair& value) {
    const TwoTargetTrial trial =
        measured_or_failed(TwoTargetTrial{value, {0.0, 0.0}, false, ""},
                           [&](TwoTargetTrial& t) { t.angles = measure(value); });
    record_trial(result.trials, result.best, trial, miss);
    return !trial.failed && miss(trial) == 0.0;
  };
  const auto finish = [&](bool converged, std::string message) {
    result.converged = converged;
    result.message = std::move(message);
    return result;
  };
  const auto budget_left = [&] { return static_cast<int>(result.trials.size()) < max_trials; };

  if (run(start))
    return finish(true, "the start values already meet both targets");
  // The design: one step in parameter k from `from`, towards more friction while the internal
  // friction is too low (both angles grow with either friction near the paper's materials), unless
  // that leaves the box.
  const TwoTargetTrial first = result.trials.front();
  const double direction =
      first.failed || first.angles.friction_angle < targets.friction_angle ? 1.0 : -1.0;
  const auto design_point = [&](FrictionPair from, int k) {
    const double step = design_step * (box.upper[k] - box.lower[k]);
    from[k] += direction * step;
    if (from[k] < box.lower[k] || from[k] > box.upper[k])
      from[k] -= 2 * direction * step;
    return from;
  };
  for (int k = 0; k < 2 && budget_left(); ++k)
    if (run(design_point(start, k)))
      return finish(true, "converged");

  while (budget_left()) {
    const auto surface = fit_surface(result.trials, box, result.best.value);
    // Without a surface (failed trials left fewer than three measured ones off one line), step
    // on from the best measured trial, in the two parameters in turn.
    const FrictionPair next =
        surface ? from_unit(box, closest_point(*surface, targets))
                : design_point(result.best.value, static_cast<int>(result.trials.size() % 2));
    const FrictionPair unit = to_unit(box, next);
    const auto repeat =
        std::find_if(result.trials.begin(), result.trials.end(), [&](const auto& t) {
          const FrictionPair ut = to_unit(box, t.value);
          return std::max(std::abs(ut[0] - unit[0]), std::abs(ut[1] - unit[1])) < resolution;
        });
    if (repeat != result.trials.end()) {
      const auto number = (repeat - result.trials.begin()) + 1;
      std::ostringstream m;
      if (!surface)
        m << "the response surface cannot be fitted: fewer than three measured trials off one "
             "line, and the next design step repeats trial "
          << number;
      else if (const TwoTargetAngles predicted = surface->at(unit);
               two_target_miss(targets, predicted) > 0.0)
        m << "the targets cannot both be reached inside the bounds: the response surface comes "
             "closest at "
          << describe(next) << " with " << describe(predicted) << ", where trial " << number
          << " measured " << (repeat->failed ? "a heap too flat to fit" : describe(repeat->angles));
      else
        m << "the response surface points back to trial " << number
          << ", which missed: the target bands are narrower than the trials' noise";
      return finish(false, m.str());
    }
    if (run(next))
      return finish(true, "converged");
  }
  return finish(false, "no trial inside both target bands after " + std::to_string(max_trials) +
                           " trials");
}

} // namespace beltsim::calibration
