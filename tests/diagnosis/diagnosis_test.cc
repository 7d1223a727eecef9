// The statistical core on synthetic traces whose truth is known (issue 14, "Proof on concealed
// effects"): every operator mechanism concealed at a 12.5 % rise of the global RMSE is named
// top-1 with a CI covering the truth; a null control reports `none` in at least 19 of 20 noise
// draws; an effect at half its detection limit is `none`; an effect outside the library is
// `unexplained`; two confounded mechanisms are `not_separable`; of two or three effects at
// once, each is found besides those before it and all are fitted jointly.

#include "diagnosis/dem_mechanism.h"
#include "diagnosis/diagnosis.h"
#include "diagnosis/distributions.h"
#include "diagnosis/trace_mechanisms.h"
#include "tests/diagnosis/synthetic_rig.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <numbers>

namespace beltsim::diagnosis {
namespace {

using testing::SyntheticRig;

constexpr int seeds = 6;                 // the default of diagnosis/seeds
constexpr double concealed_rise = 0.125; // of the global RMSE, the middle of issue 14's 10-15 %

const std::vector<MechanismKind> trace_kinds = {
    MechanismKind::rig_compliance,      MechanismKind::sensor_gain,
    MechanismKind::sensor_nonlinearity, MechanismKind::sensor_hysteresis,
    MechanismKind::sensor_creep,        MechanismKind::sensor_saturation,
    MechanismKind::sensor_noise};

struct Case
{
  SyntheticRig rig;
  std::vector<PadTraces> sim;
  std::vector<std::unique_ptr<Mechanism>> library;

  explicit Case(std::uint64_t seed, const std::function<void(SyntheticRig&)>& set_up = {})
  {
    if (set_up)
      set_up(rig);
    std::mt19937_64 rng(seed);
    sim = rig.simulation(rng, seeds);
    const TraceContext context = trace_context(sim, rig.simulation_clock(), rig.stroke);
    for (MechanismKind k : trace_kinds)
      library.push_back(make_trace_mechanism(k, context));
  }

  // A perturbed run of every seed (the same packings, common random numbers): the seed's
  // traces through `change(traces, clock)`.
  template <class Change>
  std::vector<PadTraces> runs(Change change) const
  {
    std::vector<PadTraces> out;
    for (const PadTraces& seed : sim)
      out.push_back(change(seed, rig.simulation_clock()));
    return out;
  }

  Diagnosis run(const PadTraces& recording, const std::vector<const Mechanism*>& extra = {}) const
  {
    DiagnosisInput in{rig.pads, recording, sim, rig.simulation_clock(), {}, {}};
    for (const auto& m : library)
      in.mechanisms.push_back(m.get());
    in.mechanisms.insert(in.mechanisms.end(), extra.begin(), extra.end());
    return diagnose(in, DiagnosisSettings{});
  }
};

// The generating operator, set up on the noiseless recording, as `beltsim synth` does.
std::unique_ptr<Mechanism> generator(const SyntheticRig& rig, MechanismKind kind)
{
  const PadTraces clean = rig.clean_recording();
  return make_trace_mechanism(kind, trace_context({clean}, rig.recording_clock(), rig.stroke));
}

// The size u > 0 at which the mechanism raises the recording's RMSE against the truth by
// `rise`, for the noise of `noise_seed`.
double concealed_size(const SyntheticRig& rig, const Mechanism& m, std::uint64_t noise_seed,
                      double rise)
{
  const auto rmse = [&](double u) {
    std::mt19937_64 rng(noise_seed);
    return rig.rmse(rig.recording(rng, [&](PadTraces p) { return m.apply(p, 0, u); }));
  };
  const double r0 = rmse(0.0);
  double lo = 0.0, hi = m.upper();
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (rmse(mid) / r0 - 1.0 < rise ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PadTraces recording_with(const SyntheticRig& rig, const Mechanism* m, double u,
                         std::uint64_t noise_seed)
{
  std::mt19937_64 rng(noise_seed);
  if (!m)
    return rig.recording(rng, {});
  return rig.recording(rng, [&](PadTraces p) { return m->apply(p, 0, u); });
}

std::pair<double, double> mean_and_sd(const std::vector<double>& x)
{
  double mean = 0.0, sq = 0.0;
  for (double v : x)
    mean += v / x.size();
  for (double v : x)
    sq += (v - mean) * (v - mean) / (x.size() - 1);
  return {mean, std::sqrt(sq)};
}

class Concealed : public ::testing::TestWithParam<MechanismKind>
{
};

TEST_P(Concealed, IsNamedTopOneWithACiCoveringTheTruth)
{
  const Case c(101);
  const std::unique_ptr<Mechanism> gen = generator(c.rig, GetParam());
  const std::uint64_t noise = 202;
  const double u = concealed_size(c.rig, *gen, noise, concealed_rise);
  const PadTraces rec = recording_with(c.rig, gen.get(), u, noise);
  // The concealment: the RMSE rises by 12.5 %, no more.
  const double rise = c.rig.rmse(rec) / c.rig.rmse(recording_with(c.rig, nullptr, 0, noise)) - 1;
  EXPECT_NEAR(rise, concealed_rise, 1e-3);

  const Diagnosis d = c.run(rec);
  const double truth = gen->reported(u);
  SCOPED_TRACE(d.sentence);
  EXPECT_TRUE(d.mismatch);
  ASSERT_FALSE(d.ranking.empty());
  EXPECT_EQ(d.ranking.front().mechanism, gen->name());
  EXPECT_EQ(d.mechanism, gen->name());
  EXPECT_LE(d.ci_low, truth);
  EXPECT_GE(d.ci_high, truth);
  // The fit is validated on data it did not see.
  EXPECT_LT(d.heldout_rmse_after, d.heldout_rmse_before);
  // One effect, one name: nothing else is significant besides it.
  EXPECT_TRUE(d.besides.empty()) << d.besides.front().mechanism;
}

INSTANTIATE_TEST_SUITE_P(TraceMechanisms, Concealed, ::testing::ValuesIn(trace_kinds),
                         [](const auto& info) { return std::string(mechanism_name(info.param)); });

// What rolling resistance +0.1 does to the cycle in the DEM tests below: a second harmonic of
// 30 Pa, times w.
PadTraces with_shape_change(PadTraces traces, const analysis::CycleClock& clock, double w)
{
  for (std::size_t p = 0; p < traces.size(); ++p)
    for (std::size_t i = 0; i < traces[p].time.size(); ++i)
      traces[p].value[i] += w * 30.0 *
                            std::sin(4.0 * std::numbers::pi * clock.phase(traces[p].time[i]) +
                                     static_cast<double>(p));
  return traces;
}

// The recording of noise seed 1010 with the shape change at w steps, in the rig's own clock.
PadTraces shape_changed_recording(const SyntheticRig& rig, double w)
{
  std::mt19937_64 rng(1010);
  return rig.recording(
      rng, [&](PadTraces p) { return with_shape_change(std::move(p), rig.recording_clock(), w); });
}

// The steps w at which the shape change raises the recording's RMSE by 12.5 %.
double concealed_steps(const SyntheticRig& rig)
{
  const double r0 = rig.rmse(shape_changed_recording(rig, 0.0));
  double lo = 0.0, hi = 3.0;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (rig.rmse(shape_changed_recording(rig, mid)) / r0 - 1.0 < concealed_rise ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A DEM mechanism: its perturbed runs are the base runs' packings and noise (kept packings,
// common random numbers) with the shape change.  Concealed at a 12.5 % rise of the RMSE, it is
// named with a CI covering the truth.
TEST(ConcealedDemMechanism, IsNamedTopOneWithACiCoveringTheTruth)
{
  const Case c(909);
  const DemMechanism rolling(dem_perturbation(MechanismKind::rolling_resistance), 0.3, c.sim,
                             c.runs([](const PadTraces& seed, const auto& clock) {
                               return with_shape_change(seed, clock, 1.0);
                             }));
  const double w = concealed_steps(c.rig), truth = 0.3 + w * 0.1;
  const Diagnosis d = c.run(shape_changed_recording(c.rig, w), {&rolling});
  SCOPED_TRACE(d.sentence);
  ASSERT_FALSE(d.ranking.empty());
  EXPECT_EQ(d.ranking.front().mechanism, "rolling_resistance");
  EXPECT_EQ(d.mechanism, "rolling_resistance");
  EXPECT_EQ(d.parameter, "material/rolling friction");
  EXPECT_LE(d.ci_low, truth);
  EXPECT_GE(d.ci_high, truth);
}

// Poured perturbed runs (the default): each fills again, so it is another packing, with its own
// offsets, swing scales and DEM noise, besides the shape change (here 42 Pa per step).  Its
// signature carries that noise: uncorrected, the noise attenuates the estimate towards today's
// model (errors in variables) and the CI of chi^2(u) ignores it.  The fit corrects for the
// noise's variance and its covariance with the residual, and the jackknife over the runs widens
// the CI.  The rig's packings spread as the 10 mm rig's do (offsets of 90 Pa, swing scales of
// 13 %); the effect is concealed at 12.5 %.
TEST(PouredDemMechanism, IsSizedWithoutAttenuationAndItsCiHoldsTheRunsNoise)
{
  constexpr int draws = 10, signature_seeds = 3;
  int named = 0, covered = 0;
  double error = 0.0, one_step_error = 0.0;
  for (std::uint64_t draw = 0; draw < draws; ++draw) {
    const Case c(5000 + draw, [](SyntheticRig& rig) {
      rig.packing = 90.0;
      rig.swing_packing = 0.13;
    });
    std::mt19937_64 rng(6000 + draw);
    std::vector<PadTraces> perturbed;
    for (const PadTraces& poured : c.rig.simulation(rng, signature_seeds))
      perturbed.push_back(with_shape_change(poured, c.rig.simulation_clock(), 1.4));
    const DemMechanism rolling(dem_perturbation(MechanismKind::rolling_resistance), 0.3, c.sim,
                               perturbed);
    const double w = concealed_steps(c.rig), truth = 0.3 + w / 1.4 * 0.1;
    const Diagnosis d = c.run(shape_changed_recording(c.rig, w), {&rolling});
    const double one_step = d.ranking.front().estimate; // uncorrected, at the library's step
    std::printf("draw %d: %s %.4f (CI %.4f-%.4f, signature SD %.4f, reliability %.2f), one "
                "step %.4f, truth %.4f\n",
                static_cast<int>(draw), d.mechanism.c_str(), d.estimate, d.ci_low, d.ci_high,
                d.signature_sd, d.signature_reliability, one_step, truth);
    if (d.mechanism != "rolling_resistance")
      continue;
    ++named;
    covered += d.ci_low <= truth && truth <= d.ci_high;
    error += (d.estimate - truth) / draws;
    one_step_error += (one_step - truth) / draws;
  }
  std::printf("named %d of %d, CI covers the truth in %d; mean error %.4f, one step's %.4f\n",
              named, draws, covered, error, one_step_error);
  EXPECT_EQ(named, draws);
  EXPECT_EQ(covered, named);
  // Measured: mean error +0.0022, the estimates' SD 0.011 over these draws (a standard error
  // of 0.0035); the tolerance is three of those.  Uncorrected, the estimate was attenuated by
  // -0.0165, below the truth in all 10 (the ranking's one step now takes the correction too).
  EXPECT_NEAR(error, 0.0, 0.0105);
}

// A DEM response that also raises every pad (a second harmonic of 30 Pa and 12 Pa of level per
// step) and flattens (as w - 0.15 w^2, truth w = 2), and a 5 % sensor gain error besides it, as
// a real rig has both.  Fitted as if alone, the DEM mechanism takes some of the gain's level
// too; refined with runs at its estimates, then fitted jointly with the gain, both are sized.
// Measured: 0.5014 (CI 0.4616-0.5411) and gain 1.045 (1.028-1.061); held-out RMSE 37.4 Pa with
// the DEM mechanism alone, 24.7 with both.
TEST(RefinedDemMechanism, WithAGainBesidesItBothAreSized)
{
  const Case c(909);
  const auto effect = [](double w) { return w - 0.15 * w * w; };
  const auto respond = [](PadTraces traces, const analysis::CycleClock& clock, double e) {
    traces = with_shape_change(std::move(traces), clock, e);
    for (analysis::Series& s : traces)
      for (double& v : s.value)
        v += 12.0 * e;
    return traces;
  };
  const DemPerturbation step = dem_perturbation(MechanismKind::rolling_resistance);
  const auto runs_at = [&](double w) {
    return c.runs(
        [&](const PadTraces& seed, const auto& clock) { return respond(seed, clock, effect(w)); });
  };
  const DemMechanism rolling(step, 0.3, c.sim, runs_at(1.0));
  const auto gain = generator(c.rig, MechanismKind::sensor_gain);
  const double w_truth = 2.0, truth = 0.3 + w_truth * step.step, gain_truth = 1.05;
  std::mt19937_64 rng(1010);
  const PadTraces recording = c.rig.recording(rng, [&](PadTraces p) {
    return gain->apply(respond(std::move(p), c.rig.recording_clock(), effect(w_truth)), 0, 0.05);
  });
  DiagnosisInput in{c.rig.pads, recording, c.sim, c.rig.simulation_clock(), {}, {}};
  for (const auto& m : c.library)
    in.mechanisms.push_back(m.get());
  in.mechanisms.push_back(&rolling);
  in.refine = [&](const Mechanism& chosen, double value) -> std::unique_ptr<Mechanism> {
    if (chosen.kind() != MechanismKind::rolling_resistance)
      return nullptr;
    DemPerturbation at = step;
    at.step = value - 0.3;
    return std::make_unique<DemMechanism>(at, 0.3, c.sim, runs_at(at.step / step.step));
  };
  const Diagnosis d = diagnose(in, DiagnosisSettings{});
  SCOPED_TRACE(d.sentence);
  std::printf("%s\n", d.sentence.c_str());
  ASSERT_EQ(d.mechanism, "rolling_resistance");
  EXPECT_GE(d.refinements, 1);
  EXPECT_LE(d.ci_low, truth);
  EXPECT_GE(d.ci_high, truth);
  ASSERT_FALSE(d.besides.empty());
  const Besides& partner = d.besides.front();
  ASSERT_EQ(partner.mechanism, "sensor_gain");
  ASSERT_TRUE(partner.fitted);
  EXPECT_LE(partner.ci_low, gain_truth);
  EXPECT_GE(partner.ci_high, gain_truth);
  EXPECT_LT(d.heldout_rmse_after, partner.heldout_rmse_without);
}

// A DEM mechanism whose response is not linear: the change of the cycle's shape grows as
// w + w^2 / 4 with the parameter's change w (in library steps).  Its perturbed run at one step
// says 1.25 per step, so the linear fit overestimates a truth of w = 2 (effect 3) at w = 2.4;
// the runs at that first estimate give the secant 1.6 per step and the refit 1.875, the runs
// there 1.47 per step and 2.043.
TEST(RefinedDemMechanism, RunsAtTheEstimateRemoveMostOfTheLinearBias)
{
  const Case c(909);
  const auto effect = [](double w) { return w + 0.25 * w * w; };
  const DemPerturbation step = dem_perturbation(MechanismKind::rolling_resistance);
  const auto runs_at = [&](double w) {
    return c.runs([&](const PadTraces& seed, const auto& clock) {
      return with_shape_change(seed, clock, effect(w));
    });
  };
  const DemMechanism rolling(step, 0.3, c.sim, runs_at(1.0));
  const double w_truth = 2.0, truth = 0.3 + w_truth * step.step;
  std::mt19937_64 rng(1010);
  const PadTraces recording = c.rig.recording(rng, [&](PadTraces p) {
    return with_shape_change(std::move(p), c.rig.recording_clock(), effect(w_truth));
  });

  DiagnosisInput in{c.rig.pads, recording, c.sim, c.rig.simulation_clock(), {&rolling}, {}};
  int refinements = 0;
  in.refine = [&](const Mechanism& chosen, double value) -> std::unique_ptr<Mechanism> {
    ++refinements;
    DemPerturbation at = dem_perturbation(chosen.kind());
    at.step = value - 0.3;
    return std::make_unique<DemMechanism>(at, 0.3, c.sim, runs_at(at.step / step.step));
  };
  const Diagnosis d = diagnose(in, DiagnosisSettings{});
  SCOPED_TRACE(d.sentence);
  ASSERT_EQ(d.mechanism, "rolling_resistance");
  // Without noise: first 0.3 + 0.24 = 0.54; the secant there gives 0.4875, the secant at that
  // 0.50426, a tenth of a step from it, where the iteration stops, against the truth 0.5.
  EXPECT_EQ(refinements, 2);
  EXPECT_EQ(d.refinements, 2);
  // The noise moves all estimates alike, so the refits' move is what must match the secants'.
  EXPECT_NEAR(d.first_estimate - d.estimate, 0.0357, 0.25 * 0.0357);
  EXPECT_LT(std::abs(d.estimate - truth), std::abs(d.first_estimate - truth));
  EXPECT_LE(d.ci_low, truth);
  EXPECT_GE(d.ci_high, truth);
}

// Poured runs whose packings spread like 100 Pa offsets and 14 % swing scales against the base
// runs' 8 Pa: the candidate ranks first, but the jackknife over its 3 runs spreads its size
// over today's model, and a fit whose CI holds today's model names nothing.  (Of 12 draws explored,
// 4 each with offsets of 100, 200 and 400 Pa, 2 were dismissed so, 6 fell short of half the
// excess chi^2 and 4 were named.)
TEST(PouredDemMechanism, WhoseFitCannotExcludeTodaysModelIsNotNamed)
{
  const Case c(5003);
  SyntheticRig noisy = c.rig;
  noisy.packing = 100.0;
  noisy.swing_packing = 0.144;
  std::mt19937_64 rng(6003);
  std::vector<PadTraces> perturbed;
  for (const PadTraces& poured : noisy.simulation(rng, 3))
    perturbed.push_back(with_shape_change(poured, c.rig.simulation_clock(), 1.4));
  const DemMechanism rolling(dem_perturbation(MechanismKind::rolling_resistance), 0.3, c.sim,
                             perturbed);
  const Diagnosis d = c.run(shape_changed_recording(c.rig, concealed_steps(c.rig)), {&rolling});
  SCOPED_TRACE(d.sentence);
  EXPECT_TRUE(d.mismatch);
  ASSERT_FALSE(d.ranking.empty());
  EXPECT_EQ(d.ranking.front().mechanism, "rolling_resistance");
  EXPECT_EQ(d.mechanism, "unexplained");
  EXPECT_TRUE(std::isnan(d.estimate));
  EXPECT_NE(d.sentence.find("holds today's 0.3"), std::string::npos);
  EXPECT_EQ(d.heldout_rmse_after, d.heldout_rmse_before);
}

// A DEM response whose shape changes with its size: one library step is the second harmonic
// alone, the secant the ranking scores, but the bed's pressure also scales by k (w^2 - w), a
// gain's direction, which at w = 2.5 is the larger part of the effect.  The library signature
// scores below sensor_gain; runs at its one-step estimate give the secant both parts, and that
// score wins the contest.
TEST(ContestedDemMechanism, ARaceTheLibraryStepLosesIsWonWithRunsAtTheEstimate)
{
  const Case c(909);
  constexpr double harmonic = 0.3, k = 0.02;
  const auto response = [&](PadTraces p, const analysis::CycleClock& clock, double w) {
    for (analysis::Series& s : p)
      for (double& v : s.value)
        v *= 1.0 + k * (w * w - w);
    return with_shape_change(std::move(p), clock, harmonic * w);
  };
  const DemPerturbation step = dem_perturbation(MechanismKind::rolling_resistance);
  const auto runs_at = [&](double w) {
    return c.runs(
        [&](const PadTraces& seed, const auto& clock) { return response(seed, clock, w); });
  };
  const DemMechanism rolling(step, 0.3, c.sim, runs_at(1.0));
  const double w_truth = 2.5, truth = 0.3 + w_truth * step.step;
  std::mt19937_64 rng(1010);
  const PadTraces recording = c.rig.recording(
      rng, [&](PadTraces p) { return response(std::move(p), c.rig.recording_clock(), w_truth); });

  DiagnosisInput in{c.rig.pads, recording, c.sim, c.rig.simulation_clock(), {}, {}};
  for (const auto& m : c.library)
    in.mechanisms.push_back(m.get());
  in.mechanisms.push_back(&rolling);
  int refined = 0;
  in.refine = [&](const Mechanism& chosen, double value) -> std::unique_ptr<Mechanism> {
    if (chosen.kind() != MechanismKind::rolling_resistance)
      return nullptr; // the trace operators are exact
    ++refined;
    DemPerturbation at = step;
    at.step = value - 0.3;
    return std::make_unique<DemMechanism>(at, 0.3, c.sim, runs_at(at.step / step.step));
  };
  DiagnosisSettings library_only;
  library_only.refinements = 0;
  const Diagnosis first = diagnose(in, library_only);
  const Diagnosis d = diagnose(in, DiagnosisSettings{});
  for (const RankedMechanism& r : d.ranking)
    std::printf("%-20s LM %7.1f at estimate %7.1f\n", r.mechanism.c_str(), r.lm, r.contest_lm);
  std::printf("library only: %s\ncontest: %s\n", first.sentence.c_str(), d.sentence.c_str());
  // Without runs at the estimate, the library's step misattributes it.
  EXPECT_EQ(first.mechanism, "sensor_gain");
  ASSERT_EQ(d.mechanism, "rolling_resistance");
  EXPECT_GT(d.ranking.front().contest_lm, d.ranking.front().lm);
  EXPECT_GE(d.refinements, 1);
  EXPECT_EQ(refined, d.refinements); // the fit reuses the contest's runs
  EXPECT_LE(d.ci_low, truth);
  EXPECT_GE(d.ci_high, truth);
  // Than the misattribution alone (without runs it finds the rolling resistance besides the
  // gain, and the pair fits the held-out data about as well: 25.2 Pa against 25.6).
  ASSERT_FALSE(first.besides.empty());
  ASSERT_TRUE(first.besides.front().fitted);
  EXPECT_EQ(first.besides.front().mechanism, "rolling_resistance");
  EXPECT_LT(d.heldout_rmse_after, first.besides.front().heldout_rmse_without);
}

// Hysteresis (an over-read while unloading) moves a pad's fundamental later, and with it the
// first alignment, which puts the recording's fundamental on the simulation's.  Re-aligned on
// the fitted simulation, the recording's clock is the rig's own again.
TEST(Realignment, PutsAnAsymmetricMechanismsRecordingBackOnTheRigsClock)
{
  const Case c(101);
  const std::unique_ptr<Mechanism> gen = generator(c.rig, MechanismKind::sensor_hysteresis);
  const std::uint64_t noise = 202;
  const double u = 3.0 * concealed_size(c.rig, *gen, noise, concealed_rise);
  const Diagnosis d = c.run(recording_with(c.rig, gen.get(), u, noise));
  SCOPED_TRACE(d.sentence);
  ASSERT_EQ(d.mechanism, "sensor_hysteresis");
  // Phase errors against the rig's clock in the middle of the recording [cycles].
  const analysis::CycleClock truth = c.rig.recording_clock();
  const double t = 0.5 * c.rig.recorded_cycles / c.rig.recording_frequency;
  const auto wrapped = [](double x) { return x - std::round(x); };
  const double after = wrapped(d.recording_clock.phase(t) - truth.phase(t));
  const double before = wrapped(after + d.realignment);
  std::printf("phase error: first alignment %.5f, after the fit %.5f cycles\n", before, after);
  EXPECT_GT(std::abs(before), 0.02); // the first alignment was off by 0.04 (a bin is 0.05)
  EXPECT_LT(std::abs(after), std::abs(before) / 3.0);
  EXPECT_LE(d.ci_low, gen->reported(u));
  EXPECT_GE(d.ci_high, gen->reported(u));
}

// Two effects at once, as a real rig has them: a 1 % under-travel and an 8-12 % over-read at
// mid-unloading, each concealed at a 12.5 % rise of the RMSE.  The stronger is named, the other
// is found besides it, in what the fitted one leaves, and the two are fitted jointly: both
// estimates are unbiased, both CIs calibrated, and the pair fits the held-out data better than
// the first alone.  Measured over these 12 draws: held-out RMSE 25.7 Pa with both against 33.8
// with the first alone (mean); errors +0.00009 m (SD 0.00013) and +0.0004 (SD 0.018); the CIs
// cover the truth in 12 and 11 of 12.
TEST(TwoConcealed, TheSecondIsFoundBesidesTheFirstAndBothAreSizedJointly)
{
  constexpr int draws = 12;
  std::vector<double> travel_error, hysteresis_error;
  int travel_covered = 0, hysteresis_covered = 0;
  for (std::uint64_t draw = 0; draw < draws; ++draw) {
    const Case c(101 + draw);
    const auto under_travel = generator(c.rig, MechanismKind::rig_compliance);
    const auto hysteresis = generator(c.rig, MechanismKind::sensor_hysteresis);
    const std::uint64_t noise = 202 + draw;
    const double u = concealed_size(c.rig, *under_travel, noise, concealed_rise);
    const double h = concealed_size(c.rig, *hysteresis, noise, concealed_rise);
    std::mt19937_64 rng(noise);
    const Diagnosis d = c.run(c.rig.recording(
        rng, [&](PadTraces p) { return hysteresis->apply(under_travel->apply(p, 0, u), 0, h); }));
    SCOPED_TRACE(d.sentence);
    EXPECT_EQ(d.mechanism, "rig_compliance");
    ASSERT_FALSE(d.besides.empty());
    const Besides& b = d.besides.front();
    EXPECT_EQ(b.mechanism, "sensor_hysteresis");
    EXPECT_LT(b.p_value, 0.01);
    EXPECT_GT(b.step_estimate, 0.0);
    ASSERT_TRUE(b.fitted);
    const double travel = under_travel->reported(u), over_read = hysteresis->reported(h);
    std::printf("draw %d: rig/stroke %.5f (%.5f to %.5f, truth %.5f), hysteresis %.4f (%.4f to "
                "%.4f, truth %.4f), collinearity %.2f; held-out RMSE %.1f, first alone %.1f, "
                "both %.1f Pa; %zu partners\n",
                static_cast<int>(draw), d.estimate, d.ci_low, d.ci_high, travel, b.estimate,
                b.ci_low, b.ci_high, over_read, b.collinearity, d.heldout_rmse_before,
                b.heldout_rmse_without, d.heldout_rmse_after, d.besides.size());
    travel_error.push_back(d.estimate - travel);
    hysteresis_error.push_back(b.estimate - over_read);
    travel_covered += d.ci_low <= travel && travel <= d.ci_high;
    hysteresis_covered += b.ci_low <= over_read && over_read <= b.ci_high;
    EXPECT_LT(d.heldout_rmse_after, b.heldout_rmse_without);
  }
  // Unbiased: each mean error within 3 standard errors of 0, from the draws' own spread.
  for (const auto* e : {&travel_error, &hysteresis_error}) {
    const auto [mean, sd] = mean_and_sd(*e);
    std::printf("mean error %.3g, SD %.3g\n", mean, sd);
    EXPECT_LT(std::abs(mean), 3.0 * sd / std::sqrt(static_cast<double>(draws)));
  }
  // A calibrated 95 % CI covers 10 or more of 12 with probability 0.98.
  std::printf("CI covers: stroke %d, hysteresis %d of %d\n", travel_covered, hysteresis_covered,
              draws);
  EXPECT_GE(travel_covered, 10);
  EXPECT_GE(hysteresis_covered, 10);
}

// Three effects at once, as a real sensor on a real rig has them: an under-travel, a gain
// error and a closed-loop hysteresis, each at its concealed size.  Each is found in what the
// ones before it leave, and all three are fitted jointly: every CI is calibrated, and the third
// fits the held-out data better than the first two alone.
TEST(ThreeConcealed, AreFoundOneBesidesTheOtherAndSizedJointly)
{
  constexpr int draws = 12;
  const std::vector<MechanismKind> kinds = {
      MechanismKind::rig_compliance, MechanismKind::sensor_gain, MechanismKind::sensor_hysteresis};
  std::map<std::string, std::vector<double>> errors;
  std::map<std::string, int> covered;
  int found = 0; // draws in which all three are fitted
  for (std::uint64_t draw = 0; draw < draws; ++draw) {
    const Case c(301 + draw);
    const std::uint64_t noise = 402 + draw;
    std::vector<std::unique_ptr<Mechanism>> truth;
    std::vector<double> size;
    for (MechanismKind k : kinds) {
      truth.push_back(generator(c.rig, k));
      size.push_back(concealed_size(c.rig, *truth.back(), noise, concealed_rise));
    }
    std::mt19937_64 rng(noise);
    const Diagnosis d = c.run(c.rig.recording(rng, [&](PadTraces p) {
      for (std::size_t i = 0; i < kinds.size(); ++i) // in the order of the rig
        p = truth[i]->apply(p, 0, size[i]);
      return p;
    }));
    SCOPED_TRACE(d.sentence);
    std::printf("draw %d: %s\n", static_cast<int>(draw), d.sentence.c_str());
    std::map<std::string, std::pair<double, double>> ci = {{d.mechanism, {d.ci_low, d.ci_high}}};
    std::map<std::string, double> estimate = {{d.mechanism, d.estimate}};
    for (const Besides& b : d.besides)
      if (b.fitted) {
        ci[b.mechanism] = {b.ci_low, b.ci_high};
        estimate[b.mechanism] = b.estimate;
      }
    // Whatever is named is one of the three: never a false partner.
    for (const auto& [name, interval] : ci)
      EXPECT_TRUE(std::any_of(truth.begin(), truth.end(), [&](const auto& t) {
        return t->name() == name;
      })) << name;
    if (ci.size() < kinds.size())
      continue;
    ++found;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      const std::string name = truth[i]->name();
      const double t = truth[i]->reported(size[i]);
      errors[name].push_back(estimate[name] - t);
      covered[name] += ci[name].first <= t && t <= ci[name].second;
    }
    EXPECT_LT(d.heldout_rmse_after, d.besides.back().heldout_rmse_without);
  }
  for (const auto& [name, e] : errors) {
    const auto [mean, sd] = mean_and_sd(e);
    std::printf("%s: mean error %.3g, SD %.3g, CI covers %d of %d\n", name.c_str(), mean, sd,
                covered[name], found);
    EXPECT_LT(std::abs(mean), 3.0 * sd / std::sqrt(static_cast<double>(found))) << name;
    EXPECT_GE(covered[name], found - 2) << name;
  }
  // Measured: all three fitted in 10 of 12 (the gain, weakest given the others, missed twice);
  // with 10/12 a draw, 8 or more has probability 0.96.  Their CIs covered 10, 10 and 9 of 10;
  // a calibrated 95 % CI covers all but 2 of 10 with probability 0.99.
  std::printf("all three fitted in %d of %d draws\n", found, draws);
  EXPECT_GE(found, 8);
}

// With diagnosis/partners = 0 the named mechanism is fitted alone, as if nothing were besides
// it: the first draw of TwoConcealed gives the under-travel alone, with its one-effect CI.
TEST(Partners, NoneAllowedFitsTheNamedMechanismAlone)
{
  const Case c(101);
  const auto under_travel = generator(c.rig, MechanismKind::rig_compliance);
  const auto hysteresis = generator(c.rig, MechanismKind::sensor_hysteresis);
  const double u = concealed_size(c.rig, *under_travel, 202, concealed_rise);
  const double h = concealed_size(c.rig, *hysteresis, 202, concealed_rise);
  std::mt19937_64 rng(202);
  const PadTraces rec = c.rig.recording(
      rng, [&](PadTraces p) { return hysteresis->apply(under_travel->apply(p, 0, u), 0, h); });
  DiagnosisInput in{c.rig.pads, rec, c.sim, c.rig.simulation_clock(), {}, {}};
  for (const auto& m : c.library)
    in.mechanisms.push_back(m.get());
  DiagnosisSettings alone;
  alone.partners = 0;
  const Diagnosis d = diagnose(in, alone), both = diagnose(in, DiagnosisSettings{});
  EXPECT_EQ(d.mechanism, "rig_compliance") << d.sentence;
  EXPECT_TRUE(d.besides.empty());
  ASSERT_EQ(both.besides.size(), 1u);
  // The fit without the partner is the one the joint fit reports as "without it".
  EXPECT_NEAR(d.heldout_rmse_after, both.besides[0].heldout_rmse_without, 1e-9);
  EXPECT_NE(d.estimate, both.estimate);
}

TEST(NullControl, ReportsNoneInAtLeast19Of20NoiseDraws)
{
  int none = 0;
  std::vector<double> ratio;
  for (std::uint64_t draw = 0; draw < 20; ++draw) {
    const Case c(1000 + draw);
    const Diagnosis d = c.run(recording_with(c.rig, nullptr, 0.0, 2000 + draw));
    none += d.mechanism == "none";
    ratio.push_back(d.global.chi2 / d.global.null_mean);
  }
  EXPECT_GE(none, 19);
  // The omnibus chi^2 is calibrated: its mean over the draws is its null mean.  Measured:
  // 0.967 with an SD of 0.128 over these 20 draws (a standard error of 0.029); the tolerance
  // is four of those standard errors.
  const auto [mean, sd] = mean_and_sd(ratio);
  std::printf("chi^2 / null mean over 20 draws: %.3f, SD %.3f\n", mean, sd);
  EXPECT_NEAR(mean, 1.0, 0.115);
}

// The rig's own packings differ by more than a sensor's noise: offsets of 10 % of the bottom
// pads' level and swing scales of 13 %, as eight packings of the 10 mm rig did
// (docs/diagnosis.md).  A recording of another such packing is no mismatch.
TEST(NullControl, AnotherPackingOfTheRigsSpreadIsNoMismatch)
{
  int none = 0;
  std::vector<double> ratio;
  for (std::uint64_t draw = 0; draw < 20; ++draw) {
    Case c(3000 + draw, [](SyntheticRig& rig) {
      rig.packing = 90.0;
      rig.swing_packing = 0.13;
    });
    const Diagnosis d = c.run(recording_with(c.rig, nullptr, 0.0, 4000 + draw));
    none += d.mechanism == "none";
    ratio.push_back(d.global.chi2 / d.global.null_mean);
  }
  EXPECT_GE(none, 19);
  // Calibrated with packings too (the seeds' mean errs by their offsets and swings as well,
  // shared by a pad's cells; it averaged 0.29 when those sat in each cell's own variance).
  // Measured: 0.927 with an SD of 0.199 over these 20 draws (a standard error of 0.045); the
  // tolerance is four of those standard errors.
  const auto [mean, sd] = mean_and_sd(ratio);
  std::printf("chi^2 / null mean over 20 packings: %.3f, SD %.3f\n", mean, sd);
  EXPECT_NEAR(mean, 1.0, 0.18);
}

TEST(BelowDetectionLimit, IsReportedNoneNeverMisattributed)
{
  for (std::uint64_t draw = 0; draw < 3; ++draw) {
    const Case c(300 + draw);
    const Diagnosis null = c.run(recording_with(c.rig, nullptr, 0.0, 400 + draw));
    const auto limit = std::find_if(null.detection_limits.begin(), null.detection_limits.end(),
                                    [](const auto& l) { return l.first == "sensor_hysteresis"; });
    ASSERT_NE(limit, null.detection_limits.end());
    ASSERT_TRUE(std::isfinite(limit->second));
    const std::unique_ptr<Mechanism> gen = generator(c.rig, MechanismKind::sensor_hysteresis);
    const Diagnosis d = c.run(recording_with(c.rig, gen.get(), 0.5 * limit->second, 400 + draw));
    EXPECT_EQ(d.mechanism, "none") << d.sentence;
  }
}

// The limits at the test's own |z|: one score alone rejects at p < alpha / (2 L), the t
// quantile with cycles - 1 degrees of freedom, stricter than |z| = 3 with few cycles; a linear
// operator's limit scales with it, and a gain at 1.5 times that limit is found (ranked first;
// in one of the 3 draws it is not separable from creep, cosine 0.91).
TEST(DetectionLimit, AtTheTestsZIsWhereOneMechanismAloneIsFound)
{
  for (std::uint64_t draw = 0; draw < 3; ++draw) {
    const Case c(700 + draw);
    const Diagnosis null = c.run(recording_with(c.rig, nullptr, 0.0, 800 + draw));
    const double tests = 2.0 * static_cast<double>(c.library.size());
    EXPECT_NEAR(null.test_z, t_two_sided_quantile(0.01 / tests, null.cycles - 1.0), 1e-9);
    EXPECT_GT(null.test_z, 3.0);
    const auto limit = [](const auto& limits) {
      return std::find_if(limits.begin(), limits.end(),
                          [](const auto& l) { return l.first == "sensor_gain"; })
          ->second;
    };
    const double at_3 = limit(null.detection_limits),
                 at_test = limit(null.detection_limits_at_test);
    EXPECT_NEAR(at_test / at_3, null.test_z / 3.0, 1e-4 * null.test_z);
    const std::unique_ptr<Mechanism> gen = generator(c.rig, MechanismKind::sensor_gain);
    const Diagnosis d = c.run(recording_with(c.rig, gen.get(), 1.5 * at_test, 800 + draw));
    std::printf("test z %.2f, gain limits %.4f and %.4f: %s\n", null.test_z, at_3, at_test,
                d.sentence.c_str());
    EXPECT_TRUE(d.mismatch) << d.sentence;
    ASSERT_FALSE(d.ranking.empty());
    EXPECT_EQ(d.ranking.front().mechanism, "sensor_gain") << d.sentence;
  }
}

TEST(OutOfLibrary, IsReportedUnexplained)
{
  // A stick-slip bump on one pad at one phase: no library mechanism makes it.
  const Case c(505);
  const analysis::CycleClock clock = c.rig.recording_clock();
  std::mt19937_64 rng(606);
  const PadTraces rec = c.rig.recording(rng, [&](PadTraces p) {
    for (std::size_t i = 0; i < p[1].time.size(); ++i) {
      const double x = (clock.phase(p[1].time[i]) - 0.6) / 0.04;
      p[1].value[i] += 150.0 * std::exp(-x * x);
    }
    return p;
  });
  const Diagnosis d = c.run(rec);
  EXPECT_TRUE(d.mismatch) << d.sentence;
  EXPECT_EQ(d.mechanism, "unexplained") << d.sentence;
  // The strongest window is the bump's: left top, over phase 0.6.
  ASSERT_FALSE(d.located.empty());
  const auto strongest = std::max_element(d.located.begin(), d.located.end(), [](auto& a, auto& b) {
    return std::abs(a.max_z) < std::abs(b.max_z);
  });
  EXPECT_EQ(strongest->pad, "left top");
  EXPECT_LE(strongest->phase_start, 0.6);
  EXPECT_GE(strongest->phase_end, 0.6);
}

TEST(Confounded, MechanismsAreReportedNotSeparable)
{
  // End-wall friction that carries a share of the weight off every pad alike has the signature
  // of a gain error: its perturbed runs read 5 % less everywhere.
  const Case c(707);
  std::vector<PadTraces> perturbed = c.sim;
  for (PadTraces& seed : perturbed)
    for (analysis::Series& s : seed)
      for (double& v : s.value)
        v *= 0.95;
  const DemMechanism end_wall(dem_perturbation(MechanismKind::end_wall_friction), 0.3, c.sim,
                              perturbed);
  const std::unique_ptr<Mechanism> gen = generator(c.rig, MechanismKind::sensor_gain);
  const double u = concealed_size(c.rig, *gen, 808, concealed_rise);
  const Diagnosis d = c.run(recording_with(c.rig, gen.get(), -u, 808), {&end_wall});
  EXPECT_EQ(d.mechanism, "not_separable") << d.sentence;
  const bool pair = std::any_of(d.inseparable.begin(), d.inseparable.end(), [](const auto& p) {
    return (p.a == "sensor_gain" && p.b == "end_wall_friction") ||
           (p.a == "end_wall_friction" && p.b == "sensor_gain");
  });
  EXPECT_TRUE(pair);
  EXPECT_TRUE(std::isnan(d.estimate));
}

// The same confusion with noisy perturbed runs (as poured ones are): each run is another
// packing at 95 %.  Their noise lowers the cosine of the two signatures, which the test
// compares as the signals' (Spearman's correction for attenuation), so the pair is still
// reported; and their base runs, shared with the simulated mean, bias the noisy candidate's
// score up (uncorrected it won two of these three draws), which the score takes out.
TEST(Confounded, NoisyRunsOfTheSameDirectionAreStillReportedNotSeparable)
{
  for (std::uint64_t draw = 0; draw < 3; ++draw) {
    const Case c(707 + draw);
    std::mt19937_64 rng(7170 + draw);
    const std::vector<PadTraces> other = c.rig.simulation(rng, seeds);
    std::vector<PadTraces> perturbed = c.sim;
    for (std::size_t k = 0; k < perturbed.size(); ++k)
      for (std::size_t p = 0; p < perturbed[k].size(); ++p)
        for (std::size_t i = 0; i < perturbed[k][p].value.size(); ++i) {
          double& v = perturbed[k][p].value[i];
          v = 0.95 * v + (other[k][p].value[i] - v);
        }
    const DemMechanism end_wall(dem_perturbation(MechanismKind::end_wall_friction), 0.3, c.sim,
                                perturbed);
    const std::unique_ptr<Mechanism> gen = generator(c.rig, MechanismKind::sensor_gain);
    const double u = concealed_size(c.rig, *gen, 808 + draw, concealed_rise);
    const Diagnosis d = c.run(recording_with(c.rig, gen.get(), -u, 808 + draw), {&end_wall});
    SCOPED_TRACE(d.sentence);
    const auto pair = std::find_if(d.inseparable.begin(), d.inseparable.end(), [](const auto& p) {
      return (p.a == "sensor_gain" && p.b == "end_wall_friction") ||
             (p.a == "end_wall_friction" && p.b == "sensor_gain");
    });
    ASSERT_NE(pair, d.inseparable.end());
    EXPECT_GT(std::abs(pair->cosine), 0.9);
    // Not separable, or the truth where the data favour it by more than the margin (measured:
    // not_separable, sensor_gain by an LM of 13, not_separable); never the noisy candidate.
    EXPECT_NE(d.mechanism, "end_wall_friction");
  }
}

} // namespace
} // namespace beltsim::diagnosis
