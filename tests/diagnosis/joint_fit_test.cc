// The joint fit of several mechanisms against the exact least squares of their parameters, and
// the order of the rig in which a simulation given fitted effects applies them.

#include "diagnosis/joint_fit.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::diagnosis {
namespace {

constexpr double f = 2.0; // drive frequency [Hz]
constexpr int bins = 10;

// p' = p (1 + u) (a sensor gain) or p' = p + u (100 + 200 sin(2 pi f t + phase)) Pa (a material
// or drive effect), whose directions overlap.
class Linear : public Mechanism
{
public:
  Linear(MechanismKind kind, double phase) : kind_(kind), phase_(phase) {}
  MechanismKind kind() const override { return kind_; }
  std::string parameter() const override { return "x"; }
  std::string unit() const override { return "-"; }
  double reported(double u) const override { return u; }
  double step() const override { return 0.1; }
  double lower() const override { return -1.0; }
  double upper() const override { return 1.0; }
  PadTraces apply(const PadTraces& pads, std::size_t, double u) const override
  {
    PadTraces out = pads;
    for (analysis::Series& s : out)
      for (std::size_t i = 0; i < s.value.size(); ++i)
        s.value[i] =
            kind_ == MechanismKind::sensor_gain
                ? s.value[i] * (1.0 + u)
                : s.value[i] +
                      u * (100.0 +
                           200.0 * std::sin(2.0 * std::numbers::pi * f * s.time[i] + phase_));
    return out;
  }

private:
  MechanismKind kind_;
  double phase_;
};

SimulationModel two_seeds()
{
  std::vector<PadTraces> seeds;
  for (int k = 0; k < 2; ++k) {
    analysis::Series s{"pad", {}, {}};
    for (int i = 0; i < 400; ++i) {
      const double t = i / 100.0;
      s.time.push_back(t);
      s.value.push_back(1000.0 + 200.0 * std::cos(2.0 * std::numbers::pi * f * t) + 5.0 * k);
    }
    seeds.push_back({s});
  }
  return SimulationModel(std::move(seeds), analysis::CycleClock{f, 0.0, 0.0}, bins);
}

// The phase cells of `given` with m at u, less its base.
Eigen::VectorXd change(const Mechanism& m, const SimulationModel& given, double u)
{
  const CellEstimate c = given.cells(&m, u);
  Eigen::VectorXd d(bins);
  for (int b = 0; b < bins; ++b)
    d[b] = c.mean[b] - given.base().mean[b];
  return d;
}

TEST(JointFit, ReachesTheLeastSquaresOfThreeAndWidensToTheirMarginalIntervals)
{
  const SimulationModel model = two_seeds();
  const Linear shape(MechanismKind::rolling_resistance, 0.3),
      drive(MechanismKind::rig_compliance, 1.9), gain(MechanismKind::sensor_gain, 0);
  // The recording: all three, in the order of the rig (the shape, the drive, then the gain).
  const double a = 0.12, b = -0.04, c = 0.05;
  const CellEstimate truth = jointly_applied({{&gain, c}, {&shape, a}, {&drive, b}}, model).base();
  Eigen::VectorXd rec(bins);
  for (int k = 0; k < bins; ++k)
    rec[k] = truth.mean[k];
  // Least squares of one parameter given the others, conditional half-width 1 / |d|.
  const ConditionalFit fit = [&](const Mechanism& m, const SimulationModel& given, bool) {
    Eigen::VectorXd r = rec;
    for (int k = 0; k < bins; ++k)
      r[k] -= given.base().mean[k];
    const Eigen::VectorXd d = change(m, given, 1.0);
    MechanismFit out;
    out.u = d.dot(r) / d.squaredNorm();
    out.low = out.u - 1.0 / d.norm();
    out.high = out.u + 1.0 / d.norm();
    return out;
  };
  const ProjectedSignature signature = [&](const Mechanism& m, const SimulationModel& given) {
    return Eigen::VectorXd(change(m, given, 1.0));
  };
  const JointFit joint =
      fit_jointly({&shape, &gain, &drive}, {0.0, 0.0, 0.0}, model, fit, signature);
  // The gain scales the others: the model is not linear, but its least squares is exact.
  ASSERT_EQ(joint.fits.size(), 3u);
  EXPECT_NEAR(joint.fits[0].u, a, 1e-3 * shape.step());
  EXPECT_NEAR(joint.fits[1].u, c, 1e-3 * gain.step());
  EXPECT_NEAR(joint.fits[2].u, b, 1e-3 * drive.step());
  EXPECT_LT(joint.sweeps, 50);
  // The marginal half-widths of the linearised model: sqrt of the diagonal of (D'D)^-1.
  Eigen::MatrixXd D(bins, 3);
  D.col(0) = signature(shape, model.followed_by(drive, b).followed_by(gain, c));
  D.col(1) = signature(gain, model.with(shape, a).with(drive, b));
  D.col(2) = signature(drive, model.with(shape, a).followed_by(gain, c));
  const Eigen::Matrix3d cov = (D.transpose() * D).inverse();
  for (int i = 0; i < 3; ++i) {
    const double sd = std::sqrt(cov(i, i));
    EXPECT_NEAR(joint.fits[i].high - joint.fits[i].u, sd, 1e-3 * sd) << i;
    EXPECT_NEAR(joint.fits[i].u - joint.fits[i].low, sd, 1e-3 * sd) << i;
    EXPECT_GT(joint.collinearity[i], 0.3) << i; // the directions overlap
  }
  // For two, the collinearity is the |cosine| of the two signatures.
  const JointFit pair = fit_jointly({&shape, &gain}, {0.0, 0.0}, model, fit, signature);
  const Eigen::VectorXd s = signature(shape, model.followed_by(gain, pair.fits[1].u)),
                        g = signature(gain, model.with(shape, pair.fits[0].u));
  EXPECT_NEAR(pair.collinearity[0], std::abs(s.normalized().dot(g.normalized())), 1e-6);
  EXPECT_NEAR(pair.collinearity[1], pair.collinearity[0], 1e-6);
}

TEST(JointFit, AppliesAFittedSensorAfterAndAMaterialBeforeTheMechanismFitted)
{
  const SimulationModel model = two_seeds();
  const Linear shape(MechanismKind::rolling_resistance, 0.3), gain(MechanismKind::sensor_gain, 0);
  // The gain given the shape scales the shape too; the shape given the gain is not scaled.
  const CellEstimate gain_after = model.followed_by(gain, 0.1).cells(&shape, 0.2);
  const CellEstimate gain_before = model.with(gain, 0.1).cells(&shape, 0.2);
  const CellEstimate rig_order = jointly_applied({{&gain, 0.1}, {&shape, 0.2}}, model).base();
  const CellEstimate expected = model.with(shape, 0.2).cells(&gain, 0.1);
  double moved = 0.0;
  for (int k = 0; k < bins; ++k) {
    EXPECT_NEAR(gain_after.mean[k], expected.mean[k], 1e-9);
    EXPECT_NEAR(rig_order.mean[k], expected.mean[k], 1e-9);
    moved = std::max(moved, std::abs(gain_before.mean[k] - expected.mean[k]));
  }
  EXPECT_GT(moved, 1.0); // the gain of 0.1 on the shape's 0.2 x (100 +- 200) Pa
  // Effects after the fitted one act in the order they were added: a second gain scales the
  // first's.
  const CellEstimate twice = model.followed_by(gain, 0.1).followed_by(gain, 0.2).cells(&shape, 0.2);
  const CellEstimate given =
      given_all_but({{&shape, 0.0}, {&gain, 0.1}}, 0, model.followed_by(gain, 0.2))
          .cells(&shape, 0.2);
  for (int k = 0; k < bins; ++k) {
    EXPECT_NEAR(twice.mean[k], expected.mean[k] * 1.2, 1e-9);
    EXPECT_NEAR(given.mean[k], twice.mean[k], 1e-9);
  }
}

} // namespace
} // namespace beltsim::diagnosis
