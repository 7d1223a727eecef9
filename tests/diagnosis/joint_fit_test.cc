// The joint fit of two mechanisms against the exact two-parameter least squares, and the order
// of the rig in which a simulation given a fitted effect applies it.

#include "diagnosis/joint_fit.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::diagnosis {
namespace {

constexpr double f = 2.0; // drive frequency [Hz]
constexpr int bins = 10;

// p' = p (1 + u) (a sensor gain) or p' = p + u (100 + 200 sin(2 pi f t + phase)) Pa (a material
// effect), whose directions overlap (cosine about 0.6).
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

TEST(JointFit, ReachesTheTwoParameterLeastSquaresAndWidensToItsMarginalIntervals)
{
  const SimulationModel model = two_seeds();
  const Linear shape(MechanismKind::rolling_resistance, 0.3), gain(MechanismKind::sensor_gain, 0);
  // The recording: both effects, in the order of the rig (the shape, then the gain).
  const double a = 0.12, b = 0.05;
  const CellEstimate truth = jointly_applied(shape, a, gain, b, model).base();
  Eigen::VectorXd rec(bins);
  for (int k = 0; k < bins; ++k)
    rec[k] = truth.mean[k];
  // Least squares of one parameter given the other, conditional half-width 1 / |d|.
  const ConditionalFit fit = [&](const Mechanism& m, const SimulationModel& given) {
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
  const JointFit joint = fit_jointly(shape, 0.0, gain, model, fit, signature);
  // The gain scales the shape: the pair is not linear, but its least squares is (a, b) exactly.
  EXPECT_NEAR(joint.first.u, a, 1e-3 * shape.step());
  EXPECT_NEAR(joint.second.u, b, 1e-3 * gain.step());
  EXPECT_LT(joint.sweeps, 50);
  // The marginal half-widths of the linearised pair: sqrt of the diagonal of (D'D)^-1.
  Eigen::MatrixXd D(bins, 2);
  D.col(0) = signature(shape, model.followed_by(gain, b));
  D.col(1) = signature(gain, model.with(shape, a));
  const Eigen::Matrix2d cov = (D.transpose() * D).inverse();
  EXPECT_NEAR(std::abs(joint.cosine), std::abs(D.col(0).normalized().dot(D.col(1).normalized())),
              1e-3);
  EXPECT_GT(std::abs(joint.cosine), 0.3); // the two directions overlap
  EXPECT_NEAR(joint.first.high - joint.first.u, std::sqrt(cov(0, 0)), 1e-3 * std::sqrt(cov(0, 0)));
  EXPECT_NEAR(joint.second.u - joint.second.low, std::sqrt(cov(1, 1)), 1e-3 * std::sqrt(cov(1, 1)));
}

TEST(JointFit, AppliesAFittedSensorAfterAndAMaterialBeforeTheMechanismFitted)
{
  const SimulationModel model = two_seeds();
  const Linear shape(MechanismKind::rolling_resistance, 0.3), gain(MechanismKind::sensor_gain, 0);
  // The gain given the shape scales the shape too; the shape given the gain is not scaled.
  const CellEstimate gain_after = model.followed_by(gain, 0.1).cells(&shape, 0.2);
  const CellEstimate gain_before = model.with(gain, 0.1).cells(&shape, 0.2);
  const CellEstimate rig_order = jointly_applied(gain, 0.1, shape, 0.2, model).base();
  const CellEstimate expected = model.with(shape, 0.2).cells(&gain, 0.1);
  double moved = 0.0;
  for (int k = 0; k < bins; ++k) {
    EXPECT_NEAR(gain_after.mean[k], expected.mean[k], 1e-9);
    EXPECT_NEAR(rig_order.mean[k], expected.mean[k], 1e-9);
    moved = std::max(moved, std::abs(gain_before.mean[k] - expected.mean[k]));
  }
  EXPECT_GT(moved, 1.0); // the gain of 0.1 on the shape's 0.2 x (100 +- 200) Pa
  EXPECT_THROW(model.followed_by(gain, 0.1).followed_by(gain, 0.1), std::logic_error);
}

} // namespace
} // namespace beltsim::diagnosis
