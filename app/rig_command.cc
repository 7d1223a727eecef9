#include "app/rig_command.h"

#include "app/input_error.h"
#include "app/world_decomposition.h"
#include "dem/sensors/contact_monitor.h"
#include "dem/system/interrupt.h"
#include "dem/system/restart.h"
#include "output/atomic_file.h"
#include "output/dem_snapshots.h"
#include "output/hdf5_file.h"
#include "output/plot_script.h"
#include "output/sensor_series.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>

namespace beltsim::app {
namespace {

// "left bottom" -> "left_bottom": HDF5 and JSON keys without spaces.
std::string key(std::string name)
{
  for (char& c : name)
    if (c == ' ')
      c = '_';
  return name;
}

// The simulation's measurements as the plain data the reduction takes.
rig::RigRecording recording(const rig::RigSimulation& sim)
{
  const rig::RigSettings& s = sim.settings();
  rig::RigRecording r;
  for (std::size_t k = 0; k < sim.pads().size(); ++k) {
    dem::TimeSeries series = sim.pad_series(k);
    r.pads.push_back({sim.pads()[k].name, std::move(series.time), std::move(series.value)});
  }
  r.sample_interval = s.pads.sample_interval;
  r.profiles.distance = sim.profile(trough::Panel::left_wing)->bin_centres();
  r.profiles.left_closed = sim.profile_pressure(trough::Panel::left_wing, 0);
  r.profiles.left_open = sim.profile_pressure(trough::Panel::left_wing, 1);
  r.profiles.right_closed = sim.profile_pressure(trough::Panel::right_wing, 0);
  r.profiles.right_open = sim.profile_pressure(trough::Panel::right_wing, 1);
  r.clock = sim.clock();
  r.open = {s.measurement.open_phase, s.measurement.phase_half_width};
  r.closed = {s.measurement.closed_phase, s.measurement.phase_half_width};
  r.loaded_length = s.geometry.trough.loaded_wing_length;
  return r;
}

} // namespace

void RigCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  RigCase::declare(prm);
  SnapshotParameters::declare(prm);
}

void RigCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  case_.parse(prm);
  snapshots_.parse(prm);
  try {
    kh_ = kh_pressures(case_.material.bulk_density);
  } catch (const std::invalid_argument& error) {
    throw InputError("trough/material: " + std::string(error.what()));
  }
}

theory::WedgePadPressures RigCommand::kh_pressures(double bulk_density) const
{
  // The wedge of the same material on the same side, as `beltsim theory` computes it.
  return theory::wedge_pad_pressures(
      case_.trough,
      {case_.material.internal_friction_angle, case_.material.wall_friction_angle, bulk_density},
      case_.pads.length);
}

nlohmann::json RigCommand::run(const RunContext& context)
{
  // Held to the end: Ctrl-C stops the simulation, never the writing of what it measured.
  dem::InterruptGuard interrupt;
  std::ostream quiet(nullptr); // discards: only rank 0 prints
  simulate(context, context.rank == 0 ? std::cerr : quiet);
  const Summary summary = summarise(context);
  if (context.rank == 0) {
    report(summary);
    write(context, summary);
  }
  return summary.json;
}

void RigCommand::simulate(const RunContext& context, std::ostream& log)
{
  threads_ = case_.dem.apply_threads();
  sizes_ = dem::make_size_distribution(case_.material.size_distribution);
  sim_ = std::make_unique<rig::RigSimulation>(case_.rig.settings, case_.dem.settings,
                                              rig_materials(case_.material), *sizes_,
                                              case_.rig.make_motion(), &log);
  rig::RigSimulation& sim = *sim_;
  sim.distribute(world_decomposition(context));
  if (snapshots_.snapshot_interval > 0.0)
    sim.dem().add_sensor(
        std::make_unique<output::DemSnapshots>(context.output_dir, snapshots_.snapshot_interval));
  monitor_ =
      &sim.dem().add_sensor(std::make_unique<dem::ContactMonitor>(snapshots_.series_interval));
  log << "rig: " << case_.material.name << ", " << context.ranks << " ranks x " << threads_
      << " threads\n";
  // Every rank takes part (dem::write_restart gathers their particles); rank 0 writes the file.
  // A failure on one rank, rank 0's disk full, stops all (dem::agree_on_errors).
  const auto write_restart = [this, dir = context.output_dir, rank = context.rank] {
    dem::agree_on_errors(sim_->dem(), [&] {
      std::ostringstream state(std::ios::binary);
      sim_->write_restart(state);
      if (rank == 0)
        output::write_file_atomically(dir / "restart.bin", state.str());
    });
  };
  bool filled = true;
  if (case_.rig.restart_file.empty()) {
    filled = sim.fill();
  } else {
    // Every rank reads the file; one it does not fit is bad input on all of them alike.
    try {
      dem::agree_on_errors(sim.dem(), [&] {
        std::ifstream in(case_.rig.restart_file, std::ios::binary);
        if (!in)
          throw std::runtime_error("cannot open it");
        sim.read_restart(in);
      });
    } catch (const std::exception& error) {
      throw InputError("restart/file '" + case_.rig.restart_file + "': " + error.what());
    }
    log << "rig: continuing from " << case_.rig.restart_file << " at t = " << sim.dem().time()
        << " s, cycle " << sim.cycles_run() << "\n";
  }
  const trough::FillReport& fill = sim.fill_report();
  log << "rig: fill " << fill.particles << " particles (" << fill.generated << " generated, "
      << fill.removed_by_shaping << " shaped off, " << fill.lost << " spilled), " << fill.mass
      << " kg, bulk density " << fill.bulk_density << " kg/m^3, kinetic energy "
      << fill.kinetic_energy << " J, " << sim.fill_seconds() << " s\n";
  sim.set_checkpoint(case_.rig.checkpoint_cycles, write_restart);
  cycles_before_ = sim.cycles_run();
  finished_ = filled && sim.oscillate();
  if (!finished_)
    log << "rig: interrupted; writing what was measured and restart.bin\n";
  write_restart(); // to continue or extend the run (restart/file)
  if (!filled)
    throw std::runtime_error("rig: interrupted while filling; restart.bin holds the DEM state, "
                             "but a fill cannot be continued");
}

RigCommand::Summary RigCommand::summarise(const RunContext& context) const
{
  rig::RigSimulation& sim = *sim_;
  const dem::DemSystem::Totals totals = sim.dem().totals_over_ranks();
  const double dropped =
      sim.dem().sum_over_ranks(static_cast<double>(sim.dem().wall_contacts_dropped()));
  const trough::FillReport& fill = sim.fill_report();
  Summary out{rig::analyse_rig(recording(sim)), kh_pressures(fill.bulk_density), {}, {}};
  const rig::RigResults& results = out.results;
  out.findings = rig::paper_findings({results, out.kh_dem, case_.trough.loaded_wing_length,
                                      sim.motion().frequency(), case_.material.name});
  const analysis::ProfileSummary& open = results.profile.open_summary;
  const analysis::ProfileSummary& closed = results.profile.closed_summary;
  const double cycles_now = sim.cycles_run() - cycles_before_;
  const double cycle_seconds = cycles_now > 0.0 ? sim.oscillation_seconds() / cycles_now : 0.0;

  nlohmann::json pads = nlohmann::json::object();
  for (const rig::PadResult& p : results.pads)
    pads[key(p.name)] = {{"open_mean_Pa", p.open_mean},
                         {"closed_mean_Pa", p.closed_mean},
                         {"dominant_frequency_Hz", p.dominant_frequency}};
  nlohmann::json findings = nlohmann::json::array();
  for (const rig::Finding& f : out.findings)
    findings.push_back({{"name", f.name},
                        {"value", f.value},
                        {"low", f.low},
                        {"high", f.high},
                        {"unit", f.unit},
                        {"met", f.met()}});
  out.json = {
      {"material", case_.material.name},
      {"interrupted", !finished_},
      {"particles", fill.particles},
      {"fill_mass_kg", fill.mass},
      {"bulk_density", fill.bulk_density},
      {"particles_generated", fill.generated},
      {"particles_spilled", fill.lost},
      // Left the rig's box in the fill or the oscillation (never lost silently); the DEM counts
      // the particles shaped off the fill as removed too.
      {"particles_lost", totals.removed - fill.removed_by_shaping},
      {"particles_at_end", totals.particles},
      {"wall_contacts_dropped", static_cast<std::size_t>(dropped)},
      {"cycles_used", results.cycles_used},
      {"cycles_run", sim.cycles_run()},
      {"restarted_from", case_.rig.restart_file},
      {"open_max_pressure_Pa", open.max_pressure},
      {"closed_max_pressure_Pa", closed.max_pressure},
      {"open_mean_pressure_Pa", open.mean_pressure},
      {"closed_mean_pressure_Pa", closed.mean_pressure},
      {"open_peak_distance_m", open.peak_distance},
      {"closed_peak_distance_m", closed.peak_distance},
      {"closed_peak_fraction", closed.peak_fraction},
      {"kh_active_pressure_Pa", kh_.active},
      {"kh_passive_pressure_Pa", kh_.passive},
      {"kh_bulk_density", case_.material.bulk_density},
      // The same wedge with the bulk density the DEM fill reached: theory and DEM then carry
      // the same mass per trough length (docs/validation.md).
      {"kh_active_pressure_dem_density_Pa", out.kh_dem.active},
      {"kh_passive_pressure_dem_density_Pa", out.kh_dem.passive},
      {"fill_kinetic_energy_J", fill.kinetic_energy},
      {"profile_distance_m", results.profile.distance},
      {"open_profile_Pa", results.profile.open},
      {"closed_profile_Pa", results.profile.closed},
      {"pads", pads},
      {"findings", findings},
      {"threads", threads_},
      {"ranks", context.ranks},
      {"fill_seconds", sim.fill_seconds()},
      {"seconds_per_cycle", cycle_seconds},
  };
  return out;
}

void RigCommand::report(const Summary& summary) const
{
  const trough::FillReport& fill = sim_->fill_report();
  const rig::RigResults& results = summary.results;
  const analysis::ProfileSummary& open = results.profile.open_summary;
  const analysis::ProfileSummary& closed = results.profile.closed_summary;
  char line[160];
  std::printf("Rig: %s, %zu particles, bulk density %.0f kg/m^3, %d cycles averaged\n",
              case_.material.name.c_str(), fill.particles, fill.bulk_density, results.cycles_used);
  std::printf("  %-14s %12s %12s\n", "pad", "open [Pa]", "closed [Pa]");
  for (const rig::PadResult& p : results.pads) {
    std::snprintf(line, sizeof line, "  %-14s %12.0f %12.0f\n", p.name.c_str(), p.open_mean,
                  p.closed_mean);
    std::fputs(line, stdout);
  }
  std::printf("  %-14s %12.0f %12.0f   (Krause-Hettler active / passive, %.0f kg/m^3)\n",
              "KH wedge", kh_.active, kh_.passive, case_.material.bulk_density);
  std::printf("  %-14s %12.0f %12.0f   (the same at the DEM's %.0f kg/m^3)\n", "KH wedge",
              summary.kh_dem.active, summary.kh_dem.passive, fill.bulk_density);
  std::printf("  profile mean   %12.0f %12.0f\n  profile max    %12.0f %12.0f\n",
              open.mean_pressure, closed.mean_pressure, open.max_pressure, closed.max_pressure);
  std::printf("  closed peak at %.3f m from the junction (%.0f %% of the loaded side)\n",
              closed.peak_distance, 100.0 * closed.peak_fraction);
  std::printf("  distance [m]  open [Pa]  closed [Pa]\n");
  for (std::size_t b = 0; b < results.profile.distance.size(); ++b)
    if (results.profile.distance[b] < case_.trough.loaded_wing_length)
      std::printf("  %10.3f %10.0f %12.0f\n", results.profile.distance[b], results.profile.open[b],
                  results.profile.closed[b]);
  std::printf("  %-40s %10s %21s %-3s %s\n", "paper finding", "value", "paper's range", "", "met");
  for (const rig::Finding& f : summary.findings) {
    const char* unit = f.unit == "1" ? "" : f.unit.c_str();
    std::snprintf(line, sizeof line, "  %-40s %10.4g %10.4g - %-8.4g %-3s %s\n", f.name.c_str(),
                  f.value, f.low, f.high, unit, f.met() ? "yes" : "NO");
    std::fputs(line, stdout);
  }
  std::fflush(stdout);
}

void RigCommand::write(const RunContext& context, const Summary& summary) const
{
  const auto& dir = context.output_dir;
  const rig::RigResults& results = summary.results;
  const rig::SideAngle& motion = sim_->motion();
  // Pad pressure time series: CSV and HDF5.
  std::ostringstream csv;
  csv.precision(std::numeric_limits<double>::max_digits10); // the samples as computed
  csv << "time_s";
  for (const rig::PadResult& p : results.pads)
    csv << "," << key(p.name) << "_Pa";
  csv << "\n";
  const std::size_t n = results.pads.empty() ? 0 : results.pads.back().time.size();
  for (std::size_t i = 0; i < n; ++i) {
    csv << results.pads.front().time[i];
    for (const rig::PadResult& p : results.pads)
      csv << "," << p.pressure[i];
    csv << "\n";
  }
  output::write_file_atomically(dir / "pads.csv", csv.str());

  output::Hdf5File h5(dir / "rig.h5");
  for (const rig::PadResult& p : results.pads) {
    const std::string g = "/pads/" + key(p.name);
    h5.write(g + "/time", p.time, "s");
    h5.write(g + "/pressure", p.pressure, "Pa");
    h5.write(g + "/phase", p.trace.phase, "cycle");
    h5.write(g + "/phase_mean", p.trace.mean, "Pa");
    h5.write(g + "/phase_min", p.trace.min, "Pa");
    h5.write(g + "/phase_max", p.trace.max, "Pa");
  }
  const rig::ProfileResult& pr = results.profile;
  h5.write("/profile/distance", pr.distance, "m");
  h5.write("/profile/open", pr.open, "Pa");
  h5.write("/profile/closed", pr.closed, "Pa");
  h5.write("/profile/left_open", pr.left_open, "Pa");
  h5.write("/profile/left_closed", pr.left_closed, "Pa");
  h5.write("/profile/right_open", pr.right_open, "Pa");
  h5.write("/profile/right_closed", pr.right_closed, "Pa");
  // The side angle over one cycle, to read the phase convention off the plots.
  std::vector<double> phase, angle;
  for (int k = 0; k <= 100; ++k) {
    phase.push_back(k / 100.0);
    angle.push_back(motion.angle(k / 100.0 / motion.frequency()) * 180.0 / std::numbers::pi);
  }
  h5.write("/motion/phase", phase, "cycle");
  h5.write("/motion/side_angle", angle, "deg");
  output::write_sensor_series(h5, "/dem", *monitor_); // this run's part, fill included
  h5.set_attribute("/", "material", case_.material.name);
  h5.commit();

  output::write_file_atomically(dir / "summary.json", summary.json.dump(2) + "\n");
  output::run_plot_script(
      "plot_rig.py", {(dir / "rig.h5").string(), (dir / "summary.json").string(), dir.string()},
      {dir / "pad_traces.png", dir / "load_profiles.png"});
}

} // namespace beltsim::app
