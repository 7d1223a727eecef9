// The operator mechanisms against their formulas, on traces where the answer is exact.

#include "diagnosis/dem_mechanism.h"
#include "diagnosis/trace_mechanisms.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::diagnosis {
namespace {

const analysis::CycleClock clock{2.5, 0.0, 0.0};

// One pad, p = 1000 + 400 sin(2 pi phase) [Pa], 1 ms samples over four cycles.
PadTraces sine()
{
  analysis::Series s{"left bottom", {}, {}};
  for (int i = 0; i < 1600; ++i) {
    const double t = (i + 0.5) * 0.001; // off the bin edges
    s.time.push_back(t);
    s.value.push_back(1000.0 + 400.0 * std::sin(2.0 * std::numbers::pi * clock.phase(t)));
  }
  return {s};
}

std::unique_ptr<Mechanism> make(MechanismKind kind)
{
  return make_trace_mechanism(kind, trace_context({sine()}, clock, 0.012));
}

TEST(TraceContext, HoldsTheMeanAndPeakOfTheTraces)
{
  const TraceContext c = trace_context({sine()}, clock, 0.012);
  EXPECT_NEAR(c.reference_pressure, 1000.0, 1e-6);
  EXPECT_NEAR(c.peak_pressure, 1400.0, 1.0); // the highest 50-bin mean lies just below it
}

TEST(TraceMechanisms, AreTodaysModelAtZero)
{
  const PadTraces p = sine();
  for (MechanismKind k : {MechanismKind::rig_compliance, MechanismKind::sensor_gain,
                          MechanismKind::sensor_nonlinearity, MechanismKind::sensor_hysteresis,
                          MechanismKind::sensor_creep, MechanismKind::sensor_saturation,
                          MechanismKind::sensor_noise}) {
    const PadTraces q = make(k)->apply(p, 0, 0.0);
    for (std::size_t i = 0; i < p[0].value.size(); ++i)
      ASSERT_NEAR(q[0].value[i], p[0].value[i], 1e-9) << mechanism_name(k);
  }
}

TEST(TraceMechanisms, FollowTheirFormulas)
{
  const PadTraces p = sine();
  const double v = p[0].value[100], t = p[0].time[100]; // phase 0.25: the top
  EXPECT_NEAR(make(MechanismKind::sensor_gain)->apply(p, 0, 0.1)[0].value[100], 1.1 * v, 1e-9);
  EXPECT_NEAR(make(MechanismKind::sensor_nonlinearity)->apply(p, 0, 0.2)[0].value[100],
              1000.0 * std::pow(v / 1000.0, 1.2), 1e-9);
  EXPECT_NEAR(make(MechanismKind::sensor_creep)->apply(p, 0, 0.05)[0].value[100],
              v * (1.0 + 0.05 * std::log10(1.0 + t - p[0].time.front())), 1e-9);
  EXPECT_NEAR(make(MechanismKind::sensor_noise)->apply(p, 0, 200.0)[0].value[100],
              (v + 200.0) * std::exp(-200.0 / v), 1e-9);
  // Saturation at 10 % below the peak clips the top, not the bottom.
  const auto sat = make(MechanismKind::sensor_saturation);
  const double cap = sat->reported(0.1);
  EXPECT_NEAR(sat->apply(p, 0, 0.1)[0].value[100], cap, 1e-9);
  EXPECT_NEAR(sat->apply(p, 0, 0.1)[0].value[300], p[0].value[300], 1e-9);
  // Hysteresis, a closed loop: on the sine the share s of the falling branch (phase 0.25 to
  // 0.75) is (1 - sin 2 pi phase) / 2, so the over-read 4 u s (1 - s) = u cos^2(2 pi phase):
  // u at mid-unloading (phase 0.5), u / 2 at phase 0.375 and 0.625, nothing at the turning
  // points and while loading (phase 0).  The shape comes from 50-bin means, whose amplitude is
  // 0.07 % below the sine's: the share is off by 3e-4 at most, the over-read by 0.05 Pa.
  const auto hys = make(MechanismKind::sensor_hysteresis);
  const PadTraces h = hys->apply(p, 0, 0.05);
  for (int i : {150, 200, 250, 375, 1, 100, 300, 700}) {
    const double phase = clock.phase(p[0].time[i]), c = std::cos(2.0 * std::numbers::pi * phase);
    const double unloading = phase > 0.25 && phase < 0.75 ? 0.05 * c * c : 0.0;
    EXPECT_NEAR(h[0].value[i], p[0].value[i] * (1.0 + unloading), 0.1) << "phase " << phase;
  }
  // Closed: no jump where the load turns.
  EXPECT_NEAR(h[0].value[101] - h[0].value[99], p[0].value[101] - p[0].value[99], 0.1);
  // Under-travel of 20 %: the swing about the mean shrinks by 20 % (the 50-bin trace is
  // interpolated, 0.1 % off the sine).
  const auto rig = make(MechanismKind::rig_compliance);
  EXPECT_NEAR(rig->apply(p, 0, 0.2)[0].value[100], 1000.0 + 0.8 * 400.0, 0.5);
  EXPECT_NEAR(rig->reported(0.2), 0.8 * 0.012, 1e-15);
}

TEST(DemMechanism, IsLinearBetweenTheBaseAndThePerturbedRuns)
{
  PadTraces base = sine(), perturbed = sine();
  for (double& x : perturbed[0].value)
    x += 50.0;
  const DemMechanism m(dem_perturbation(MechanismKind::rolling_resistance), 0.3, {base},
                       {perturbed});
  EXPECT_EQ(m.parameter(), "material/rolling friction");
  // u = 0.05 is half the step of 0.1: half the perturbed runs' change.
  EXPECT_NEAR(m.apply(base, 0, 0.05)[0].value[10], base[0].value[10] + 25.0, 1e-9);
  EXPECT_NEAR(m.reported(0.05), 0.35, 1e-15);
  EXPECT_NEAR(m.lower(), -0.3, 1e-15);
}

// Perturbed runs of the first two of three seeds (diagnosis/signature seeds): each of those
// seeds takes its own difference, the third the mean of the two, so that the mean over seeds
// moves by the mean difference.
TEST(DemMechanism, GivesASeedWithoutAPerturbedRunTheMeanDifference)
{
  const PadTraces base = sine();
  PadTraces up_40 = base, up_60 = base;
  for (std::size_t i = 0; i < base[0].value.size(); ++i) {
    up_40[0].value[i] += 40.0;
    up_60[0].value[i] += 60.0;
  }
  const DemMechanism m(dem_perturbation(MechanismKind::end_wall_friction), 0.3, {base, base, base},
                       {up_40, up_60});
  EXPECT_NEAR(m.apply(base, 0, 0.1)[0].value[7], base[0].value[7] + 40.0, 1e-9);
  EXPECT_NEAR(m.apply(base, 1, 0.1)[0].value[7], base[0].value[7] + 60.0, 1e-9);
  EXPECT_NEAR(m.apply(base, 2, 0.1)[0].value[7], base[0].value[7] + 50.0, 1e-9);
  EXPECT_THROW(m.apply(base, 3, 0.1), std::out_of_range);
  EXPECT_THROW(
      DemMechanism(dem_perturbation(MechanismKind::end_wall_friction), 0.3, {base}, {up_40, up_60}),
      std::invalid_argument);
  EXPECT_THROW(DemMechanism(dem_perturbation(MechanismKind::end_wall_friction), 0.3, {base}, {}),
               std::invalid_argument);
}

TEST(MechanismNames, AreTheFixedOnesAndUnknownNamesAreRefused)
{
  EXPECT_EQ(mechanism_kind("sensor_creep"), MechanismKind::sensor_creep);
  EXPECT_EQ(mechanism_name(MechanismKind::size_spread), "size_spread");
  EXPECT_THROW(mechanism_kind("gain"), std::invalid_argument);
  EXPECT_TRUE(needs_simulation(MechanismKind::cohesion));
  EXPECT_FALSE(needs_simulation(MechanismKind::rig_compliance));
}

} // namespace
} // namespace beltsim::diagnosis
