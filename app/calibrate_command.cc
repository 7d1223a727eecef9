#include "app/calibrate_command.h"

#include "app/input_error.h"
#include "calibration/heap_slope.h"
#include "calibration/repose_calibration.h"
#include "calibration/two_target_calibration.h"
#include "output/atomic_file.h"
#include "output/plot_script.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

namespace beltsim::app {
namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

// Material ids of the test scenes.
constexpr calibration::LiftedCylinderMaterials scene_ids{0, 1, 2};
constexpr calibration::PeriodicShearMaterials shear_ids{};

// The two parameters of the two-target search, in the order of calibration::FrictionPair.
const std::array<std::string, 2> friction_entries{{"particle friction", "rolling friction"}};

// Writes summary.json into the run folder, then `script` draws `png` from it.
void write_summary_and_plot(const RunContext& context, const nlohmann::json& summary,
                            const std::string& script, const std::string& png)
{
  const auto path = context.output_dir / "summary.json";
  output::write_file_atomically(path, summary.dump(2) + "\n");
  output::run_plot_script(script, {path.string(), (context.output_dir / png).string()},
                          {context.output_dir / png});
}

// The material entry `name` ("rolling friction" or "particle friction") of `m`.
double& entry(MaterialParameters& m, const std::string& name)
{
  return name == "rolling friction" ? m.rolling_friction : m.particle_friction;
}

} // namespace

void CalibrateCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  MaterialParameters::declare(prm);
  DemParameters::declare(prm);
  CalibrationParameters::declare(prm);
  ShearParameters::declare(prm);
}

void CalibrateCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  material_.parse(prm);
  dem_.parse(prm);
  calibration_.parse(prm);
  shear_.parse(prm);
  const auto sizes = dem::make_size_distribution(material_.size_distribution);
  if (calibration_.internal_friction_target) {
    const auto& box = calibration_.friction_box;
    for (int k = 0; k < 2; ++k) {
      const double start = entry(material_, friction_entries[k]);
      if (start < box.lower[k] || start > box.upper[k])
        throw InputError("material/" + friction_entries[k] + " = " + std::to_string(start) +
                         " is the start value and must lie inside calibration/" +
                         friction_entries[k] + " range [" + std::to_string(box.lower[k]) + ", " +
                         std::to_string(box.upper[k]) + "]");
    }
    const double phi = material_.internal_friction_angle,
                 tolerance = calibration_.internal_friction_tolerance;
    if (phi - tolerance <= 0.0 || phi + tolerance >= 0.5 * std::numbers::pi)
      throw InputError(
          "material/internal friction angle = " + std::to_string(phi * degrees_per_radian) +
          " deg with calibration/internal "
          "friction tolerance = " +
          std::to_string(tolerance * degrees_per_radian) +
          " deg: the band must lie inside (0, 90) deg");
    shear_.check_cell_size(sizes->max_diameter());
  } else {
    const double start = entry(material_, calibration_.parameter);
    if (start < calibration_.lower_bound || start > calibration_.upper_bound)
      throw InputError("material/" + calibration_.parameter + " = " + std::to_string(start) +
                       " is the start value and must lie inside [calibration/lower bound, "
                       "calibration/upper bound]");
  }
  dem_.check_time_step(cylinder_materials(material_), sizes->min_diameter());
  if (calibration_.test.cylinder_diameter < 6 * sizes->max_diameter())
    throw InputError("calibration/cylinder diameter must be at least 6 particle diameters (" +
                     std::to_string(6 * sizes->max_diameter()) + " m)");
  prm_ = &prm;
}

MaterialParameters CalibrateCommand::trial_material(const MaterialValues& values) const
{
  MaterialParameters trial = material_;
  for (const auto& [name, value] : values)
    entry(trial, name) = value;
  return trial;
}

dem::MaterialTable CalibrateCommand::cylinder_materials(const MaterialParameters& m) const
{
  // The floor is as rough as the material itself; the tube is an end wall.  In the order of
  // calibration::LiftedCylinderMaterials.
  return dem::particles_and_walls(m.particle_material(), m.particle_pair(),
                                  {{"floor", m.particle_pair()}, {"tube", m.end_wall_pair()}});
}

calibration::LiftedCylinderResult
CalibrateCommand::measure_repose(const MaterialParameters& material) const
{
  calibration::LiftedCylinderSettings test = calibration_.test;
  test.seed = dem_.seed;
  return calibration::run_lifted_cylinder(test, dem_.settings, cylinder_materials(material),
                                          scene_ids, material_.size_distribution);
}

calibration::InternalFrictionResult
CalibrateCommand::measure_internal_friction(const MaterialParameters& material) const
{
  calibration::PeriodicShearSettings test = shear_.test;
  test.seed = dem_.seed;
  return calibration::measure_internal_friction(
      test, shear_.normal_stresses, dem_.settings,
      calibration::periodic_shear_materials(material.particle_material(), material.particle_pair()),
      shear_ids, material_.size_distribution);
}

std::string CalibrateCommand::calibrated_material_section(const MaterialValues& values) const
{
  prm_->enter_subsection("material");
  std::vector<std::pair<std::string, std::string>> originals;
  for (const auto& [name, value] : values) {
    originals.emplace_back(name, prm_->get(name));
    prm_->set(name, value);
  }
  prm_->leave_subsection();
  std::ostringstream all;
  prm_->print_parameters(all, dealii::ParameterHandler::ShortPRM);
  prm_->enter_subsection("material");
  for (const auto& [name, value] : originals)
    prm_->set(name, value);
  prm_->leave_subsection();

  // Keep only the `material` subsection (depth-counted, it has no nested ones).
  std::istringstream lines(all.str());
  std::string line, section;
  bool inside = false;
  while (std::getline(lines, line)) {
    if (line.rfind("subsection material", 0) == 0)
      inside = true;
    if (inside)
      section += line + "\n";
    if (inside && line.rfind("end", 0) == 0)
      break;
  }
  return section;
}

std::filesystem::path CalibrateCommand::write_material_file(const RunContext& context,
                                                            const std::string& header,
                                                            const MaterialValues& values) const
{
  const auto destination = calibration_.output_material_file.empty()
                               ? context.output_dir / "material_calibrated.prm"
                               : std::filesystem::path(calibration_.output_material_file);
  output::write_file_atomically(destination, header + calibrated_material_section(values));
  return destination;
}

nlohmann::json CalibrateCommand::run(const RunContext& context)
{
  return calibration_.internal_friction_target ? run_two_target_search(context)
                                               : run_repose_search(context);
}

nlohmann::json CalibrateCommand::run_repose_search(const RunContext& context)
{
  const int threads = dem_.apply_threads();
  std::size_t particles = 0;
  int trial_number = 0;
  const auto measure_angle = [&](double value) {
    ++trial_number;
    calibration::LiftedCylinderResult result;
    try {
      result = measure_repose(trial_material({{calibration_.parameter, value}}));
    } catch (const calibration::HeapTooFlat& e) {
      std::cerr << "calibrate: trial " << trial_number << ": " << calibration_.parameter << " = "
                << value << " failed: " << e.what() << "; the search goes on\n";
      throw;
    }
    particles = result.particles;
    std::cerr << "calibrate: trial " << trial_number << ": " << calibration_.parameter << " = "
              << value << " -> angle of repose " << result.slope.angle * degrees_per_radian
              << " deg (" << result.particles << " particles, " << result.removed
              << " rolled away, " << result.wall_seconds << " s)\n";
    return result.slope.angle;
  };
  const double start = entry(material_, calibration_.parameter);
  const auto result = calibration::calibrate_repose_angle(
      {material_.repose_angle_min, material_.repose_angle_max}, start, calibration_.lower_bound,
      calibration_.upper_bound, calibration_.max_trials, measure_angle);

  const double angle_deg = result.best.angle * degrees_per_radian;
  std::ostringstream material_file;
  material_file << "# Calibrated by `beltsim calibrate` (lifted cylinder, docs/calibration.md):\n"
                << "#   " << calibration_.parameter << " = " << result.best.value
                << " gives an angle of repose of " << angle_deg << " deg; target "
                << material_.repose_angle_min * degrees_per_radian << "-"
                << material_.repose_angle_max * degrees_per_radian << " deg; "
                << (result.converged ? "converged" : "NOT converged: " + result.message) << ".\n"
                << "#   trials (" << calibration_.parameter << " -> deg):";
  nlohmann::json trials = nlohmann::json::array();
  std::ostringstream csv;
  csv << "value,angle_deg,failed\n";
  for (const auto& t : result.trials) {
    if (t.failed)
      material_file << " " << t.value << " -> failed (heap too flat to fit);";
    else
      material_file << " " << t.value << " -> " << t.angle * degrees_per_radian << ";";
    nlohmann::json trial = {
        {"value", t.value}, {"angle_deg", t.angle * degrees_per_radian}, {"failed", t.failed}};
    if (t.failed)
      trial["note"] = t.note;
    trials.push_back(trial);
    csv << t.value << "," << t.angle * degrees_per_radian << "," << (t.failed ? 1 : 0) << "\n";
  }
  material_file << "\n";
  const auto destination = write_material_file(context, material_file.str(),
                                               {{calibration_.parameter, result.best.value}});
  output::write_file_atomically(context.output_dir / "trials.csv", csv.str());

  nlohmann::json summary = {{"material", material_.name},
                            {"parameter", calibration_.parameter},
                            {"value", result.best.value},
                            {"angle_of_repose_deg", angle_deg},
                            {"target_min_deg", material_.repose_angle_min * degrees_per_radian},
                            {"target_max_deg", material_.repose_angle_max * degrees_per_radian},
                            {"converged", result.converged},
                            {"message", result.message},
                            {"trials", trials},
                            {"particles", particles},
                            {"threads", threads},
                            {"ranks", context.ranks},
                            {"material_file", destination.string()}};
  write_summary_and_plot(context, summary, "plot_calibration.py", "calibration.png");

  std::printf("Angle-of-repose calibration: %s\n  %s = %.4g -> %.2f deg (target %.1f-%.1f deg), "
              "%s after %zu trials\n  material file: %s\n",
              material_.name.c_str(), calibration_.parameter.c_str(), result.best.value, angle_deg,
              material_.repose_angle_min * degrees_per_radian,
              material_.repose_angle_max * degrees_per_radian,
              result.converged ? "converged" : "NOT converged", result.trials.size(),
              destination.c_str());
  if (!result.converged)
    throw std::runtime_error("calibration did not converge: " + result.message +
                             " (outputs written to " + context.output_dir.string() + ")");
  return summary;
}

nlohmann::json CalibrateCommand::run_two_target_search(const RunContext& context)
{
  const int threads = dem_.apply_threads();
  std::size_t cylinder_particles = 0, shear_particles = 0;
  int trial_number = 0;
  const auto measure_both = [&](const calibration::FrictionPair& value) {
    ++trial_number;
    const MaterialParameters material =
        trial_material({{friction_entries[0], value[0]}, {friction_entries[1], value[1]}});
    std::printf("calibrate: trial %d: particle friction %.4g, rolling friction %.4g -> ",
                trial_number, value[0], value[1]);
    std::fflush(stdout);
    calibration::LiftedCylinderResult heap;
    try {
      heap = measure_repose(material);
    } catch (const calibration::HeapTooFlat& e) {
      std::printf("failed: %s; the search goes on\n", e.what());
      std::fflush(stdout);
      throw;
    }
    const calibration::InternalFrictionResult shear = measure_internal_friction(material);
    cylinder_particles = heap.particles;
    shear_particles = shear.tests.back().particles;
    double seconds = heap.wall_seconds;
    for (const auto& t : shear.tests)
      seconds += t.wall_seconds;
    std::printf("angle of repose %.2f deg, internal friction %.2f deg (%.0f s)\n",
                heap.slope.angle * degrees_per_radian, shear.angle * degrees_per_radian, seconds);
    std::fflush(stdout);
    return calibration::TwoTargetAngles{heap.slope.angle, shear.angle};
  };
  const calibration::TwoTargets targets{material_.repose_angle_min, material_.repose_angle_max,
                                        material_.internal_friction_angle,
                                        calibration_.internal_friction_tolerance};
  const calibration::FrictionPair start{{material_.particle_friction, material_.rolling_friction}};
  const auto result = calibration::calibrate_two_targets(targets, start, calibration_.friction_box,
                                                         calibration_.max_trials, measure_both);

  const auto deg = [](double rad) { return rad * degrees_per_radian; };
  const std::string outcome = result.converged ? "converged" : "NOT converged: " + result.message;
  std::ostringstream header, csv;
  header << "# Calibrated by `beltsim calibrate` (lifted cylinder and shear cell, "
            "docs/calibration.md):\n"
         << "#   particle friction = " << result.best.value[0]
         << ", rolling friction = " << result.best.value[1] << " give an angle of repose of "
         << deg(result.best.angles.repose) << " deg (target " << deg(targets.repose_min) << "-"
         << deg(targets.repose_max) << ") and an internal friction angle of "
         << deg(result.best.angles.friction_angle) << " deg (target " << deg(targets.friction_angle)
         << " +- " << deg(targets.friction_tolerance) << "); " << outcome << ".\n"
         << "#   trials (particle friction, rolling friction -> repose, internal friction deg):";
  csv << "particle_friction,rolling_friction,repose_angle_deg,internal_friction_angle_deg,"
         "failed\n";
  nlohmann::json trials = nlohmann::json::array();
  for (const auto& t : result.trials) {
    header << " " << t.value[0] << ", " << t.value[1] << " -> ";
    if (t.failed)
      header << "failed (heap too flat to fit);";
    else
      header << deg(t.angles.repose) << ", " << deg(t.angles.friction_angle) << ";";
    nlohmann::json trial = {{"particle_friction", t.value[0]},
                            {"rolling_friction", t.value[1]},
                            {"repose_angle_deg", deg(t.angles.repose)},
                            {"internal_friction_angle_deg", deg(t.angles.friction_angle)},
                            {"failed", t.failed}};
    if (t.failed)
      trial["note"] = t.note;
    trials.push_back(trial);
    csv << t.value[0] << "," << t.value[1] << "," << deg(t.angles.repose) << ","
        << deg(t.angles.friction_angle) << "," << (t.failed ? 1 : 0) << "\n";
  }
  header << "\n";
  // The chosen trial's measured internal friction goes with the material, so that the span and
  // the theory can compare with the wedge at the DEM's own angle; a fit below zero is noise.
  MaterialValues values{{friction_entries[0], result.best.value[0]},
                        {friction_entries[1], result.best.value[1]}};
  if (result.best.angles.friction_angle > 0.0)
    values.emplace_back("dem internal friction angle", deg(result.best.angles.friction_angle));
  const auto destination = write_material_file(context, header.str(), values);
  output::write_file_atomically(context.output_dir / "trials.csv", csv.str());

  nlohmann::json summary = {{"material", material_.name},
                            {"targets", "repose and internal friction"},
                            {"particle_friction", result.best.value[0]},
                            {"rolling_friction", result.best.value[1]},
                            {"repose_angle_deg", deg(result.best.angles.repose)},
                            {"internal_friction_angle_deg", deg(result.best.angles.friction_angle)},
                            {"target_min_deg", deg(targets.repose_min)},
                            {"target_max_deg", deg(targets.repose_max)},
                            {"internal_friction_target_deg", deg(targets.friction_angle)},
                            {"internal_friction_tolerance_deg", deg(targets.friction_tolerance)},
                            {"converged", result.converged},
                            {"message", result.message},
                            {"trials", trials},
                            {"particles", cylinder_particles},
                            {"shear_particles", shear_particles},
                            {"threads", threads},
                            {"ranks", context.ranks},
                            {"material_file", destination.string()}};
  write_summary_and_plot(context, summary, "plot_friction_tradeoff.py", "tradeoff.png");

  std::printf("Two-target calibration: %s\n  trial  particle friction  rolling friction  "
              "repose [deg]  internal friction [deg]\n",
              material_.name.c_str());
  for (std::size_t k = 0; k < result.trials.size(); ++k) {
    const auto& t = result.trials[k];
    std::printf("  %5zu  %17.4g  %16.4g  %12.2f  %23.2f%s\n", k + 1, t.value[0], t.value[1],
                deg(t.angles.repose), deg(t.angles.friction_angle), t.failed ? "  (failed)" : "");
  }
  std::printf("  chosen: particle friction %.4g, rolling friction %.4g -> %.2f deg (target "
              "%.1f-%.1f), %.2f deg (target %.1f +- %.1f); %s\n  material file: %s\n",
              result.best.value[0], result.best.value[1], deg(result.best.angles.repose),
              deg(targets.repose_min), deg(targets.repose_max),
              deg(result.best.angles.friction_angle), deg(targets.friction_angle),
              deg(targets.friction_tolerance), outcome.c_str(), destination.c_str());
  if (!result.converged)
    std::cerr << "beltsim calibrate: NOT converged: " << result.message << " (outputs written to "
              << context.output_dir.string() << ")\n";
  return summary;
}

} // namespace beltsim::app
