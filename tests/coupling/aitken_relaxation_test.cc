#include "coupling/aitken_relaxation.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::coupling {

// For a linear map g(x) = c x + d, Aitken's second factor is the exact secant, so the third
// iterate is the fixed point d / (1 - c) to round-off, from any first factor.
TEST(AitkenRelaxation, SolvesALinearFixedPointInTwoSteps)
{
  const double c = -0.8, d = 3.0, fixed = d / (1 - c);
  for (double first : {0.1, 0.5, 1.0}) {
    AitkenRelaxation aitken(first, 0.01, 10.0);
    std::vector<double> x{0.0};
    for (int k = 0; k < 2; ++k)
      x = aitken.step(x, {c * x[0] + d - x[0]});
    EXPECT_NEAR(x[0], fixed, 1e-12) << first;
    EXPECT_NEAR(aitken.factor(), 1.0 / (1.0 - c), 1e-12);
  }
}

// The factor is clamped, so a noisy residual cannot throw the iterate far.
TEST(AitkenRelaxation, ClampsItsFactor)
{
  AitkenRelaxation aitken(0.5, 0.05, 1.0);
  std::vector<double> x{0.0, 0.0};
  x = aitken.step(x, {1.0, 0.0});
  x = aitken.step(x, {1.0 - 1e-9, 0.0}); // nearly the same residual: secant factor huge
  EXPECT_DOUBLE_EQ(aitken.factor(), 1.0);
  x = aitken.step(x, {2.0, 0.0}); // growing: the secant factor turns negative
  EXPECT_DOUBLE_EQ(aitken.factor(), 0.05);
  EXPECT_THROW(aitken.step({1.0}, {1.0, 2.0}), std::invalid_argument);
}

} // namespace beltsim::coupling
