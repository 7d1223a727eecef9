// The search on a known monotone response θ(μ).
#include "calibration/heap_slope.h"
#include "calibration/repose_calibration.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <numbers>

using namespace beltsim::calibration;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

// A saturating response like that of the angle of repose to rolling friction.
double response(double mu)
{
  return (20.0 + 25.0 * mu / (mu + 0.2)) * deg;
}

} // namespace

TEST(ReposeCalibration, FindsAValueInsideANarrowRange)
{
  int calls = 0;
  const auto result =
      calibrate_repose_angle({32 * deg, 34 * deg}, 0.05, 0.0, 1.0, 8, [&](double mu) {
        ++calls;
        return response(mu);
      });
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_GE(result.best.angle, 32 * deg);
  EXPECT_LE(result.best.angle, 34 * deg);
  EXPECT_NEAR(result.best.angle, response(result.best.value), 1e-15);
  EXPECT_EQ(calls, static_cast<int>(result.trials.size()));
  EXPECT_LE(calls, 8);
}

TEST(ReposeCalibration, SearchesDownwardsWhenTooSteep)
{
  const auto result = calibrate_repose_angle({30 * deg, 31 * deg}, 0.9, 0.0, 1.0, 10, response);
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_LT(result.best.value, 0.9);
}

TEST(ReposeCalibration, ReportsAnUnreachableRange)
{
  // The response saturates below 45°.
  const auto result = calibrate_repose_angle({50 * deg, 52 * deg}, 0.3, 0.0, 1.0, 6, response);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.trials.size(), 2u);
  EXPECT_DOUBLE_EQ(result.best.value, 1.0);
  EXPECT_NE(result.message.find("cannot be reached"), std::string::npos);
}

TEST(ReposeCalibration, StopsAtTheStartWhenAlreadyInRange)
{
  const auto result = calibrate_repose_angle({35 * deg, 37 * deg}, 0.4, 0.0, 1.0, 6, response);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.trials.size(), 1u);
}

// The response, but the slope fit fails (a puddle) below mu_min.
static std::function<double(double)> too_flat_below(double mu_min)
{
  return [mu_min](double mu) {
    if (mu < mu_min)
      throw HeapTooFlat("heap slope: only 2 radial bins on the flank");
    return response(mu);
  };
}

TEST(ReposeCalibration, RecordsATooFlatHeapAsFailedAndGoesOn)
{
  const auto result =
      calibrate_repose_angle({32 * deg, 34 * deg}, 0.02, 0.0, 1.0, 8, too_flat_below(0.1));
  ASSERT_TRUE(result.converged) << result.message;
  ASSERT_GE(result.trials.size(), 2u);
  EXPECT_TRUE(result.trials.front().failed);
  EXPECT_EQ(result.trials.front().angle, 0.0);
  EXPECT_NE(result.trials.front().note.find("radial bins"), std::string::npos);
  EXPECT_FALSE(result.best.failed);
  EXPECT_GE(result.best.angle, 32 * deg);
  EXPECT_LE(result.best.angle, 34 * deg);
}

TEST(ReposeCalibration, AFailedTrialInsideTheBracketBecomesItsLowEnd)
{
  // The fit fails below mu = 0.3 (35 deg there); the search starts too steep and must come down
  // onto the failing region, then back up.
  const auto result =
      calibrate_repose_angle({36 * deg, 37 * deg}, 1.0, 0.0, 1.0, 12, too_flat_below(0.3));
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_GE(result.best.value, 0.3);
  EXPECT_FALSE(result.best.failed);
}
