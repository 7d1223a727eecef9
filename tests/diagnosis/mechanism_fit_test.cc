// When runs at an estimate are worth making (the refinement of step 6).

#include "diagnosis/mechanism_fit.h"

#include <gtest/gtest.h>

namespace beltsim::diagnosis {
namespace {

// Only its step matters here: a secant through runs at u = 0.2.
class SecantAtTwoTenths : public Mechanism
{
public:
  MechanismKind kind() const override { return MechanismKind::rolling_resistance; }
  std::string parameter() const override { return "material/rolling friction"; }
  std::string unit() const override { return "-"; }
  double reported(double u) const override { return 0.68 + u; }
  double step() const override { return 0.2; }
  double lower() const override { return -0.6; }
  double upper() const override { return 0.6; }
  PadTraces apply(const PadTraces& pads, std::size_t, double) const override { return pads; }
};

MechanismFit fit_at(double u, double se)
{
  MechanismFit f;
  f.u = u;
  f.low = u - 1.96 * se;
  f.high = u + 1.96 * se;
  return f;
}

TEST(WorthRefining, OnlyBeyondATenthOfTheStepAndTheEstimatesOwnStandardError)
{
  const SecantAtTwoTenths m;
  // Precise estimates: the tenth of a step (0.02) decides.
  EXPECT_FALSE(worth_refining(fit_at(0.21, 0.001), m, true));
  EXPECT_TRUE(worth_refining(fit_at(0.23, 0.001), m, true));
  EXPECT_TRUE(worth_refining(fit_at(0.17, 0.001), m, true));
  // Noisy estimates: beyond the tenth of a step, their standard error decides.
  EXPECT_FALSE(worth_refining(fit_at(0.25, 0.1), m, true));
  EXPECT_TRUE(worth_refining(fit_at(0.45, 0.1), m, true));
  // The rolling resistance of the cheap DEM case: 0.021 from the runs, chi^2's standard error
  // 0.01, its three runs' jackknife 0.08 (in quadrature: 0.081).
  MechanismFit rolling = fit_at(0.221, 0.01);
  EXPECT_TRUE(worth_refining(rolling, m, true));
  rolling.signature_sd = 0.08;
  EXPECT_FALSE(worth_refining(rolling, m, true));
  // A first-order operator is biased by u itself; u = 0 is today's model.
  EXPECT_TRUE(worth_refining(fit_at(0.201, 0.1), m, false));
  EXPECT_FALSE(worth_refining(fit_at(0.0, 0.1), m, false));
  EXPECT_FALSE(worth_refining(fit_at(0.0, 0.1), m, true));
}

} // namespace
} // namespace beltsim::diagnosis
