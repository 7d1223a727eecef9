#include "app/shear_command.h"

#include "calibration/internal_friction.h"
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

// Material ids of the shear cell, as periodic_shear_materials() numbers them.
constexpr calibration::PeriodicShearMaterials scene_ids{};

} // namespace

void ShearCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  MaterialParameters::declare(prm);
  DemParameters::declare(prm);
  ShearParameters::declare(prm);
}

void ShearCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  material_.parse(prm);
  dem_.parse(prm);
  shear_.parse(prm);
  const auto sizes = dem::make_size_distribution(material_.size_distribution);
  dem_.check_time_step(materials(), sizes->min_diameter());
  shear_.check_cell_size(sizes->max_diameter());
}

dem::MaterialTable ShearCommand::materials() const
{
  return calibration::periodic_shear_materials(material_.particle_material(),
                                               material_.particle_pair());
}

nlohmann::json ShearCommand::run(const RunContext& context)
{
  const int threads = dem_.apply_threads();

  nlohmann::json tests = nlohmann::json::array();
  std::ostringstream csv;
  csv << "normal_stress_target_Pa,displacement_m,shear_stress_Pa,normal_stress_Pa,"
         "sample_height_m\n";
  std::size_t particles = 0;
  calibration::PeriodicShearSettings test = shear_.test;
  test.seed = dem_.seed;
  const auto report = [&](const calibration::PeriodicShearResult& r) {
    particles = r.particles;
    const double stress = shear_.normal_stresses[tests.size()];
    const double tau = r.friction_coefficient * r.normal_stress;
    std::cerr << "shear: " << stress << " Pa: tan phi = " << r.friction_coefficient << " +- "
              << r.friction_spread << ", inertial number " << r.inertial_number << " ("
              << r.particles << " particles, " << r.wall_seconds << " s)\n";
    nlohmann::json trace = nlohmann::json::array();
    for (const auto& p : r.trace) {
      csv << stress << "," << p.displacement << "," << p.shear_stress << "," << p.normal_stress
          << "," << p.sample_height << "\n";
      trace.push_back({p.displacement, p.shear_stress, p.normal_stress});
    }
    tests.push_back({{"normal_stress_target_Pa", stress},
                     {"normal_stress_Pa", r.normal_stress},
                     {"shear_stress_Pa", tau},
                     {"friction_coefficient", r.friction_coefficient},
                     {"friction_spread", r.friction_spread},
                     {"friction_angle_deg", std::atan(r.friction_coefficient) * degrees_per_radian},
                     {"inertial_number", r.inertial_number},
                     {"sample_height_m", r.trace.back().sample_height},
                     {"trace_displacement_shear_normal", trace}});
  };
  const calibration::InternalFrictionResult fit = calibration::measure_internal_friction(
      test, shear_.normal_stresses, dem_.settings, materials(), scene_ids,
      material_.size_distribution, report, &std::cerr);
  const double friction = fit.friction_coefficient;
  const double angle_deg = fit.angle * degrees_per_radian;
  const double table_deg = material_.internal_friction_angle * degrees_per_radian;
  output::write_file_atomically(context.output_dir / "shear.csv", csv.str());
  nlohmann::json summary = {{"material", material_.name},
                            {"friction_coefficient", friction},
                            {"internal_friction_angle_deg", angle_deg},
                            {"material_file_internal_friction_angle_deg", table_deg},
                            {"tests", tests},
                            {"particles", particles},
                            {"threads", threads},
                            {"ranks", context.ranks}};
  output::write_file_atomically(context.output_dir / "summary.json", summary.dump(2) + "\n");
  const auto png = context.output_dir / "shear.png";
  output::run_plot_script("plot_shear.py",
                          {(context.output_dir / "summary.json").string(), png.string()}, {png});

  std::printf("Periodic shear cell: %s, %zu particles\n  normal stress [Pa]  tan phi  phi [deg]  "
              "inertial number\n",
              material_.name.c_str(), particles);
  for (const auto& t : tests)
    std::printf("  %18.0f  %7.3f  %9.1f  %15.2e\n", t["normal_stress_Pa"].get<double>(),
                t["friction_coefficient"].get<double>(), t["friction_angle_deg"].get<double>(),
                t["inertial_number"].get<double>());
  std::printf("  internal friction angle (fit through the origin): %.1f deg; the material file "
              "gives the wedge theory %.1f deg\n",
              angle_deg, table_deg);
  return summary;
}

} // namespace beltsim::app
