#include "app/calibrate_command.h"

#include "app/input_error.h"
#include "calibration/heap_slope.h"
#include "calibration/repose_calibration.h"
#include "output/atomic_file.h"
#include "output/plot_script.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

namespace beltsim::app {
namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

// Material ids of the test scene.
constexpr calibration::LiftedCylinderMaterials scene_ids{0, 1, 2};

} // namespace

void CalibrateCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  MaterialParameters::declare(prm);
  DemParameters::declare(prm);
  CalibrationParameters::declare(prm);
}

void CalibrateCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  material_.parse(prm);
  dem_.parse(prm);
  calibration_.parse(prm);
  const double start = calibration_.parameter == "rolling friction" ? material_.rolling_friction
                                                                    : material_.particle_friction;
  if (start < calibration_.lower_bound || start > calibration_.upper_bound)
    throw InputError("material/" + calibration_.parameter + " = " + std::to_string(start) +
                     " is the start value and must lie inside [calibration/lower bound, "
                     "calibration/upper bound]");
  const auto sizes = dem::make_size_distribution(material_.size_distribution);
  dem_.check_time_step(materials(start), sizes->min_diameter());
  if (calibration_.test.cylinder_diameter < 6 * sizes->max_diameter())
    throw InputError("calibration/cylinder diameter must be at least 6 particle diameters (" +
                     std::to_string(6 * sizes->max_diameter()) + " m)");
  prm_ = &prm;
}

dem::MaterialTable CalibrateCommand::materials(double value) const
{
  MaterialParameters trial = material_;
  (calibration_.parameter == "rolling friction" ? trial.rolling_friction
                                                : trial.particle_friction) = value;
  // The floor is as rough as the material itself; the tube is an end wall.  In the order of
  // calibration::LiftedCylinderMaterials.
  return dem::particles_and_walls(
      trial.particle_material(), trial.particle_pair(),
      {{"floor", trial.particle_pair()}, {"tube", trial.end_wall_pair()}});
}

calibration::LiftedCylinderResult CalibrateCommand::measure(double value) const
{
  calibration::LiftedCylinderSettings test = calibration_.test;
  test.seed = dem_.seed;
  return calibration::run_lifted_cylinder(test, dem_.settings, materials(value), scene_ids,
                                          material_.size_distribution);
}

std::string CalibrateCommand::calibrated_material_section(double value) const
{
  prm_->enter_subsection("material");
  const std::string original = prm_->get(calibration_.parameter);
  prm_->set(calibration_.parameter, value);
  prm_->leave_subsection();
  std::ostringstream all;
  prm_->print_parameters(all, dealii::ParameterHandler::ShortPRM);
  prm_->enter_subsection("material");
  prm_->set(calibration_.parameter, original);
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

nlohmann::json CalibrateCommand::run(const RunContext& context)
{
  const int threads = dem_.apply_threads();
  std::size_t particles = 0;
  int trial_number = 0;
  const auto measure_angle = [&](double value) {
    ++trial_number;
    calibration::LiftedCylinderResult result;
    try {
      result = measure(value);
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
  const double start = calibration_.parameter == "rolling friction" ? material_.rolling_friction
                                                                    : material_.particle_friction;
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
  material_file << "\n" << calibrated_material_section(result.best.value);

  const auto destination = calibration_.output_material_file.empty()
                               ? context.output_dir / "material_calibrated.prm"
                               : std::filesystem::path(calibration_.output_material_file);
  output::write_file_atomically(destination, material_file.str());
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
  output::write_file_atomically(context.output_dir / "summary.json", summary.dump(2) + "\n");
  const auto png = context.output_dir / "calibration.png";
  output::run_plot_script("plot_calibration.py",
                          {(context.output_dir / "summary.json").string(), png.string()}, {png});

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

} // namespace beltsim::app
