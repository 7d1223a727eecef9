#include "app/synth_command.h"

#include "app/input_error.h"
#include "dem/system/interrupt.h"
#include "diagnosis/dem_mechanism.h"
#include "diagnosis/trace_mechanisms.h"
#include "output/atomic_file.h"
#include "recordings/pad_names.h"
#include "recordings/tekscan_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <random>

namespace beltsim::app {
namespace {

// The mean of the samples within each frame interval [k dt, (k + 1) dt).
std::vector<double> frame_means(const analysis::Series& s, double dt)
{
  std::vector<double> sum, count;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    const auto k = static_cast<std::size_t>(std::floor(s.time[i] / dt));
    if (k >= sum.size())
      sum.resize(k + 1, 0.0), count.resize(k + 1, 0.0);
    sum[k] += s.value[i];
    count[k] += 1.0;
  }
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < sum.size() && count[k] > 0.0; ++k) // the last may be partial
    out.push_back(sum[k] / count[k]);
  return out;
}

} // namespace

void SynthCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  RigCase::declare(prm);
  SynthParameters::declare(prm);
}

void SynthCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  case_.parse(prm);
  case_.require_fill();
  synth_.parse(prm, case_.rig.settings.pads.sample_interval);
  MaterialParameters material = case_.material;
  for (const SynthParameters::Effect& e : synth_.effects) {
    if (!e.size)
      continue;
    if (diagnosis::needs_simulation(e.kind)) {
      // Checks the material allows it.
      material = with_mechanism(material, e.kind, *e.size - mechanism_reference(material, e.kind));
      continue;
    }
    // Most operators' ranges do not depend on the simulated pressures: check those now, before
    // anything runs; saturation and the noise floor are pressures and wait for the truth run.
    const auto at = [&](double pressure) {
      diagnosis::TraceContext c;
      c.reference_pressure = c.peak_pressure = pressure;
      c.stroke = case_.rig.drive.stroke;
      return diagnosis::make_trace_mechanism(e.kind, c);
    };
    const auto one = at(1.0), two = at(2.0);
    if (one->reported(one->lower()) == two->reported(two->lower()) &&
        one->reported(one->upper()) == two->reported(two->upper()))
      coordinate_of(*one, *e.size);
  }
}

double SynthCommand::coordinate_of(const diagnosis::Mechanism& op, double value)
{
  // reported(u) is affine in u.
  const double r0 = op.reported(0.0), r1 = op.reported(1.0);
  const double u = (value - r0) / (r1 - r0);
  if (!(u >= op.lower() && u <= op.upper()))
    throw InputError("synth/effect size: " + std::to_string(value) + " lies outside " +
                     op.parameter() + " in [" + std::to_string(op.reported(op.lower())) + ", " +
                     std::to_string(op.reported(op.upper())) + "]");
  return u;
}

SynthCommand::Recording SynthCommand::record(const RigRun& truth,
                                             const std::vector<Operator>& operators,
                                             double full_scale) const
{
  diagnosis::PadTraces pads = truth.pads;
  for (const Operator& op : operators)
    pads = op.mechanism->apply(pads, 0, op.u);
  recordings::TekscanMovie movie;
  movie.saturation_pressure = full_scale;
  movie.noise_threshold = synth_.noise_threshold;
  const int n_sensels = synth_.rows * synth_.cols;
  Recording out;
  for (std::size_t p = 0; p < pads.size(); ++p) {
    // The same noise with and without the effect: one stream per pad from the noise seed.
    std::mt19937_64 rng(synth_.noise_seed * 1000003ULL + p);
    std::normal_distribution<double> normal;
    const std::vector<double> frames = frame_means(pads[p], synth_.frame_interval);
    const long n_cycles = truth.clock.cycle(frames.size() * synth_.frame_interval) + 2;
    std::vector<double> gain(n_cycles);
    for (double& g : gain)
      g = 1.0 + synth_.gain_jitter * normal(rng);
    std::vector<double> ar(n_sensels);
    for (double& a : ar)
      a = synth_.ar_noise * normal(rng);
    const double innovation = synth_.ar_noise * std::sqrt(1.0 - std::pow(synth_.ar_coefficient, 2));
    std::vector<std::vector<double>> sensels;
    std::vector<double> means;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const double t = (f + 0.5) * synth_.frame_interval;
      const double g = gain[std::max(0L, truth.clock.cycle(t))];
      std::vector<double> frame(n_sensels);
      double counts = 0.0;
      for (int s = 0; s < n_sensels; ++s) {
        ar[s] = synth_.ar_coefficient * ar[s] + innovation * normal(rng);
        frame[s] = g * frames[f] + ar[s] + synth_.white_noise * normal(rng);
        counts += recordings::tekscan_count(frame[s], movie);
      }
      means.push_back(counts / n_sensels * full_scale / 255.0);
      sensels.push_back(std::move(frame));
    }
    out.pad_means.push_back(std::move(means));
    out.sensels.push_back(std::move(sensels));
  }
  return out;
}

double SynthCommand::rmse_rise(const RigRun& truth, const RigRun& reference,
                               const std::vector<Operator>& operators, double full_scale) const
{
  // Against a run of the case as it is, frame by frame: the global RMSE a rig engineer comparing
  // simulation and recording computes, packing differences and DEM noise included.
  const auto rmse = [&](const Recording& r) {
    double sum = 0.0, n = 0.0;
    for (std::size_t p = 0; p < reference.pads.size(); ++p) {
      const std::vector<double> ref = frame_means(reference.pads[p], synth_.frame_interval);
      for (std::size_t f = 0; f < ref.size() && f < r.pad_means[p].size(); ++f, n += 1.0)
        sum += std::pow(r.pad_means[p][f] - ref[f], 2);
    }
    return std::sqrt(sum / n);
  };
  return rmse(record(truth, operators, full_scale)) / rmse(record(truth, {}, full_scale)) - 1.0;
}

nlohmann::json SynthCommand::run(const RunContext& context)
{
  dem::InterruptGuard interrupt;
  case_.dem.apply_threads();
  // The hidden truth: other packings, a finer step, and the DEM effects in the material itself.
  MaterialParameters material = case_.material;
  for (const SynthParameters::Effect& e : synth_.effects)
    if (diagnosis::needs_simulation(e.kind))
      material = with_mechanism(material, e.kind, *e.size - mechanism_reference(material, e.kind));
  const std::uint64_t seed = case_.dem.seed + synth_.seed_offset;
  const RigRun truth =
      case_.run(seed, material, case_.dem.settings.time_step * synth_.time_step_factor,
                case_.rig.settings.measurement.cycles, synth_.pads, "synth: hidden truth");
  double full_scale = synth_.full_scale;
  if (full_scale == 0.0)
    for (const analysis::Series& s : truth.pads)
      for (double v : s.value)
        full_scale = std::max(full_scale, 2.0 * v);

  // The sensor and rig-drive effects: their operators on the truth in the order of the rig, each
  // sized to its value or concealed alone.
  std::vector<std::unique_ptr<diagnosis::Mechanism>> kept;
  std::vector<Operator> operators;
  nlohmann::json effects = nlohmann::json::array();
  std::optional<RigRun> reference;
  std::string told;
  for (const SynthParameters::Effect& e : synth_.effects) {
    const std::string name(diagnosis::mechanism_name(e.kind));
    if (diagnosis::needs_simulation(e.kind)) {
      effects.push_back({{"effect", name},
                         {"parameter", diagnosis::dem_perturbation(e.kind).parameter},
                         {"value", *e.size},
                         {"rmse_increase", nullptr}});
      told += ", " + name + " " + std::to_string(*e.size);
      continue;
    }
    if (!reference)
      reference = case_.run(case_.dem.seed, case_.material, case_.dem.settings.time_step,
                            case_.rig.settings.measurement.cycles, synth_.pads,
                            "synth: the case as it is, for the RMSE");
    const diagnosis::Mechanism& op = *kept.emplace_back(diagnosis::make_trace_mechanism(
        e.kind, diagnosis::trace_context({truth.pads}, truth.clock, case_.rig.drive.stroke)));
    double u = 0.0;
    if (e.size) {
      u = coordinate_of(op, *e.size);
    } else {
      double lo = 0.0, hi = op.upper();
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        (rmse_rise(truth, *reference, {{&op, mid}}, full_scale) < synth_.concealed_rise ? lo : hi) =
            mid;
      }
      u = 0.5 * (lo + hi);
    }
    operators.push_back({&op, u});
    effects.push_back({{"effect", name},
                       {"parameter", op.parameter()},
                       {"value", op.reported(u)},
                       {"rmse_increase", rmse_rise(truth, *reference, {{&op, u}}, full_scale)}});
    told += ", " + op.parameter() + " = " + std::to_string(op.reported(u));
  }
  const Recording rec = record(truth, operators, full_scale);

  recordings::TekscanMovie movie;
  movie.rows = synth_.rows;
  movie.cols = synth_.cols;
  movie.row_spacing = case_.pads.length / synth_.rows;
  movie.col_spacing = case_.pads.length / synth_.cols;
  movie.seconds_per_frame = synth_.frame_interval;
  movie.saturation_pressure = full_scale;
  movie.noise_threshold = synth_.noise_threshold;
  nlohmann::json files = nlohmann::json::object();
  for (std::size_t p = 0; p < synth_.pads.size(); ++p) {
    movie.frames = rec.sensels[p];
    const std::string file = recordings::pad_file_key(synth_.pads[p]) + ".csv";
    output::write_file_atomically(context.output_dir / file, recordings::format_tekscan(movie));
    files[synth_.pads[p]] = (context.output_dir / file).string();
  }
  const std::optional<double> rise =
      reference ? std::optional(rmse_rise(truth, *reference, operators, full_scale)) : std::nullopt;
  std::printf("Synth: %s%s, %zu pads, %zu frames each, truth seed %llu, time step %.3g s\n",
              synth_.effects.empty() ? "no effect" : "hidden", told.c_str(), synth_.pads.size(),
              rec.sensels.empty() ? 0 : rec.sensels[0].size(),
              static_cast<unsigned long long>(seed),
              case_.dem.settings.time_step * synth_.time_step_factor);
  if (rise)
    std::printf("  global RMSE against the case as it is rises by %.1f %%\n", 100.0 * *rise);
  nlohmann::json summary = {
      {"effects", effects},
      {"rmse_increase", rise ? nlohmann::json(*rise) : nlohmann::json(nullptr)},
      {"truth_seed", seed},
      {"time_step", case_.dem.settings.time_step * synth_.time_step_factor},
      {"full_scale_Pa", full_scale},
      {"particles", truth.particles},
      {"simulations", reference ? 2 : 1},
      {"wall_s", truth.seconds + (reference ? reference->seconds : 0.0)},
      {"files", files}};
  output::write_file_atomically(context.output_dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

} // namespace beltsim::app
