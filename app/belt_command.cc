#include "app/belt_command.h"

#include "fem/belt_span.h"
#include "fem/pressure_field.h"
#include "output/atomic_file.h"
#include "output/hdf5_file.h"
#include "output/plot_script.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>

namespace beltsim::app {
namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;
constexpr unsigned int profile_points = 121;

} // namespace

void BeltCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  TroughParameters::declare(prm);
  BeltParameters::declare(prm);
}

void BeltCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  trough_.parse(prm);
  belt_.parse(prm, trough_);
}

nlohmann::json BeltCommand::run(const RunContext& context)
{
  fem::BeltSpan span(belt_.span);
  // The field is given on the undeformed top face, as the linear model takes loads.
  if (belt_.pressure_field)
    span.solve(fem::pressure_field_loads(span.reference_surface(), *belt_.pressure_field));
  const fem::BeltProfiles profiles = span.profiles(profile_points);
  const fem::SolverTimings& timings = span.timings();

  std::vector<double> rotation_deg(profiles.wing_rotation.size());
  std::transform(profiles.wing_rotation.begin(), profiles.wing_rotation.end(), rotation_deg.begin(),
                 [](double r) { return r * degrees_per_radian; });
  const double midspan_sag = profiles.centre_sag[profile_points / 2];
  const double max_rotation = *std::max_element(rotation_deg.begin(), rotation_deg.end());
  const Eigen::Vector3d applied = span.total_applied_load();
  const std::string load = belt_.pressure_field
                               ? "self-weight + pressure field " + belt_.pressure_field_file
                               : "self-weight + line load + wing pressure";

  char table[1280];
  std::snprintf(table, sizeof table,
                "FE belt span: a = %.3f m, T = %.0f N (effective %.1f N), trough %.1f deg\n"
                "  load: %s, vertical total %.1f N\n"
                "  mid-span sag (centre line)   %10.3f mm\n"
                "  max wing rotation (opening)  %10.3f deg\n"
                "  DoFs                         %10zu\n"
                "  assemble / factorise / solve %.3f / %.3f / %.3f s (%u factorisations)\n"
                "  roll contacts in force       %10zu\n",
                belt_.span.trough.length, belt_.span.operation.tension, span.effective_tension(),
                belt_.span.trough.wing_angle * degrees_per_radian, load.c_str(), -applied.z(),
                midspan_sag * 1e3, max_rotation, span.n_dofs(), timings.assemble_s,
                timings.factorize_s, timings.solve_s, timings.factorizations,
                span.n_active_contacts());
  std::cout << table;

  span.write_vtu(context.output_dir.string(), "belt");
  output::Hdf5File h5(context.output_dir / "belt_profiles.h5");
  h5.write("/profiles/x", profiles.x, "m");
  h5.write("/profiles/centre_sag", profiles.centre_sag, "m");
  h5.write("/profiles/wing_rotation", rotation_deg, "deg");
  h5.commit();

  const nlohmann::json summary = {
      {"midspan_sag_m", midspan_sag},
      {"max_wing_rotation_deg", max_rotation},
      {"n_dofs", span.n_dofs()},
      {"factorize_s", timings.factorize_s},
      {"factorize_cpu_s", timings.factorize_cpu_s},
      {"solve_s", timings.solve_s},
      {"assemble_s", timings.assemble_s},
      {"factorizations", timings.factorizations},
      {"effective_tension_N", span.effective_tension()},
      {"active_roll_contacts", span.n_active_contacts()},
      {"load", load},
      {"applied_load_N", {applied.x(), applied.y(), applied.z()}},
  };
  output::write_file_atomically(context.output_dir / "summary.json", summary.dump(2) + "\n");
  const auto png = context.output_dir / "belt_profiles.png";
  output::run_plot_script(
      "plot_belt.py", {(context.output_dir / "belt_profiles.h5").string(), png.string()}, {png});
  return summary;
}

} // namespace beltsim::app
