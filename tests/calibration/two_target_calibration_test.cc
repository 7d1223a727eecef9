// The two-target search on known responses: a linear map, whose answer the planes find exactly
// after the design; a mildly nonlinear, saturating map like the measured heaps; an unreachable
// target; and a heap too flat to fit.
#include "calibration/heap_slope.h"
#include "calibration/two_target_calibration.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace beltsim::calibration;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

const FrictionBox box{{0.2, 0.02}, {1.2, 1.0}};

// Angles [deg] linear in particle friction m and rolling friction r.
TwoTargetAngles linear(const FrictionPair& p)
{
  return {(20.0 + 4.0 * p[0] + 15.0 * p[1]) * deg, (18.0 + 12.0 * p[0] + 5.0 * p[1]) * deg};
}

// Saturating in both, with a cross term: like the heaps of docs/calibration.md.
TwoTargetAngles saturating(const FrictionPair& p)
{
  return {(20.0 + 6.0 * p[0] + 18.0 * p[1] / (p[1] + 0.3)) * deg,
          (15.0 + 20.0 * p[0] / (p[0] + 0.5) + 6.0 * p[1] - 2.0 * p[0] * p[1]) * deg};
}

} // namespace

TEST(TwoTargetCalibration, SolvesALinearMapRightAfterTheDesign)
{
  // The answer: 20 + 4 m + 15 r = 32.9 and 18 + 12 m + 5 r = 28.7 at m = 0.6, r = 0.7.
  const TwoTargets targets{32.8 * deg, 33.0 * deg, 28.7 * deg, 0.1 * deg};
  const auto result = calibrate_two_targets(targets, {0.5, 0.3}, box, 8, linear);
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_EQ(result.trials.size(), 4u); // start, two design steps, one step of the planes
  // Within the grid of the proposal (1 % of each range).
  EXPECT_NEAR(result.best.value[0], 0.6, 0.01);
  EXPECT_NEAR(result.best.value[1], 0.7, 0.01);
}

TEST(TwoTargetCalibration, ConvergesOnASaturatingMap)
{
  const TwoTargets targets{32 * deg, 34 * deg, 30 * deg, 1.0 * deg};
  int calls = 0;
  const auto result = calibrate_two_targets(targets, {0.5, 0.3}, box, 10, [&](const auto& p) {
    ++calls;
    return saturating(p);
  });
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_EQ(calls, static_cast<int>(result.trials.size()));
  EXPECT_LE(calls, 7);
  const TwoTargetAngles at_best = saturating(result.best.value);
  EXPECT_GE(at_best.repose, 32 * deg);
  EXPECT_LE(at_best.repose, 34 * deg);
  EXPECT_NEAR(at_best.friction_angle, 30 * deg, 1.0 * deg);
  EXPECT_DOUBLE_EQ(two_target_miss(targets, result.best.angles), 0.0);
}

TEST(TwoTargetCalibration, ReportsTargetsOutOfReachAndTheClosestTrial)
{
  // The internal friction of the saturating map is at most 15 + 20 * 1.2 / 1.7 + 6 - 2.4 = 32.7
  // deg, at the box's corner (1.2, 1.0).
  const TwoTargets targets{32 * deg, 34 * deg, 46 * deg, 1.0 * deg};
  const auto result = calibrate_two_targets(targets, {0.5, 0.68}, box, 12, saturating);
  EXPECT_FALSE(result.converged);
  EXPECT_LT(result.trials.size(), 12u); // it stops when the planes point back to a trial
  EXPECT_NE(result.message.find("cannot both be reached"), std::string::npos) << result.message;
  // The best trial has the least miss of all trials.
  for (const auto& t : result.trials)
    EXPECT_GE(two_target_miss(targets, t.angles), two_target_miss(targets, result.best.angles));
  // Its best trial is the corner, whose 41 deg angle of repose costs less than the internal
  // friction lost anywhere inside the repose band (29.8 deg at best).
  EXPECT_GT(result.best.angles.friction_angle, 32.5 * deg);
}

TEST(TwoTargetCalibration, LeavesAFailedTrialOutOfTheSurface)
{
  const TwoTargets targets{32 * deg, 34 * deg, 30 * deg, 1.0 * deg};
  const auto result = calibrate_two_targets(targets, {0.3, 0.05}, box, 10, [](const auto& p) {
    if (p[1] < 0.1)
      throw HeapTooFlat("heap slope: only 2 radial bins on the flank");
    return saturating(p);
  });
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_TRUE(result.trials.front().failed);
  EXPECT_FALSE(result.best.failed);
}

TEST(TwoTargetCalibration, StopsAtTheStartWhenItMeetsBoth)
{
  const TwoTargetAngles a = linear({0.5, 0.5});
  const TwoTargets targets{a.repose - deg, a.repose + deg, a.friction_angle, deg};
  const auto result = calibrate_two_targets(targets, {0.5, 0.5}, box, 6, linear);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.trials.size(), 1u);
}
