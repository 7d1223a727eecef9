#include "app/diagnose_command.h"

#include "app/input_error.h"
#include "dem/system/interrupt.h"
#include "diagnosis/dem_mechanism.h"
#include "diagnosis/trace_mechanisms.h"
#include "output/atomic_file.h"
#include "output/plot_script.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

namespace beltsim::app {
namespace {

// The limit of `mechanism` among `limits`; NaN if it has none.
double limit_of(const std::vector<std::pair<std::string, double>>& limits,
                const std::string& mechanism)
{
  for (const auto& [name, l] : limits)
    if (name == mechanism)
      return l;
  return std::numeric_limits<double>::quiet_NaN();
}

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Packing seeds of the simulations: the case's seed and the ones after it.
std::uint64_t seed_of(const RigCase& c, int k)
{
  return c.dem.seed + static_cast<std::uint64_t>(k);
}

nlohmann::json finite_or_null(double v)
{
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// The pad x phase map of z as Markdown, |z| > 3 in bold.
std::string markdown_map(const diagnosis::Diagnosis& d, int bins)
{
  std::ostringstream md;
  md << "| pad |";
  for (int b = 0; b < bins; ++b)
    md << " " << static_cast<double>(b) / bins << " |";
  md << " drift |\n|---|";
  for (int b = 0; b <= bins; ++b)
    md << "---|";
  md << "\n";
  const std::size_t n_pads = d.traces.size();
  char cell[32];
  for (std::size_t p = 0; p < n_pads; ++p) {
    md << "| " << d.traces[p].pad << " |";
    for (int b = 0; b <= bins; ++b) {
      const double z = b < bins ? d.z[p * bins + b] : d.z[n_pads * bins + p];
      std::snprintf(cell, sizeof cell, std::abs(z) > 3.0 ? " **%.1f** |" : " %.1f |", z);
      md << cell;
    }
    md << "\n";
  }
  return md.str();
}

// The case's parameters as a .prm, without subsection diagnosis: what the runs depend on.
std::string without_diagnosis(dealii::ParameterHandler& prm)
{
  std::ostringstream all;
  prm.print_parameters(all, dealii::ParameterHandler::ShortPRM);
  std::istringstream lines(all.str());
  std::string out;
  int depth = 0, skipping_from = -1;
  for (std::string line; std::getline(lines, line);) {
    const std::size_t indent = std::min(line.find_first_not_of(' '), line.size());
    const std::string word = line.substr(indent);
    if (word.rfind("subsection ", 0) == 0) {
      if (skipping_from < 0 && depth == 0 && word == "subsection diagnosis")
        skipping_from = depth;
      ++depth;
    } else if (word == "end") {
      --depth;
      if (skipping_from == depth) {
        skipping_from = -1;
        continue;
      }
    }
    if (skipping_from < 0)
      out += line + "\n";
  }
  return out;
}

} // namespace

void DiagnoseCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  RigCase::declare(prm);
  DiagnosisParameters::declare(prm);
}

void DiagnoseCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  case_.parse(prm);
  case_.require_fill();
  frequency_ = case_.rig.make_motion()->frequency();
  diagnosis_.parse(prm, frequency_);
  for (diagnosis::MechanismKind k : diagnosis_.mechanisms)
    if (diagnosis::needs_simulation(k))
      with_mechanism(case_.material, k, diagnosis::dem_perturbation(k).step); // checks it
  case_text_ = without_diagnosis(prm);
}

nlohmann::json DiagnoseCommand::run(const RunContext& context)
{
  dem::InterruptGuard interrupt;
  start_ = now();
  rank_ = context.rank;
  ranks_ = context.ranks;
  batch_ = RigRunBatch(rank_, ranks_);
  // Without a cache of its own a diagnosis keeps its runs in its output folder: interrupted, the
  // same command again continues from them.
  const std::filesystem::path cache_dir =
      diagnosis_.run_cache.empty() ? context.output_dir / "runs" : diagnosis_.run_cache;
  cache_ = RigRunCache(cache_dir, case_text_, case_.dem.apply_threads());
  diagnosis::Diagnosis d;
  try {
    simulate();
    // Every rank holds every run and so reaches the same diagnosis (and the same refinement
    // runs, which it shares); rank 0 reports it.
    d = analyse();
  } catch (const dem::Interrupted&) {
    // The runs of finished batches, and those of the interrupted one that finished: all kept.
    const std::size_t kept =
        static_cast<std::size_t>(simulations_ + reused_) + batch_.finished_before_interrupt();
    const nlohmann::json stopped = {{"interrupted", true},
                                    {"runs_kept", kept},
                                    {"run_cache", cache_dir.string()},
                                    {"wall_s", now() - start_}};
    if (rank_ == 0) {
      std::cerr << "diagnose: interrupted after " << kept << " runs; they are in "
                << cache_dir.string() << ", and the same command with --set \"diagnosis/run "
                << "cache=" << cache_dir.string() << "\" continues from them\n";
      output::write_file_atomically(context.output_dir / "summary.json", stopped.dump(2) + "\n");
    }
    return stopped;
  }
  const nlohmann::json summary = summarise(d);
  if (rank_ == 0) {
    report(d);
    write(context, summary, d);
  }
  return summary;
}

void DiagnoseCommand::simulate()
{
  for (const recordings::PadRecording& r : diagnosis_.recordings)
    pads_.push_back(r.pad);
  cycles_ = diagnosis_.cycles_to_simulate(frequency_);
  packings_.resize(diagnosis_.seeds);
  for (int k = 0; k < diagnosis_.seeds; ++k)
    add_run(describe("seed " + std::to_string(seed_of(case_, k)) + ", filled"), &packings_[k],
            [this, k](std::string* keep) {
              return case_.run(seed_of(case_, k), case_.material, case_.dem.settings.time_step,
                               cycles_, pads_, label("base run " + std::to_string(k + 1)),
                               {nullptr, keep});
            });
  for (RigRun& run : batch_.run()) {
    clock_ = run.clock;
    base_.push_back(std::move(run.pads));
    count(run);
  }
  // One DEM parameter changed on the first seeds' packings: common random numbers.
  std::vector<diagnosis::MechanismKind> kinds;
  for (diagnosis::MechanismKind kind : diagnosis_.mechanisms) {
    if (!diagnosis::needs_simulation(kind))
      continue;
    const diagnosis::DemPerturbation p = diagnosis::dem_perturbation(kind);
    for (int k = 0; k < diagnosis_.signature_seeds; ++k) {
      add_run(describe_change(p.parameter, p.step, kind, k), nullptr,
              [this, kind, p, k](std::string*) {
                return case_.run(seed_of(case_, k), with_mechanism(case_.material, kind, p.step),
                                 case_.dem.settings.time_step, cycles_, pads_,
                                 label(p.parameter + " + " + std::to_string(p.step) + ", run " +
                                       std::to_string(k + 1)),
                                 packing_of(kind, k));
              });
      kinds.push_back(kind);
    }
  }
  std::vector<RigRun> runs = batch_.run();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    perturbed_[kinds[i]].push_back(std::move(runs[i].pads));
    count(runs[i]);
  }
}

void DiagnoseCommand::add_run(std::string description, std::string* keep, RigRunBatch::Run simulate)
{
  batch_.add([this, description = std::move(description), simulate = std::move(simulate)](
                 std::string* kept) { return cache_.run(description, kept, simulate); },
             keep);
}

void DiagnoseCommand::count(const RigRun& run)
{
  ++(run.reused ? reused_ : simulations_);
}

std::string DiagnoseCommand::describe(const std::string& run) const
{
  std::string pads;
  for (const std::string& p : pads_)
    pads += (pads.empty() ? "" : ", ") + p;
  return run + ", " + std::to_string(cycles_) + " cycles of " + pads;
}

std::string DiagnoseCommand::describe_change(const std::string& parameter, double change,
                                             diagnosis::MechanismKind kind, int seed) const
{
  char text[200];
  std::snprintf(text, sizeof text, "%s %+.17g, %s of seed %llu", parameter.c_str(), change,
                packing_of(kind, seed).from ? "the packing" : "filled",
                static_cast<unsigned long long>(seed_of(case_, seed)));
  return describe(text);
}

std::string DiagnoseCommand::label(const std::string& what) const
{
  return (ranks_ > 1 ? "rank " + std::to_string(rank_) + ": " : std::string()) +
         "diagnose: " + what;
}

PackingSource DiagnoseCommand::packing_of(diagnosis::MechanismKind kind, int seed) const
{
  // Other sizes are other particles: size_spread always fills again (from the same seed).
  if (kind == diagnosis::MechanismKind::size_spread ||
      (diagnosis_.poured_signatures && diagnosis::needs_simulation(kind)))
    return {};
  return {&packings_.at(seed), nullptr};
}

std::unique_ptr<diagnosis::Mechanism> DiagnoseCommand::refine(const diagnosis::Mechanism& chosen,
                                                              double value)
{
  using diagnosis::MechanismKind;
  const MechanismKind kind = chosen.kind();
  if (!diagnosis::needs_simulation(kind) && kind != MechanismKind::rig_compliance)
    return nullptr; // an operator that is exact on the traces
  const double reference = kind == MechanismKind::rig_compliance
                               ? case_.rig.drive.stroke
                               : mechanism_reference(case_.material, kind);
  const double change = value - reference;
  if (change == 0.0)
    return nullptr;
  diagnosis::DemPerturbation p{kind, chosen.parameter(), chosen.unit(), change};
  RigCase at_estimate = case_;
  if (kind == MechanismKind::rig_compliance) {
    at_estimate.rig.drive.stroke = reference + change;
    try {
      at_estimate.rig.make_motion();
    } catch (const std::invalid_argument& e) {
      std::cerr << "diagnose: the estimate is kept; the drive cannot run it: " << e.what() << "\n";
      return nullptr;
    }
  } else {
    at_estimate.material = with_mechanism(case_.material, kind, change);
  }
  char what[160];
  for (int k = 0; k < diagnosis_.signature_seeds; ++k) {
    std::snprintf(what, sizeof what, "refining, %s = %.6g %s, run %d", p.parameter.c_str(),
                  reference + p.step, p.unit.c_str(), k + 1);
    add_run(describe_change(p.parameter, p.step, kind, k), nullptr,
            [this, at_estimate, kind, k, text = std::string(what)](std::string*) {
              return at_estimate.run(seed_of(case_, k), at_estimate.material,
                                     case_.dem.settings.time_step, cycles_, pads_, label(text),
                                     packing_of(kind, k));
            });
  }
  std::vector<diagnosis::PadTraces> runs;
  for (RigRun& run : batch_.run()) {
    runs.push_back(std::move(run.pads));
    count(run);
  }
  return std::make_unique<diagnosis::DemMechanism>(p, reference, base_, std::move(runs));
}

diagnosis::Diagnosis DiagnoseCommand::analyse()
{
  const diagnosis::TraceContext context =
      diagnosis::trace_context(base_, clock_, case_.rig.drive.stroke);
  std::vector<std::unique_ptr<diagnosis::Mechanism>> library;
  for (diagnosis::MechanismKind kind : diagnosis_.mechanisms) {
    if (diagnosis::needs_simulation(kind))
      library.push_back(std::make_unique<diagnosis::DemMechanism>(
          diagnosis::dem_perturbation(kind), mechanism_reference(case_.material, kind), base_,
          perturbed_.at(kind)));
    else
      library.push_back(diagnosis::make_trace_mechanism(kind, context));
  }
  diagnosis::DiagnosisInput input;
  for (const recordings::PadRecording& r : diagnosis_.recordings) {
    input.pads.push_back(r.pad);
    input.recording.push_back({r.pad, r.time, r.pressure});
  }
  input.simulation = base_;
  input.simulation_clock = clock_;
  for (const auto& m : library)
    input.mechanisms.push_back(m.get());
  input.refine = [this](const diagnosis::Mechanism& chosen, double value) {
    return refine(chosen, value);
  };
  try {
    return diagnosis::diagnose(input, diagnosis_.settings);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("diagnosis: ") + e.what());
  }
}

nlohmann::json DiagnoseCommand::summarise(const diagnosis::Diagnosis& d) const
{
  nlohmann::json located = nlohmann::json::array();
  for (const diagnosis::LocatedWindow& w : d.located)
    located.push_back({{"pad", w.pad},
                       {"phase_start", w.phase_start},
                       {"phase_end", w.phase_end},
                       {"max_z", w.max_z},
                       {"kind", w.kind}});
  nlohmann::json ranking = nlohmann::json::array();
  for (const diagnosis::RankedMechanism& r : d.ranking)
    ranking.push_back({{"mechanism", r.mechanism},
                       {"lm", r.lm},
                       {"step_estimate", r.estimate},
                       {"contest_lm", finite_or_null(r.contest_lm)},
                       {"contest_step_estimate", finite_or_null(r.contest_estimate)}});
  const auto limits_of = [](const std::vector<std::pair<std::string, double>>& of) {
    nlohmann::json limits = nlohmann::json::object();
    for (const auto& [name, limit] : of)
      limits[name] = finite_or_null(limit);
    return limits;
  };
  nlohmann::json inseparable = nlohmann::json::array();
  for (const diagnosis::Inseparable& p : d.inseparable)
    inseparable.push_back(
        {{"a", p.a}, {"b", p.b}, {"cosine", p.cosine}, {"separating", p.separating}});
  nlohmann::json traces = nlohmann::json::array();
  for (const diagnosis::PadComparison& t : d.traces)
    traces.push_back({{"pad", t.pad},
                      {"phase", t.phase},
                      {"recording_Pa", t.recording},
                      {"before_Pa", t.before},
                      {"after_Pa", t.after}});
  const bool named = std::isfinite(d.estimate);
  nlohmann::json besides = nlohmann::json::array();
  for (const diagnosis::Besides& b : d.besides)
    besides.push_back({{"mechanism", b.mechanism},
                       {"lm", b.lm},
                       {"p_value", b.p_value},
                       {"step_estimate", b.step_estimate},
                       {"fitted", b.fitted},
                       {"parameter", b.fitted ? nlohmann::json(b.parameter) : nlohmann::json()},
                       {"estimate", finite_or_null(b.estimate)},
                       {"ci_low", finite_or_null(b.ci_low)},
                       {"ci_high", finite_or_null(b.ci_high)},
                       {"collinearity", finite_or_null(b.collinearity)},
                       {"heldout_rmse_without_Pa", finite_or_null(b.heldout_rmse_without)}});
  return {
      {"mismatch", d.mismatch},
      {"located", located},
      {"mechanism", d.mechanism},
      {"parameter", named ? nlohmann::json(d.parameter) : nlohmann::json(nullptr)},
      {"estimate", finite_or_null(d.estimate)},
      {"ci_low", finite_or_null(d.ci_low)},
      {"ci_high", finite_or_null(d.ci_high)},
      {"ranking", ranking},
      {"detection_limits", limits_of(d.detection_limits)},
      {"heldout_rmse_before_Pa", d.heldout_rmse_before},
      {"heldout_rmse_after_Pa", d.heldout_rmse_after},
      {"simulations", simulations_},
      {"reused_runs", reused_},
      {"wall_s", now() - start_},
      // Beyond the keys of issue 14:
      {"unit", named ? nlohmann::json(d.unit) : nlohmann::json(nullptr)},
      {"first_estimate", finite_or_null(d.first_estimate)},
      {"refinements", d.refinements},
      {"signature_sd", named ? nlohmann::json(d.signature_sd) : nlohmann::json(nullptr)},
      {"signature_reliability",
       named ? nlohmann::json(d.signature_reliability) : nlohmann::json(nullptr)},
      {"p_value", d.p_value},
      {"chi2", d.global.chi2},
      {"chi2_null_mean", d.global.null_mean},
      {"not_separable", inseparable},
      {"test_z", d.test_z},
      {"detection_limits_at_test", limits_of(d.detection_limits_at_test)},
      {"besides", besides},
      {"heldout_pad", d.heldout_pad},
      {"heldout_cycles_rmse_before_Pa", d.heldout_cycles_rmse_before},
      {"heldout_cycles_rmse_after_Pa", d.heldout_cycles_rmse_after},
      {"heldout_pad_rmse_before_Pa", d.heldout_pad_rmse_before},
      {"heldout_pad_rmse_after_Pa", d.heldout_pad_rmse_after},
      {"recording_frequency_Hz", d.recording_clock.frequency},
      {"realignment_cycles", d.realignment},
      {"cycles_used", d.cycles},
      {"seeds", diagnosis_.seeds},
      {"signature_seeds", diagnosis_.signature_seeds},
      {"ranks", ranks_},
      {"z", d.z},
      {"phase_bins", d.phase_bins},
      {"traces", traces},
      {"sentence", d.sentence},
  };
}

void DiagnoseCommand::report(const diagnosis::Diagnosis& d) const
{
  std::printf("Diagnosis: %d recorded cycles at %.4f Hz, %d simulations%s\n", d.cycles,
              d.recording_clock.frequency, simulations_,
              reused_ > 0 ? (", " + std::to_string(reused_) + " runs from the run cache").c_str()
                          : "");
  std::printf("  global test: chi^2 %.1f (%.1f expected), p = %.3g -> %s\n", d.global.chi2,
              d.global.null_mean, d.p_value, d.mismatch ? "mismatch" : "no mismatch");
  for (const diagnosis::LocatedWindow& w : d.located)
    std::printf("  %-13s phase %.2f-%.2f  z %6.1f  %s\n", w.pad.c_str(), w.phase_start, w.phase_end,
                w.max_z, w.kind.c_str());
  char at_test[32];
  std::snprintf(at_test, sizeof at_test, "at |z| %.1f", d.test_z);
  std::printf("  %-20s %10s %10s %14s %14s\n", "mechanism", "LM", "contest", "limit", at_test);
  for (const diagnosis::RankedMechanism& r : d.ranking) {
    char contest[32] = "-";
    if (std::isfinite(r.contest_lm))
      std::snprintf(contest, sizeof contest, "%.1f", r.contest_lm);
    std::printf("  %-20s %10.1f %10s %14.4g %14.4g\n", r.mechanism.c_str(), r.lm, contest,
                limit_of(d.detection_limits, r.mechanism),
                limit_of(d.detection_limits_at_test, r.mechanism));
  }
  std::printf("  %s\n", d.sentence.c_str());
  std::fflush(stdout);
}

void DiagnoseCommand::write(const RunContext& context, const nlohmann::json& summary,
                            const diagnosis::Diagnosis& d) const
{
  const auto& dir = context.output_dir;
  output::write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  std::ostringstream md;
  md << "# Diagnosis\n\n"
     << d.sentence << "\n\n## Where (z by pad and phase bin)\n\n"
     << markdown_map(d, d.phase_bins) << "\nGlobal test: chi^2 = " << d.global.chi2 << " ("
     << d.global.null_mean << " expected), p = " << d.p_value
     << ".\n\n## Ranking (score test)\n\nLM is the score of the library's signature; a "
        "contender's LM at its estimate, from runs there, ranks it. The detection limit is the "
        "smallest change that would show at |z| = 3; with "
     << d.cycles << " cycles one mechanism alone makes the global test reject at |z| = " << d.test_z
     << ".\n\n| mechanism | LM | LM at estimate | detection limit | limit at the test's "
        "|z| |\n|---|---|---|---|---|\n";
  for (const diagnosis::RankedMechanism& r : d.ranking) {
    md << "| " << r.mechanism << " | " << r.lm << " | ";
    if (std::isfinite(r.contest_lm))
      md << r.contest_lm;
    md << " | " << limit_of(d.detection_limits, r.mechanism) << " | "
       << limit_of(d.detection_limits_at_test, r.mechanism) << " |\n";
  }
  for (const diagnosis::Inseparable& p : d.inseparable)
    md << "\nNot separable: " << p.a << " and " << p.b << " (cosine " << p.cosine
       << "): " << p.separating << ".\n";
  md << "\n## Fit and validation\n\n";
  if (std::isfinite(d.estimate))
    md << d.mechanism << ": " << d.parameter << " = " << d.estimate << " " << d.unit << " (95 % CI "
       << d.ci_low << " to " << d.ci_high << ")"
       << (std::isfinite(d.first_estimate)
               ? ", refined " + std::to_string(d.refinements) +
                     (d.refinements == 1 ? " time" : " times") +
                     " with simulations at the estimate (the first was " +
                     std::to_string(d.first_estimate) + " " + d.unit + ")"
               : std::string())
       << "\n\n";
  if (std::isfinite(d.estimate) && d.signature_sd > 0.0)
    md << "The signature's runs are " << 100.0 * d.signature_reliability
       << " % signal (the fit corrects for their noise), and their noise spreads the estimate by "
       << d.signature_sd << " " << d.unit << " (a jackknife over them; in the CI).\n\n";
  for (const diagnosis::Besides& b : d.besides)
    if (b.fitted)
      md << "Besides it, fitted jointly (each given the others; collinearity " << b.collinearity
         << "): " << b.mechanism << ", " << b.parameter << " = " << b.estimate << " " << b.unit
         << " (95 % CI " << b.ci_low << " to " << b.ci_high
         << "). Without it the held-out RMSE would be " << b.heldout_rmse_without << " Pa.\n\n";
  md << "Held-out RMSE " << d.heldout_rmse_before << " Pa before, " << d.heldout_rmse_after
     << " Pa after (held-out cycles " << d.heldout_cycles_rmse_before << " -> "
     << d.heldout_cycles_rmse_after << " Pa; held-out pad " << d.heldout_pad << " "
     << d.heldout_pad_rmse_before << " -> " << d.heldout_pad_rmse_after
     << " Pa).\n\n![traces](diagnosis.png)\n";
  output::write_file_atomically(dir / "diagnosis.md", md.str());
  output::run_plot_script("plot_diagnosis.py",
                          {(dir / "summary.json").string(), (dir / "diagnosis.png").string()},
                          {dir / "diagnosis.png"});
}

} // namespace beltsim::app
