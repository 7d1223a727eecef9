#include "app/rig_case.h"

#include "analysis/series.h"
#include "app/input_error.h"
#include "app/parameters/fill_parameters.h"
#include "dem/core/binary_archive.h"
#include "dem/system/interrupt.h"
#include "recordings/pad_names.h"
#include "rig/rig_simulation.h"

#include <chrono>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>

namespace beltsim::app {
dem::MaterialTable rig_materials(const MaterialParameters& m)
{
  return rig::rig_material_table(m.particle_material(), m.particle_pair(), m.belt_pair(),
                                 m.end_wall_pair());
}

void RigCase::declare(dealii::ParameterHandler& prm)
{
  TroughParameters::declare(prm);
  MaterialParameters::declare(prm);
  PadParameters::declare(prm);
  RigParameters::declare(prm);
  DemParameters::declare(prm);
}

void RigCase::parse(dealii::ParameterHandler& prm)
{
  trough.parse(prm);
  material.parse(prm);
  pads.parse(prm);
  dem.parse(prm);
  rig.parse(prm, trough, pads.length);
  rig.settings.fill.seed = dem.seed;
  dem.check_time_step(rig_materials(material),
                      FillParameters::smallest_diameter(
                          rig.settings.fill,
                          dem::make_size_distribution(material.size_distribution)->min_diameter()));
}

void RigCase::require_fill() const
{
  if (!rig.restart_file.empty())
    throw InputError("restart/file: the runs of this command start from a fill, not from '" +
                     rig.restart_file + "'");
}

RigRun RigCase::run(std::uint64_t seed, const MaterialParameters& run_material, double time_step,
                    int cycles, const std::vector<std::string>& pad_names, const std::string& label,
                    PackingSource packing) const
{
  const auto start = std::chrono::steady_clock::now();
  rig::RigSettings settings = rig.settings;
  settings.fill.seed = seed;
  settings.measurement.cycles = cycles;
  dem::DemSettings numerics = dem.settings;
  numerics.time_step = time_step;
  const auto sizes = dem::make_size_distribution(run_material.size_distribution);
  rig::RigSimulation sim(settings, numerics, rig_materials(run_material), *sizes, rig.make_motion(),
                         &std::cerr);
  if (packing.from) {
    std::cerr << label << ": the packing of seed " << seed << ", " << cycles << " cycles\n";
    std::istringstream in(*packing.from, std::ios::binary);
    sim.read_restart(in);
  } else {
    std::cerr << label << ": seed " << seed << ", " << cycles << " cycles\n";
    if (!sim.fill())
      throw dem::Interrupted();
  }
  if (packing.keep) {
    std::ostringstream out(std::ios::binary);
    sim.write_restart(out);
    *packing.keep = std::move(out).str();
  }
  if (!sim.oscillate())
    throw dem::Interrupted();

  // Pad means over their sample interval, stamped at its middle, from the oscillation start.
  std::map<std::string, analysis::Series> single;
  for (std::size_t k = 0; k < sim.pads().size(); ++k) {
    const dem::TimeSeries& s = sim.pad_series(k);
    analysis::Series series{sim.pads()[k].name, {}, {}};
    for (std::size_t i = 0; i < s.time.size(); ++i)
      if (s.time[i] > sim.oscillation_start()) {
        series.time.push_back(s.time[i] - sim.oscillation_start());
        series.value.push_back(s.value[i]);
      }
    const std::string name = series.name;
    single[name] =
        analysis::at_interval_midpoints(std::move(series), settings.pads.sample_interval);
  }
  RigRun out;
  for (const std::string& pad : pad_names) {
    const std::vector<std::string> sides = recordings::pad_sides(pad);
    analysis::Series s = single.at(sides.front());
    if (sides.size() == 2)
      s = analysis::mean_of(s, single.at(sides.back()), pad);
    s.name = pad;
    out.pads.push_back(std::move(s));
  }
  analysis::CycleClock clock = sim.clock();
  clock.t_start = 0.0;
  out.clock = clock;
  out.particles = sim.fill_report().particles;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string rig_run_bytes(const RigRun& r, const std::string& packing)
{
  std::ostringstream out(std::ios::binary);
  dem::OutputArchive a(out);
  a.put<std::uint64_t>(r.pads.size());
  for (const analysis::Series& s : r.pads) {
    a.put_string(s.name);
    a.put_vector(s.time);
    a.put_vector(s.value);
  }
  a.put(r.clock.frequency);
  a.put(r.clock.t_start);
  a.put(r.clock.discard);
  a.put<std::uint64_t>(r.particles);
  a.put(r.seconds);
  a.put(r.reused);
  a.put_string(packing);
  return std::move(out).str();
}

RigRun rig_run_from_bytes(const std::string& bytes, std::string* packing)
{
  std::istringstream in(bytes, std::ios::binary);
  dem::InputArchive a(in);
  RigRun r;
  const auto pads = a.get<std::uint64_t>();
  if (pads > bytes.size())
    throw std::runtime_error("not a rig run: " + std::to_string(pads) + " pads");
  r.pads.resize(pads);
  for (analysis::Series& s : r.pads) {
    s.name = a.get_string();
    s.time = a.get_vector<double>();
    s.value = a.get_vector<double>();
  }
  r.clock.frequency = a.get<double>();
  r.clock.t_start = a.get<double>();
  r.clock.discard = a.get<double>();
  r.particles = a.get<std::uint64_t>();
  r.seconds = a.get<double>();
  r.reused = a.get<bool>();
  std::string kept = a.get_string();
  if (packing)
    *packing = std::move(kept);
  return r;
}

MaterialParameters with_mechanism(MaterialParameters m, diagnosis::MechanismKind kind,
                                  double change)
{
  using diagnosis::MechanismKind;
  switch (kind) {
  case MechanismKind::rolling_resistance:
    m.rolling_friction += change;
    return m;
  case MechanismKind::cohesion:
    m.cohesion_energy_density += change;
    return m;
  case MechanismKind::end_wall_friction:
    m.end_wall_friction += change;
    return m;
  case MechanismKind::belt_friction:
    m.wall_friction_angle += change * std::numbers::pi / 180.0;
    return m;
  case MechanismKind::size_spread: {
    if (m.size_distribution.kind != dem::SizeDistributionKind::monodisperse)
      throw InputError("size_spread perturbs one diameter; material/size distribution is not "
                       "monodisperse");
    const double d = m.size_distribution.diameter;
    m.size_distribution.kind = dem::SizeDistributionKind::uniform_diameter;
    m.size_distribution.d_min = d * (1.0 - change);
    m.size_distribution.d_max = d * (1.0 + change);
    return m;
  }
  default:
    throw InputError(std::string(diagnosis::mechanism_name(kind)) +
                     " acts on the traces, not on the material");
  }
}

double mechanism_reference(const MaterialParameters& m, diagnosis::MechanismKind kind)
{
  using diagnosis::MechanismKind;
  switch (kind) {
  case MechanismKind::rolling_resistance:
    return m.rolling_friction;
  case MechanismKind::cohesion:
    return m.cohesion_energy_density;
  case MechanismKind::end_wall_friction:
    return m.end_wall_friction;
  case MechanismKind::belt_friction:
    return m.wall_friction_angle * 180.0 / std::numbers::pi;
  case MechanismKind::size_spread:
    return 0.0;
  default:
    throw InputError(std::string(diagnosis::mechanism_name(kind)) +
                     " acts on the traces, not on the material");
  }
}

} // namespace beltsim::app
