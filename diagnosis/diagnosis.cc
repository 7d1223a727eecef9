#include "diagnosis/diagnosis.h"

#include "diagnosis/alignment.h"
#include "diagnosis/candidates.h"
#include "diagnosis/cycle_cells.h"
#include "diagnosis/distributions.h"
#include "diagnosis/mechanism_fit.h"
#include "diagnosis/named_fit.h"
#include "diagnosis/noise_frame.h"
#include "diagnosis/score_test.h"
#include "diagnosis/simulation_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace beltsim::diagnosis {
namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

// Full-layout indices of the phase cells of `pads`, then of their drift cells: the order of
// select_pads' compact layout.
std::vector<std::size_t> cell_index(int n_pads, int bins, const std::vector<int>& pads)
{
  std::vector<std::size_t> out;
  for (int p : pads)
    for (int b = 0; b < bins; ++b)
      out.push_back(static_cast<std::size_t>(p) * bins + b);
  for (int p : pads)
    out.push_back(static_cast<std::size_t>(n_pads) * bins + p);
  return out;
}

// The direction of a shift of the recording's phase: d(simulated cell)/d(phase), by central
// differences over the bins; zero for the drift cells.  The alignment fixes the phase from the
// fundamental, so residual lag of the whole trace is not a candidate's doing.
Eigen::MatrixXd phase_shift_direction(const CellEstimate& sim, int n_pads, int bins,
                                      const std::vector<std::size_t>& index)
{
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(index.size()), 1);
  for (std::size_t k = 0; k < index.size(); ++k) {
    const std::size_t c = index[k];
    if (c >= static_cast<std::size_t>(n_pads) * bins)
      continue;
    const std::size_t p = c / bins, b = c % bins;
    x(k, 0) = (sim.mean[p * bins + (b + 1) % bins] - sim.mean[p * bins + (b + bins - 1) % bins]) *
              bins / 2.0;
  }
  return x;
}

// Sum of squares over the first `phase_cells` entries of a - b.
double squares(const std::vector<double>& a, const std::vector<double>& b, std::size_t phase_cells)
{
  double s = 0.0;
  for (std::size_t k = 0; k < phase_cells; ++k)
    s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

std::string cell_name(std::size_t cell, const std::vector<std::string>& pads, int bins)
{
  const std::size_t n_phase = pads.size() * bins;
  char buffer[160];
  if (cell >= n_phase)
    std::snprintf(buffer, sizeof buffer, "the drift of %s", pads[cell - n_phase].c_str());
  else
    std::snprintf(buffer, sizeof buffer, "%s, phase %.2f-%.2f", pads[cell / bins].c_str(),
                  static_cast<double>(cell % bins) / bins,
                  static_cast<double>(cell % bins + 1) / bins);
  return buffer;
}

// Where two projected signatures differ most, and how much longer a recording would need to be
// for their chi^2 to differ by 9 if `a` were the cause at the size seen (LM of a).
std::string separating_measurement(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double lm,
                                   const std::vector<std::string>& pads, int bins)
{
  const double cos = signature_cosine(a, b);
  const Eigen::VectorXd d = a.normalized() - (cos < 0.0 ? -1.0 : 1.0) * b.normalized();
  Eigen::Index at = 0;
  d.cwiseAbs().maxCoeff(&at);
  const double dlm = lm * (1.0 - cos * cos);
  char buffer[320];
  std::snprintf(buffer, sizeof buffer,
                "they differ most at %s; a recording about %.0f times as long (or a pad or load "
                "level where they differ more) would separate them",
                cell_name(static_cast<std::size_t>(at), pads, bins).c_str(),
                std::ceil(dlm > 0.0 ? std::max(1.0, 9.0 / dlm) : 1e6));
  return buffer;
}

// Where the mismatch is, as the sentence begins: "Mismatch <where>".
std::string format_windows(const std::vector<LocatedWindow>& located)
{
  if (located.empty())
    return "spread over the cells (no single window with |z| > 3)";
  std::vector<LocatedWindow> w = located;
  std::sort(w.begin(), w.end(),
            [](const auto& x, const auto& y) { return std::abs(x.max_z) > std::abs(y.max_z); });
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, "at %s, phase %.2f-%.2f (%s, z = %.1f)", w[0].pad.c_str(),
                w[0].phase_start, w[0].phase_end, w[0].kind.c_str(), w[0].max_z);
  std::string s = buffer;
  if (w.size() > 1)
    s += " and " + std::to_string(w.size() - 1) + " more window" + (w.size() > 2 ? "s" : "");
  return s;
}

} // namespace

Diagnosis diagnose(const DiagnosisInput& input, const DiagnosisSettings& settings)
{
  const int n_pads = static_cast<int>(input.pads.size());
  // At least two samples per bin and cycle: a bin a cycle misses drops that whole cycle.
  const analysis::Series& first = input.recording.front();
  const double dt = first.time.size() > 1 ? (first.time.back() - first.time.front()) /
                                                static_cast<double>(first.time.size() - 1)
                                          : 0.0;
  const double per_cycle = dt > 0.0 ? 1.0 / (input.simulation_clock.frequency * dt) : 0.0;
  const int bins =
      std::max(4, std::min(settings.phase_bins, static_cast<int>(std::floor(per_cycle / 2.0))));
  if (n_pads == 0 || input.recording.size() != input.pads.size())
    throw std::invalid_argument("diagnose: one recorded series per pad is needed");
  if (input.simulation.empty())
    throw std::invalid_argument("diagnose: no simulated seeds");
  for (const PadTraces& s : input.simulation)
    if (s.size() != input.pads.size())
      throw std::invalid_argument("diagnose: every seed needs one series per pad");
  Diagnosis out;

  // 1. Align, 2. noise model.
  out.recording_clock = align_recording(input.recording, input.simulation, input.simulation_clock,
                                        settings.discarded_cycles, settings.frequency_range);
  const CycleCells rec_cells = cycle_cells(input.recording, out.recording_clock, bins);
  out.cycles = static_cast<int>(rec_cells.rows());
  out.phase_bins = bins;
  const SimulationModel model(input.simulation, input.simulation_clock, bins);
  const CellEstimate rec = recording_estimate(rec_cells);
  const CellEstimate& base = model.base();
  const std::size_t n_cells = rec.mean.size();
  const std::size_t n_phase = static_cast<std::size_t>(n_pads) * bins;

  // 3. Locate.
  std::vector<std::size_t> all(n_cells);
  std::iota(all.begin(), all.end(), 0);
  const Eigen::MatrixXd shift = phase_shift_direction(base, n_pads, bins, all);
  out.z = z_scores(rec, base);
  out.global = global_test(rec_cells, base, shift);
  out.located = locate_windows(out.z, rec, base, input.pads, bins);

  // 5. Rank, on all cells, with the phase shift projected out.
  const ProjectedFrame frame = noise_frame(rec.variance, base, all, bins, shift);
  const Eigen::VectorXd residual = frame.reduce(difference(rec.mean, base.mean));
  // The global test below rejects on one score at p < alpha / (2 L): its |z| there.
  const double tests = 2.0;
  const double n_scores = static_cast<double>(std::max<std::size_t>(1, input.mechanisms.size()));
  out.test_z = std::max(3.0, t_two_sided_quantile(settings.alpha / (tests * n_scores),
                                                  static_cast<double>(rec_cells.rows()) - 1.0));
  std::vector<Candidate> candidates;
  for (const Mechanism* m : input.mechanisms) {
    const Candidate& c = candidates.emplace_back(score_candidate(*m, model, all, frame, residual));
    out.detection_limits.emplace_back(m->name(),
                                      detection_limit(*m, model, all, frame, c.reliability));
    out.detection_limits_at_test.emplace_back(
        m->name(), detection_limit(*m, model, all, frame, c.reliability, out.test_z));
  }
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  const auto by_score = [&] {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return candidates[a].score.lm > candidates[b].score.lm;
    });
  };
  by_score();

  // The global test: the omnibus chi^2, or any candidate's score test, rejects "no mismatch".
  // The omnibus test sees any difference but spreads its power over all cells; a score test
  // sees one signature with all of it.  Bonferroni over the 1 + L tests keeps the level alpha.
  double p_score = 1.0;
  for (const Candidate& c : candidates)
    if (c.score.lm > 0.0)
      p_score = std::min(p_score, robust_score_p(frame, residual, c.signature.normalized(),
                                                 rec_cells, rec, c.bias));
  out.p_value =
      std::min(1.0, tests * std::min(out.global.p_value,
                                     p_score * std::max<std::size_t>(1, candidates.size())));
  out.mismatch = out.p_value < settings.alpha;

  // The contest.  A score test is local: a DEM response two steps out need not follow the
  // secant of its first step, and a close race can go to an exact operator that only bends the
  // same way.  Where candidates score within `contest_share` of the best, each one that
  // simulations refine is scored again with the secant through runs at its one-step estimate,
  // and those scores decide.
  std::vector<std::unique_ptr<Mechanism>> refinements; // outlive the cells they make
  if (out.mismatch && input.refine && settings.refinements > 0 && !order.empty()) {
    const double best = candidates[order[0]].score.lm;
    std::vector<std::size_t> contenders;
    for (std::size_t k : order)
      if (candidates[k].score.lm > 0.0 && candidates[k].score.lm >= settings.contest_share * best)
        contenders.push_back(k);
    if (contenders.size() < 2)
      contenders.clear(); // no race
    for (std::size_t k : contenders) {
      const Mechanism& m = *candidates[k].mechanism;
      std::unique_ptr<Mechanism> at_estimate =
          input.refine(m, m.reported(std::clamp(candidates[k].score.step, m.lower(), m.upper())));
      if (!at_estimate)
        continue;
      Candidate refined = score_candidate(*at_estimate, model, all, frame, residual);
      refined.library_lm = candidates[k].library_lm;
      refined.library_estimate = candidates[k].library_estimate;
      refined.refined = true;
      candidates[k] = std::move(refined);
      refinements.push_back(std::move(at_estimate));
    }
    by_score();
  }
  for (std::size_t k : order) {
    const Candidate& c = candidates[k];
    const Mechanism& m = *c.mechanism;
    out.ranking.push_back(
        {m.name(), c.library_lm, c.library_estimate, c.refined ? c.score.lm : nan,
         c.refined ? m.reported(std::clamp(c.score.step, m.lower(), m.upper())) : nan});
  }
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const Candidate &a = candidates[order[i]], &b = candidates[order[j]];
      // The noise of perturbed runs lowers a cosine by the square root of each reliability
      // (Spearman's attenuation): the directions compared are the signals'.
      const double cos = std::clamp(signature_cosine(a.signature, b.signature) /
                                        std::sqrt(std::max(a.reliability, reliability_floor) *
                                                  std::max(b.reliability, reliability_floor)),
                                    -1.0, 1.0);
      if (std::abs(cos) > settings.inseparable_cosine)
        out.inseparable.push_back(
            {out.ranking[i].mechanism, out.ranking[j].mechanism, cos,
             separating_measurement(a.signature, b.signature, a.score.lm, input.pads, bins)});
    }

  // The verdict.
  const double excess = out.global.chi2 - out.global.null_mean;
  out.mechanism = "none";
  const Candidate* chosen = nullptr;
  if (out.mismatch) {
    out.mechanism = "unexplained";
    if (!order.empty() &&
        explained_with_partners(candidates, order[0], settings.partners, residual, frame, rec_cells,
                                rec, settings.alpha) >= settings.explained_share * excess) {
      chosen = &candidates[order[0]];
      out.mechanism = chosen->mechanism->name();
      for (const Inseparable& pair : out.inseparable)
        if (pair.a == out.mechanism) {
          // Parallel signatures, and the data favour the best by less than a z of 3 between
          // them (LM_a - LM_b is their likelihood-ratio chi^2): it could be either.
          const auto partner = std::find_if(order.begin(), order.end(), [&](std::size_t k) {
            return candidates[k].mechanism->name() == pair.b;
          });
          if (chosen->score.lm - candidates[*partner].score.lm < settings.separation_lm) {
            out.mechanism = "not_separable";
            chosen = nullptr;
          }
        }
    }
  }

  // 6. Fit on training cycles and pads; validate on held-out ones.
  std::vector<long> cycles = rec_cells.cycle;
  const int n = static_cast<int>(cycles.size());
  const int n_held = std::max(3, static_cast<int>(std::lround(settings.heldout_share * n)));
  const int n_train = n - n_held - settings.gap_cycles;
  if (n_train < 3)
    throw std::invalid_argument(
        "the recording has " + std::to_string(n) + " complete cycles after the " +
        std::to_string(settings.discarded_cycles) + " discarded; training (3), the gap (" +
        std::to_string(settings.gap_cycles) + ") and the held-out block (3) need at least " +
        std::to_string(6 + settings.gap_cycles));
  const long train_end = cycles[n_train - 1] + 1, held_start = cycles[n - n_held];
  const int held_pad = settings.heldout_pad >= 0 ? settings.heldout_pad : n_pads - 1;
  if (held_pad >= n_pads)
    throw std::invalid_argument("diagnose: held-out pad index out of range");
  std::vector<int> train_pads;
  for (int p = 0; p < n_pads; ++p)
    if (p != held_pad || n_pads == 1)
      train_pads.push_back(p);
  out.heldout_pad = n_pads > 1 ? input.pads[held_pad] : "";

  out.first_estimate = nan;
  NamedFit named{base, rec_cells, {}, std::nullopt};
  if (chosen) {
    const std::vector<std::size_t> index = cell_index(n_pads, bins, train_pads);
    const FitInput fit_input{input,
                             settings,
                             model,
                             rec_cells,
                             all,
                             frame,
                             index,
                             phase_shift_direction(base, n_pads, bins, index),
                             cycles.front(),
                             train_end,
                             train_pads,
                             bins};
    named = fit_named(*chosen, candidates, fit_input, out, refinements);
  }
  if (named.dismissed) {
    out.mechanism = "unexplained";
    chosen = nullptr;
    out.first_estimate = nan;
  }
  if (!chosen)
    out.estimate = out.ci_low = out.ci_high = nan;

  // Before against the first alignment, after against the fitted one's: the held-out cycles of
  // all pads, and the held-out pad's training cycles.
  struct Heldout
  {
    double cycles = 0.0, pad = 0.0; // sums of squares [Pa^2]
  };
  const double n_held_cells = n_phase + (n_pads > 1 ? bins : 0);
  const auto rmse = [&](const Heldout& h) { return std::sqrt((h.cycles + h.pad) / n_held_cells); };
  const auto heldout = [&](const CycleCells& cells, const CellEstimate& sim) {
    Heldout h;
    h.cycles = squares(recording_estimate(select_cycles(cells, held_start, cycles.back() + 1)).mean,
                       sim.mean, n_phase);
    if (n_pads > 1) {
      const CellEstimate held = recording_estimate(
          select_pads(select_cycles(cells, cycles.front(), train_end), {held_pad}));
      h.pad = squares(held.mean, pick(sim.mean, cell_index(n_pads, bins, {held_pad})), bins);
    }
    return h;
  };
  const Heldout before = heldout(rec_cells, base), after = heldout(named.cells, named.after);
  out.heldout_cycles_rmse_before = std::sqrt(before.cycles / n_phase);
  out.heldout_cycles_rmse_after = std::sqrt(after.cycles / n_phase);
  if (n_pads > 1) {
    out.heldout_pad_rmse_before = std::sqrt(before.pad / bins);
    out.heldout_pad_rmse_after = std::sqrt(after.pad / bins);
  }
  out.heldout_rmse_before = rmse(before);
  out.heldout_rmse_after = rmse(after);
  for (std::size_t k = 0; k < named.without.size(); ++k)
    out.besides[k].heldout_rmse_without =
        rmse(heldout(named.without[k].first, named.without[k].second));

  // 7. The traces of the report, the recording as the final alignment places it.
  const CellEstimate rec_fitted = chosen ? recording_estimate(named.cells) : rec;
  for (int p = 0; p < n_pads; ++p) {
    PadComparison c{input.pads[p], {}, {}, {}, {}};
    for (int b = 0; b < bins; ++b) {
      c.phase.push_back((b + 0.5) / bins);
      c.recording.push_back(rec_fitted.mean[p * bins + b]);
      c.before.push_back(base.mean[p * bins + b]);
      c.after.push_back(named.after.mean[p * bins + b]);
    }
    out.traces.push_back(std::move(c));
  }

  char buffer[600];
  if (!out.mismatch) {
    std::snprintf(buffer, sizeof buffer,
                  "No mismatch: the recording agrees with the simulation within its noise "
                  "(chi^2 = %.0f against %.0f expected, p = %.2f); the detection limits say "
                  "what that rules out (at |z| = 3; with %d cycles one mechanism alone needs "
                  "|z| = %.1f here).",
                  out.global.chi2, out.global.null_mean, out.p_value, out.cycles, out.test_z);
  } else if (named.dismissed) {
    std::snprintf(buffer, sizeof buffer,
                  "Mismatch %s, but no library mechanism explains it: the best, %s, fits "
                  "%s = %.4g %s, but its 95 %% CI (%.4g to %.4g) holds today's %.4g.",
                  format_windows(out.located).c_str(), named.dismissed->mechanism.c_str(),
                  named.dismissed->parameter.c_str(), named.dismissed->estimate,
                  named.dismissed->unit.c_str(), named.dismissed->low, named.dismissed->high,
                  named.dismissed->today);
  } else if (out.mechanism == "unexplained") {
    std::snprintf(
        buffer, sizeof buffer,
        "Mismatch %s, but no library mechanism explains it: the best, %s, explains "
        "%.0f %% of the excess chi^2.",
        format_windows(out.located).c_str(),
        out.ranking.empty() ? "none" : out.ranking[0].mechanism.c_str(),
        out.ranking.empty() || excess <= 0 ? 0.0 : 100.0 * candidates[order[0]].explains / excess);
  } else if (out.mechanism == "not_separable") {
    std::snprintf(buffer, sizeof buffer,
                  "Mismatch %s, explained equally by %s and %s, which this recording cannot "
                  "tell apart (cosine %.2f): %s.",
                  format_windows(out.located).c_str(), out.inseparable[0].a.c_str(),
                  out.inseparable[0].b.c_str(), out.inseparable[0].cosine,
                  out.inseparable[0].separating.c_str());
  } else {
    std::snprintf(buffer, sizeof buffer,
                  "Mismatch %s: %s, %s = %.4g %s (95 %% CI %.4g to %.4g); the held-out RMSE "
                  "%s from %.1f to %.1f Pa (%+.0f %%).",
                  format_windows(out.located).c_str(), out.mechanism.c_str(), out.parameter.c_str(),
                  out.estimate, out.unit.c_str(), out.ci_low, out.ci_high,
                  out.heldout_rmse_after < out.heldout_rmse_before ? "falls" : "rises",
                  out.heldout_rmse_before, out.heldout_rmse_after,
                  100.0 * (out.heldout_rmse_after / out.heldout_rmse_before - 1.0));
  }
  out.sentence = buffer;
  for (std::size_t k = 0; k < out.besides.size(); ++k) {
    const Besides& b = out.besides[k];
    const char* besides = k == 0 ? "Besides it" : "Besides them";
    if (b.fitted)
      std::snprintf(buffer, sizeof buffer,
                    " %s, %s is significant in what the fit leaves (LM %.1f, p = %.2g), and "
                    "fitted with %s: %s = %.4g %s (95 %% CI %.4g to %.4g); without it the "
                    "held-out RMSE would be %.1f Pa.",
                    besides, b.mechanism.c_str(), b.lm, b.p_value, k == 0 ? "it" : "them",
                    b.parameter.c_str(), b.estimate, b.unit.c_str(), b.ci_low, b.ci_high,
                    b.heldout_rmse_without);
    else
      std::snprintf(buffer, sizeof buffer,
                    " %s, %s is significant in what the fit leaves (LM %.1f, p = %.2g; one step "
                    "from there: %.4g), but a joint fit cannot exclude today's model for one of "
                    "them.",
                    besides, b.mechanism.c_str(), b.lm, b.p_value, b.step_estimate);
    out.sentence += buffer;
  }
  return out;
}

} // namespace beltsim::diagnosis
