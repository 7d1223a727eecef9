#include "diagnosis/named_fit.h"

#include "diagnosis/alignment.h"
#include "diagnosis/joint_fit.h"
#include "diagnosis/mechanism_fit.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace beltsim::diagnosis {

NamedFit fit_named(const Candidate& chosen, const std::vector<Candidate>& candidates,
                   const FitInput& in, Diagnosis& out,
                   std::vector<std::unique_ptr<Mechanism>>& refinements)
{
  const SimulationModel& model = in.model;
  const CycleCells& rec_cells = in.recording;
  const std::vector<long>& cycles = rec_cells.cycle;
  NamedFit result{model.base(), rec_cells, {}, std::nullopt};
  // The training cells of the recording as `cells` aligns it, and their noise frame against
  // `given`: the simulation, or it with the other fitted effects applied (the joint fit).
  const auto training = [&](const CycleCells& cells, const SimulationModel& given) {
    const CellEstimate rec = recording_estimate(
        select_pads(select_cycles(cells, in.first_cycle, in.train_end), in.train_pads));
    return std::pair{rec.mean,
                     noise_frame(rec.variance, given.base(), in.index, in.bins, in.train_shift)};
  };
  const auto fit_on = [&](const CycleCells& cells, const Mechanism& m, const SimulationModel& given,
                          bool interval = true) {
    const auto [rec_train, train_frame] = training(cells, given);
    return fit_mechanism(m, given, in.index, rec_train, train_frame, interval);
  };
  const Mechanism* fitted = chosen.mechanism;
  MechanismFit fit = fit_on(rec_cells, *fitted, model);
  // The contest's secant at the one-step estimate is the first refinement.
  if (chosen.refined) {
    const Mechanism& library = *chosen.library;
    out.first_estimate = library.reported(fit_on(rec_cells, library, model, false).u);
    out.refinements = 1;
  }
  // A linear response from one perturbed run (or a first-order operator) is biased at an
  // estimate several steps away: fit again to the secant through runs at the estimate, and
  // again while the estimate leaves the secant's runs (the refinement says when it is there).
  for (int pass = out.refinements; in.input.refine && pass < in.settings.refinements; ++pass) {
    // A DEM mechanism's signature, and every refinement, is the secant through runs at its
    // step: within a tenth of that step of the estimate, they are at the estimate already.
    const bool secant = pass > 0 || needs_simulation(fitted->kind());
    if (fit.u == 0.0 ||
        (secant && std::abs(fit.u - fitted->step()) < 0.1 * std::abs(fitted->step())))
      break;
    std::unique_ptr<Mechanism> next = in.input.refine(*fitted, fitted->reported(fit.u));
    if (!next)
      break;
    if (pass == 0)
      out.first_estimate = fitted->reported(fit.u);
    refinements.push_back(std::move(next));
    fitted = refinements.back().get();
    fit = fit_on(rec_cells, *fitted, model);
    ++out.refinements;
  }
  // Step 1 put the recording's fundamental on the simulation's.  A mechanism that is
  // asymmetric in phase (hysteresis, creep, lag) moves the fundamental of both: align again on
  // the fitted simulation, and fit once more on the cells of that alignment.
  const analysis::CycleClock first = out.recording_clock;
  const auto keep_first_alignment = [&] {
    out.recording_clock = first;
    out.realignment = 0.0;
    result.cells = rec_cells;
  };
  const auto realign = [&](const std::vector<PadTraces>& fitted_seeds) {
    out.recording_clock =
        align_recording(in.input.recording, fitted_seeds, in.input.simulation_clock,
                        in.settings.discarded_cycles, in.settings.frequency_range);
    // The nearer of the two starts a whole cycle apart: the cycles keep their numbers.
    const double moved = (out.recording_clock.t_start - first.t_start) * first.frequency;
    out.recording_clock.t_start -= std::round(moved) / out.recording_clock.frequency;
    out.realignment = moved - std::round(moved);
    result.cells = cycle_cells(in.input.recording, out.recording_clock, in.bins);
    // The split into training and held-out cycles is the first alignment's: a realignment
    // that loses one of its cycles at the recording's ends is not taken.
    if (!std::includes(result.cells.cycle.begin(), result.cells.cycle.end(), cycles.begin(),
                       cycles.end()))
      keep_first_alignment();
  };
  realign(model.with(*fitted, fit.u).seeds());
  fit = fit_on(result.cells, *fitted, model);
  widen_for_signature_noise(
      fit, *fitted, [&](const Mechanism& m) { return fit_on(result.cells, m, model, false).u; });
  const auto holds_today = [](const MechanismFit& f) { return f.low <= 0.0 && 0.0 <= f.high; };
  const auto interval = [](const Mechanism& m, const MechanismFit& f) {
    const double lo = m.reported(f.low), hi = m.reported(f.high);
    return std::pair{std::min(lo, hi), std::max(lo, hi)};
  };
  if (holds_today(fit)) {
    const auto [lo, hi] = interval(*fitted, fit);
    result.dismissed = DismissedFit{
        fitted->name(),       fitted->parameter(), fitted->unit(), fitted->reported(fit.u), lo, hi,
        fitted->reported(0.0)};
    keep_first_alignment();
    result.after = model.base();
    return result;
  }
  const auto report = [&](const MechanismFit& f) {
    out.estimate = fitted->reported(f.u);
    std::tie(out.ci_low, out.ci_high) = interval(*fitted, f);
    out.signature_sd = std::abs(fitted->reported(f.u + f.signature_sd) - fitted->reported(f.u));
  };
  report(fit);
  out.signature_reliability = fit.signature_reliability;
  out.parameter = fitted->parameter();
  out.unit = fitted->unit();
  // The best was fitted as if alone, and absorbed some of its partners: each partner found
  // in what the fitted ones leave is fitted with them, each given the others, then aligned
  // again on the simulation with all (as for one) and fitted once more.  A partner whose
  // joint fit holds today's model for one of them is only reported, and the search ends.
  std::vector<Effect> joint{{fitted, fit.u}};
  CellEstimate after = model.cells(fitted, fit.u);
  for (int k = 0; k < in.settings.partners; ++k) {
    Besides found =
        besides_the_fitted(candidates, joint, model, after, in.all, in.frame, result.cells,
                           recording_estimate(result.cells), in.settings.alpha);
    if (found.mechanism.empty())
      break;
    const auto partner = std::find_if(candidates.begin(), candidates.end(), [&](const auto& c) {
      return c.mechanism->name() == found.mechanism;
    });
    std::vector<const Mechanism*> members;
    std::vector<double> start;
    for (const Effect& e : joint)
      members.push_back(e.mechanism), start.push_back(e.u);
    members.push_back(partner->mechanism);
    start.push_back(0.0);
    out.besides.push_back(found);
    const auto fit_jointly_on = [&](const CycleCells& cells, const std::vector<double>& from) {
      return fit_jointly(
          members, from, model,
          [&](const Mechanism& m, const SimulationModel& given, bool interval) {
            return fit_on(cells, m, given, interval);
          },
          [&](const Mechanism& m, const SimulationModel& given) {
            const ProjectedFrame f = training(cells, given).second;
            return Eigen::VectorXd(projected_change(m, given, in.index, f, m.step()) / m.step());
          });
    };
    const auto effects = [&](const JointFit& j) {
      std::vector<Effect> e;
      for (std::size_t i = 0; i < members.size(); ++i)
        e.push_back({members[i], j.fits[i].u});
      return e;
    };
    const CycleCells cells_without = result.cells;
    const analysis::CycleClock clock_without = out.recording_clock;
    const double realignment_without = out.realignment;
    JointFit all_fits = fit_jointly_on(result.cells, start);
    realign(jointly_applied(effects(all_fits), model).seeds());
    std::vector<double> from;
    for (const MechanismFit& f : all_fits.fits)
      from.push_back(f.u);
    all_fits = fit_jointly_on(result.cells, from);
    if (std::any_of(all_fits.fits.begin(), all_fits.fits.end(), holds_today)) {
      result.cells = cells_without;
      out.recording_clock = clock_without;
      out.realignment = realignment_without;
      break;
    }
    result.without.push_back({cells_without, std::move(after)});
    report(all_fits.fits[0]);
    for (std::size_t i = 1; i < members.size(); ++i) {
      Besides& b = out.besides[i - 1];
      b.fitted = true;
      b.parameter = members[i]->parameter();
      b.unit = members[i]->unit();
      b.estimate = members[i]->reported(all_fits.fits[i].u);
      std::tie(b.ci_low, b.ci_high) = interval(*members[i], all_fits.fits[i]);
      b.collinearity = all_fits.collinearity[i];
    }
    joint = effects(all_fits);
    after = jointly_applied(joint, model).base();
  }
  result.after = std::move(after);
  return result;
}

} // namespace beltsim::diagnosis
