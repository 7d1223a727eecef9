#include "app/span_command.h"

#include "app/input_error.h"
#include "app/parameters/fill_parameters.h"
#include "app/world_decomposition.h"
#include "dem/system/interrupt.h"
#include "dem/system/restart.h"
#include "output/atomic_file.h"
#include "output/dem_snapshots.h"
#include "output/hdf5_file.h"
#include "output/plot_script.h"
#include "output/vtu_file.h"
#include "theory/wedge_pad_pressures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

namespace beltsim::app {
namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;
constexpr double g = 9.81;
// DIN 22101's main resistance coefficient for a standard installation.
constexpr double din_f = 0.02;

double mean(const std::vector<double>& v)
{
  double s = 0.0;
  for (double x : v)
    s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Mean of both wings, bin by bin.
std::vector<double> both(const std::array<std::vector<double>, 2>& w)
{
  std::vector<double> out(w[0].size());
  for (std::size_t b = 0; b < out.size(); ++b)
    out[b] = 0.5 * (w[0][b] + w[1][b]);
  return out;
}

// Peak-to-peak amplitude of a profile's first harmonic along the span, 4 |sum v_b e^(-2 pi i b/n)|
// / n: the swing of a state that varies once per span, from every bin rather than from the two
// noisiest (max - min).  Its standard error is 2 sqrt(2 / n) of one bin's.
double first_harmonic_swing(const std::vector<double>& v)
{
  const double n = static_cast<double>(v.size());
  double re = 0.0, im = 0.0;
  for (std::size_t b = 0; b < v.size(); ++b) {
    re += v[b] * std::cos(2.0 * std::numbers::pi * b / n);
    im -= v[b] * std::sin(2.0 * std::numbers::pi * b / n);
  }
  return 4.0 * std::hypot(re, im) / n;
}

// Smoothed over three neighbouring bins, periodic: one bin of noise is not a state switch.
std::vector<double> smoothed(const std::vector<double>& v)
{
  const std::size_t n = v.size();
  std::vector<double> out(n);
  for (std::size_t b = 0; b < n; ++b)
    out[b] = (v[(b + n - 1) % n] + v[b] + v[(b + 1) % n]) / 3.0;
  return out;
}

// Where the bins turn from active (below the reference) to passive after the deepest active
// bin, as a fraction of the span; -1 unless the profile leaves the band reference +- band on
// both sides (within it the bins are the reference's state within noise).
double switch_fraction(const std::vector<double>& value, double reference, double band)
{
  const std::vector<double> s = smoothed(value);
  const std::size_t n = s.size();
  if (n == 0) // stopped before the first window
    return -1.0;
  const std::size_t low = std::min_element(s.begin(), s.end()) - s.begin();
  if (!(s[low] < reference - band) || !(*std::max_element(s.begin(), s.end()) > reference + band))
    return -1.0;
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t b = (low + k) % n, a = (b + n - 1) % n;
    if (s[a] < reference && s[b] >= reference) {
      const double t = (reference - s[a]) / (s[b] - s[a]);
      const double x = (static_cast<double>(a) + 0.5 + t) / static_cast<double>(n);
      return x - std::floor(x);
    }
  }
  return -1.0;
}

} // namespace

void SpanCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  TroughParameters::declare(prm);
  MaterialParameters::declare(prm);
  PadParameters::declare(prm);
  BeltParameters::declare(prm);
  CouplingParameters::declare(prm);
  FillParameters::declare(prm);
  DemParameters::declare(prm);
}

void SpanCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  trough_.parse(prm);
  material_.parse(prm);
  pads_.parse(prm);
  belt_.parse(prm, trough_);
  coupling_.parse(prm);
  fill_ = FillParameters::parse(prm);
  dem_.parse(prm);
  fill_.seed = dem_.seed;
  const fem::SpanLoad& load = belt_.span.load;
  if (load.line_load != 0.0 || load.wing_pressure != 0.0 || !belt_.pressure_field_file.empty())
    throw InputError("load/line load, load/wing pressure, load/pressure field file: the span's "
                     "material load is the DEM's bulk solid; leave them at 0 and empty");
  const trough::TroughSection& t = belt_.span.trough;
  if (t.top_half_width() > 0.5 * t.belt_width() + 1e-12 || !(t.loaded_wing_length > 0.0))
    throw InputError("trough/loaded wing length: the belt is too short for the cross-section");
  const auto sizes = dem::make_size_distribution(material_.size_distribution);
  const double d = sizes->max_diameter();
  if (t.length * coupling_.spans < 4.0 * d)
    throw InputError("span/idler spacing: " + std::to_string(t.length) +
                     " m is too short for the DEM's periodic box (at least 4 particle diameters)");
  dem_.check_time_step(materials(),
                       FillParameters::smallest_diameter(fill_, sizes->min_diameter()));
}

dem::MaterialTable SpanCommand::materials() const
{
  return dem::particles_and_walls(material_.particle_material(), material_.particle_pair(),
                                  {{"belt", material_.belt_pair()}});
}

nlohmann::json SpanCommand::run(const RunContext& context)
{
  dem::InterruptGuard interrupt;
  std::ostream quiet(nullptr); // discards: only rank 0 prints
  std::ostream& log = context.rank == 0 ? std::cerr : quiet;
  threads_ = dem_.apply_threads();
  ranks_ = context.ranks;
  const auto sizes = dem::make_size_distribution(material_.size_distribution);
  coupling::SpanSettings s;
  s.belt = belt_.span;
  s.spans = coupling_.spans;
  s.coupling = coupling_.coupling;
  s.fill = fill_;
  s.speed_ramp_time = coupling_.speed_ramp_time;
  s.bins = coupling_.bins;
  s.bins.across_length = s.belt.trough.wing_length;
  s.stress_width = coupling_.stress_width;
  s.probe_height = coupling_.probe_height;
  s.stress_sample_steps = coupling_.stress_sample_steps;
  s.pad_length = pads_.length;
  coupling::SpanSimulation sim(s, dem_.settings, materials(), *sizes,
                               context.rank == 0 ? &std::cerr : nullptr,
                               world_decomposition(context));
  log << "span: " << material_.name << ", a = " << s.belt.trough.length << " m x " << s.spans
      << ", v = " << s.belt.operation.speed << " m/s, T = " << s.belt.operation.tension << " N, "
      << context.ranks << " ranks x " << threads_ << " threads, window " << sim.window_steps()
      << " steps\n";
  // Every rank takes part (dem::write_restart gathers their particles); rank 0 writes the file.
  // A failure on one rank stops all (dem::agree_on_errors).
  const auto write_restart = [&sim, dir = context.output_dir, rank = context.rank] {
    dem::agree_on_errors(sim.dem(), [&] {
      std::ostringstream state(std::ios::binary);
      sim.write_restart(state);
      if (rank == 0)
        output::write_file_atomically(dir / "restart.bin", state.str());
    });
  };
  if (!coupling_.restart_file.empty()) {
    // Every rank reads the file; one it does not fit is bad input on all of them alike.
    try {
      dem::agree_on_errors(sim.dem(), [&] {
        std::ifstream in(coupling_.restart_file, std::ios::binary);
        if (!in)
          throw std::runtime_error("cannot open it");
        sim.read_restart(in);
      });
    } catch (const std::exception& error) {
      throw InputError("restart/file '" + coupling_.restart_file + "': " + error.what());
    }
    log << "span: continuing from " << coupling_.restart_file << " at iteration "
        << sim.results().iterations + 1 << "\n";
  }
  sim.set_checkpoint(write_restart);
  const bool finished = sim.run();
  if (sim.iterating())
    write_restart(); // to continue or extend the run (restart/file)
  else if (!finished && !sim.iterating())
    log << "span: interrupted before the coupling iterations; no restart file (a fill cannot be "
           "continued)\n";
  const coupling::SpanResults& r = sim.results();
  log << "span: fill " << r.fill.particles << " particles, " << r.fill.mass << " kg, bulk density "
      << r.fill.bulk_density << " kg/m^3\n";
  const nlohmann::json summary = summarise(sim, finished);
  write(context, sim, summary);
  return summary;
}

nlohmann::json SpanCommand::summarise(const coupling::SpanSimulation& sim, bool finished) const
{
  const coupling::SpanResults& r = sim.results();
  const coupling::SpanProfiles& p = r.profiles;
  const coupling::SpanSettings& s = sim.settings();
  const double a = s.belt.trough.length, v = s.belt.operation.speed;
  const std::vector<double> pressure = both(p.wing_pressure), k = both(p.lateral_ratio);
  const double k_rigid = 0.5 * (p.rigid_lateral_ratio[0] + p.rigid_lateral_ratio[1]);
  const double p_mean = mean(pressure);
  // Of the mean of both wings, smoothed over three bins.
  const double k_error =
      0.5 * std::hypot(p.lateral_ratio_error[0], p.lateral_ratio_error[1]) / std::sqrt(3.0);
  const double p_error =
      0.5 * std::hypot(p.wing_pressure_error[0], p.wing_pressure_error[1]) / std::sqrt(3.0);
  const double p_min = pressure.empty() ? 0.0 : *std::min_element(pressure.begin(), pressure.end());
  const double p_max = pressure.empty() ? 0.0 : *std::max_element(pressure.begin(), pressure.end());
  const double sag = p.centre_sag.empty() ? 0.0 : p.centre_sag[p.centre_sag.size() / 2];
  double rotation = 0.0;
  for (double w : p.wing_rotation)
    rotation = std::max(rotation, w * degrees_per_radian);
  // Roll loads: what the material adds to each roll, against VDI 2341's centre share.
  double centre_share = 0.0;
  if (r.roll_forces.size() == 3) {
    const double beta = s.belt.trough.wing_angle;
    double added_vertical = r.roll_forces[0] - r.empty_roll_forces[0];
    for (int k2 : {1, 2})
      added_vertical += (r.roll_forces[k2] - r.empty_roll_forces[k2]) * std::cos(beta);
    centre_share = (r.roll_forces[0] - r.empty_roll_forces[0]) / added_vertical;
  }
  const double spans = s.spans;
  // DIN 22101: F_H = f L g (q_RO + q_B + q_G) for the carrying run of one span.
  const double q_b =
      s.belt.material.density * s.belt.material.thickness * s.belt.trough.belt_width();
  const double q_g = r.fill.mass / (a * spans);
  const double din = din_f * a * g * (coupling_.idler_rotating_mass / a + q_b + q_g);
  // The wedge at Table 1's angle, and at the DEM material's own (where measured).
  const auto wedge = [&](double phi) {
    return theory::wedge_pad_pressures(
        sim.top_face(), {phi, material_.wall_friction_angle, r.fill.bulk_density}, pads_.length);
  };
  const theory::WedgePadPressures kh = wedge(material_.internal_friction_angle);
  const double phi_dem = material_.dem_internal_friction_angle;
  const theory::WedgePadPressures kh_dem =
      phi_dem > 0.0 ? wedge(phi_dem) : theory::WedgePadPressures{};

  nlohmann::json span_profiles = nlohmann::json::array();
  for (std::size_t k = 0; k < p.span_wing_pressure.size(); ++k)
    span_profiles.push_back({{"wing_pressure_Pa", both(p.span_wing_pressure[k])},
                             {"lateral_ratio", both(p.span_lateral_ratio[k])}});

  nlohmann::json history = nlohmann::json::array();
  for (const coupling::IterationRecord& h : r.history)
    history.push_back({{"iteration", h.iteration},
                       {"displacement_change", h.displacement_change},
                       {"displacement_noise", h.displacement_noise},
                       {"load_change", h.load_change},
                       {"load_noise", h.load_noise},
                       {"relaxation", h.relaxation},
                       {"midspan_sag_m", h.midspan_sag},
                       {"dem_s", h.dem_seconds},
                       {"fe_s", h.fe_seconds}});
  // Over the ranks (collective: every rank summarises).
  const auto dropped = static_cast<std::size_t>(
      sim.dem().sum_over_ranks(static_cast<double>(sim.dem().wall_contacts_dropped())));
  const char* mode = s.coupling.mode == coupling::CouplingMode::steady      ? "steady"
                     : s.coupling.mode == coupling::CouplingMode::staggered ? "staggered"
                                                                            : "rigid";
  return {
      {"material", material_.name},
      {"mode", mode},
      {"frame", s.coupling.frame == coupling::Frame::belt ? "belt" : "lab"},
      {"interrupted", !finished},
      {"converged", finished && r.converged},
      {"iterations", r.iterations},
      {"particles", r.fill.particles},
      {"fill_mass_kg", r.fill.mass},
      {"bulk_density", r.fill.bulk_density},
      {"particles_lost", r.particles_lost},
      {"particles_spilled_in_fill", r.fill.lost},
      {"wall_contacts_dropped", dropped},
      {"idler_spacing_m", a},
      {"spans", s.spans},
      {"belt_speed_m_s", v},
      {"tension_N", s.belt.operation.tension},
      {"switch_position_fraction", switch_fraction(k, k_rigid, 3.0 * k_error)},
      {"pressure_switch_position_fraction", switch_fraction(pressure, p_mean, 3.0 * p_error)},
      {"lateral_ratio_standard_error", k_error},
      {"lateral_ratio_swing", first_harmonic_swing(k)},
      {"lateral_ratio_swing_standard_error",
       2.0 * std::sqrt(3.0) * k_error * std::sqrt(2.0 / static_cast<double>(k.size()))},
      {"wing_pressure_standard_error_Pa", p_error},
      {"active_min_pressure_Pa", p_min},
      {"passive_max_pressure_Pa", p_max},
      {"mean_wing_pressure_Pa", p_mean},
      {"pressure_swing", p_mean > 0.0 ? (p_max - p_min) / p_mean : 0.0},
      {"rigid_lateral_ratio", k_rigid},
      {"kh_active_pressure_Pa", kh.active},
      {"kh_passive_pressure_Pa", kh.passive},
      {"dem_internal_friction_angle_deg", phi_dem * degrees_per_radian},
      {"kh_active_pressure_dem_phi_Pa", kh_dem.active},
      {"kh_passive_pressure_dem_phi_Pa", kh_dem.passive},
      {"midspan_sag_m", sag},
      {"max_wing_rotation_deg", rotation},
      {"flexure_resistance_N", r.flexure_energy},
      {"flexure_resistance_momentum_N", r.flexure_momentum},
      {"dissipation_N", r.dissipation},
      {"gravity_work_N", r.gravity_work},
      {"flexure_resistance_standard_error_N", r.flexure_energy_error},
      {"flexure_resistance_momentum_standard_error_N", r.flexure_momentum_error},
      {"dissipation_standard_error_N", r.dissipation_error},
      {"profile_x_m", p.x},
      {"wing_pressure_profile_Pa", pressure},
      {"lateral_ratio_profile", k},
      {"span_profiles", span_profiles},
      // Of one bin of one span's profile, the mean of both wings [Pa, -].
      {"span_profile_wing_pressure_standard_error_Pa",
       0.5 * std::hypot(p.span_wing_pressure_error[0], p.span_wing_pressure_error[1])},
      {"span_profile_lateral_ratio_standard_error",
       0.5 * std::hypot(p.span_lateral_ratio_error[0], p.span_lateral_ratio_error[1])},
      {"flexure_resistance_N_per_m", r.flexure_energy / a},
      {"net_longitudinal_force_N", r.net_longitudinal_force},
      {"din22101_main_resistance_N", din},
      {"material_weight_N", r.material_weight},
      {"belt_vertical_load_N", r.belt_vertical_load},
      {"roll_forces_N", r.roll_forces},
      {"empty_roll_forces_N", r.empty_roll_forces},
      {"centre_roll_share", centre_share},
      {"vdi2341_centre_roll_share", 0.5 + 0.005 * s.belt.trough.wing_angle * degrees_per_radian},
      {"history", history},
      {"threads", threads_},
      {"ranks", ranks_},
      {"neighbour_rebuilds", sim.dem().neighbour_rebuilds()},
      {"dem_steps", sim.dem().step_count()},
      {"dem_s", r.dem_seconds},
      {"fe_s", r.fe_seconds},
      {"coupling_s", r.coupling_seconds},
  };
}

void SpanCommand::write(const RunContext& context, coupling::SpanSimulation& sim,
                        const nlohmann::json& summary) const
{
  const auto& dir = context.output_dir;
  const coupling::SpanResults& r = sim.results();
  const coupling::SpanProfiles& p = r.profiles;
  // ParaView: the DEM particles and belt wall at the last step, and the particles with the K of
  // their bin and side (Point Gaussian by radius); on ranks the particles one piece per rank.
  dem::DemSystem& dem = sim.dem();
  const dem::SensorContext now = dem.sensor_context();
  output::DemSnapshots snapshots(dir, 0.0);
  snapshots.write(now);
  output::VtuGrid grid = output::particle_grid(dem.particles());
  if (!p.x.empty()) { // a run stopped before its first window has no K
    output::VtuArray k{"K of bin and wing [-]", 1, {}};
    const double a = sim.settings().belt.trough.length;
    for (std::size_t i = 0; i < dem.particles().n_owned(); ++i) {
      const dem::Vec3& x = dem.particles().x[i];
      const std::size_t b =
          std::min(p.x.size() - 1, static_cast<std::size_t>(sim.motion().lab_x(x.x(), dem.time()) /
                                                            a * static_cast<double>(p.x.size())));
      k.values.push_back(p.lateral_ratio[x.y() < 0.0 ? 0 : 1][b]);
    }
    grid.point_data.push_back(std::move(k));
  }
  output::write_particle_pieces(dir, "span_particles", grid, now.decomposition);
  if (context.rank != 0)
    return;

  output::Hdf5File h5(dir / "span.h5");
  h5.write("/profiles/x", p.x, "m");
  for (int w = 0; w < 2; ++w) {
    const std::string side = w == 0 ? "left" : "right";
    h5.write("/profiles/" + side + "_wing_pressure", p.wing_pressure[w], "Pa");
    h5.write("/profiles/" + side + "_bottom_pad", p.bottom_pad[w], "Pa");
    h5.write("/profiles/" + side + "_top_pad", p.top_pad[w], "Pa");
    h5.write("/profiles/" + side + "_lateral_ratio", p.lateral_ratio[w], "-");
    h5.write("/profiles/" + side + "_rigid_lateral_ratio",
             std::vector<double>{p.rigid_lateral_ratio[w]}, "-");
    h5.write("/maps/" + side + "_wing_pressure", p.wing_pressure_map[w], p.x.size(),
             p.pressure_across.size(), "Pa");
  }
  h5.write("/maps/distance_up_wing", p.pressure_across, "m");
  // Each span of the box on its own: [span * along + bin].
  for (int w = 0; w < 2; ++w) {
    const std::string side = w == 0 ? "left" : "right";
    std::vector<double> pressure, ratio;
    for (std::size_t k = 0; k < p.span_wing_pressure.size(); ++k) {
      pressure.insert(pressure.end(), p.span_wing_pressure[k][w].begin(),
                      p.span_wing_pressure[k][w].end());
      ratio.insert(ratio.end(), p.span_lateral_ratio[k][w].begin(),
                   p.span_lateral_ratio[k][w].end());
    }
    h5.write("/spans/" + side + "_wing_pressure", pressure, p.span_wing_pressure.size(), p.x.size(),
             "Pa");
    h5.write("/spans/" + side + "_lateral_ratio", ratio, p.span_lateral_ratio.size(), p.x.size(),
             "-");
  }
  h5.write("/belt/x", p.belt_x, "m");
  h5.write("/belt/centre_sag", p.centre_sag, "m");
  std::vector<double> rotation_deg;
  for (double w : p.wing_rotation)
    rotation_deg.push_back(w * degrees_per_radian);
  h5.write("/belt/wing_rotation", rotation_deg, "deg");
  std::vector<double> it, du, dl, nu, nl, om;
  for (const auto& h : r.history) {
    it.push_back(h.iteration);
    du.push_back(h.displacement_change);
    dl.push_back(h.load_change);
    nu.push_back(h.displacement_noise);
    nl.push_back(h.load_noise);
    om.push_back(h.relaxation);
  }
  h5.write("/history/iteration", it, "-");
  h5.write("/history/displacement_change", du, "-");
  h5.write("/history/load_change", dl, "-");
  h5.write("/history/displacement_noise", nu, "-");
  h5.write("/history/load_noise", nl, "-");
  h5.write("/history/relaxation", om, "-");
  h5.commit();

  // ParaView: the FE belt.
  if (sim.settings().coupling.mode != coupling::CouplingMode::rigid)
    sim.belt().write_vtu(dir.string(), "belt");
  output::write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  output::run_plot_script(
      "plot_span.py", {(dir / "span.h5").string(), dir.string()},
      {dir / "span_states.png", dir / "span_belt.png", dir / "span_convergence.png"});

  char line[200];
  std::printf("Span: %s, a = %.2f m, %s coupling, %s after %d iterations\n",
              summary["material"].get<std::string>().c_str(), sim.settings().belt.trough.length,
              summary["mode"].get<std::string>().c_str(),
              summary["converged"].get<bool>() ? "converged" : "NOT converged", r.iterations);
  std::printf("  %-10s %12s %12s %10s %10s %10s\n", "x/a", "left [Pa]", "right [Pa]", "K left",
              "K right", "state");
  const double k_rigid = summary["rigid_lateral_ratio"].get<double>();
  const double k_error = summary["lateral_ratio_standard_error"].get<double>();
  for (std::size_t b = 0; b < p.x.size(); ++b) {
    const double k = 0.5 * (p.lateral_ratio[0][b] + p.lateral_ratio[1][b]);
    std::snprintf(line, sizeof line, "  %-10.3f %12.0f %12.0f %10.3f %10.3f %10s\n",
                  p.x[b] / sim.settings().belt.trough.length, p.wing_pressure[0][b],
                  p.wing_pressure[1][b], p.lateral_ratio[0][b], p.lateral_ratio[1][b],
                  k < k_rigid - 3.0 * k_error   ? "active"
                  : k > k_rigid + 3.0 * k_error ? "passive"
                                                : "-");
    std::fputs(line, stdout);
  }
  std::printf("  switch at %.2f a; mid-span sag %.2f mm; max opening %.3f deg\n",
              summary["switch_position_fraction"].get<double>(),
              1e3 * summary["midspan_sag_m"].get<double>(),
              summary["max_wing_rotation_deg"].get<double>());
  std::printf("  flexure resistance %.3f N (energy), %.3f N (momentum), dissipation %.3f N "
              "(gravity's share %.3f N); DIN 22101 F_H %.1f N per span\n",
              summary["flexure_resistance_N"].get<double>(),
              summary["flexure_resistance_momentum_N"].get<double>(),
              summary["dissipation_N"].get<double>(), summary["gravity_work_N"].get<double>(),
              summary["din22101_main_resistance_N"].get<double>());
  std::printf("  wing pressure: active minimum %.0f Pa, passive maximum %.0f Pa; wedge theory at "
              "Table 1's %.1f deg: active %.0f, passive %.0f Pa",
              summary["active_min_pressure_Pa"].get<double>(),
              summary["passive_max_pressure_Pa"].get<double>(),
              material_.internal_friction_angle * degrees_per_radian,
              summary["kh_active_pressure_Pa"].get<double>(),
              summary["kh_passive_pressure_Pa"].get<double>());
  if (material_.dem_internal_friction_angle > 0.0)
    std::printf("; at the DEM's own %.1f deg: active %.0f, passive %.0f Pa",
                material_.dem_internal_friction_angle * degrees_per_radian,
                summary["kh_active_pressure_dem_phi_Pa"].get<double>(),
                summary["kh_passive_pressure_dem_phi_Pa"].get<double>());
  std::printf("\n  vertical load on belt %.1f N, material weight %.1f N; particles lost %zu\n",
              r.belt_vertical_load, r.material_weight, r.particles_lost);
  std::fflush(stdout);
}

} // namespace beltsim::app
