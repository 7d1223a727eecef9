#include "app/theory_command.h"

#include "app/input_error.h"
#include "output/atomic_file.h"
#include "output/hdf5_file.h"
#include "output/plot_script.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

namespace beltsim::app {
namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

} // namespace

void TheoryCommand::declare_parameters(dealii::ParameterHandler& prm) const
{
  TroughParameters::declare(prm);
  MaterialParameters::declare(prm);
  PadParameters::declare(prm);
}

void TheoryCommand::parse_parameters(dealii::ParameterHandler& prm)
{
  trough_.parse(prm);
  material_.parse(prm);
  pads_.parse(prm);
  using namespace theory;
  try {
    wedge_.emplace(trough_, WedgeMaterial{material_.internal_friction_angle,
                                          material_.wall_friction_angle, material_.bulk_density});
    active_ = wedge_->solve_closed_form(EarthPressureState::active);
    passive_ = wedge_->solve_closed_form(EarthPressureState::passive);
  } catch (const std::invalid_argument& error) {
    // NoWedgeError is an invalid_argument too: both are bad input.
    throw InputError("trough/material: " + std::string(error.what()));
  }
}

nlohmann::json TheoryCommand::run(const RunContext& context)
{
  using namespace theory;
  const double L = trough_.loaded_wing_length;
  const auto active_pad =
      pad_normal_load(active_.thrust, material_.wall_friction_angle, pads_.length, L);
  const auto passive_pad =
      pad_normal_load(passive_.thrust, material_.wall_friction_angle, pads_.length, L);
  // The numerical extremisation cross-checks the closed form on every run.
  const double numerical_active = wedge_->solve_numerically(EarthPressureState::active).slip_angle;
  const double numerical_passive =
      wedge_->solve_numerically(EarthPressureState::passive).slip_angle;

  char table[1024];
  std::snprintf(table, sizeof table,
                "Krause-Hettler wedge: %s, wing angle %.1f deg, loaded wing length %.3f m\n"
                "                               active      passive\n"
                "  slip angle [deg]         %10.2f   %10.2f\n"
                "  total force [N/m]        %10.2f   %10.2f\n"
                "  normal force [N]         %10.3f   %10.3f   (pad length %.3f m)\n"
                "  normal pressure [Pa]     %10.1f   %10.1f\n"
                "  numerical slip angle     %10.4f   %10.4f\n",
                material_.name.c_str(), trough_.wing_angle * degrees_per_radian, L,
                active_.slip_angle * degrees_per_radian, passive_.slip_angle * degrees_per_radian,
                active_.thrust, passive_.thrust, active_pad.normal_force, passive_pad.normal_force,
                pads_.length, active_pad.normal_pressure, passive_pad.normal_pressure,
                numerical_active * degrees_per_radian, numerical_passive * degrees_per_radian);
  std::cout << table;

  nlohmann::json summary = {
      {"material", material_.name},
      {"theta_a_deg", active_.slip_angle * degrees_per_radian},
      {"theta_p_deg", passive_.slip_angle * degrees_per_radian},
      {"theta_a_numerical_deg", numerical_active * degrees_per_radian},
      {"theta_p_numerical_deg", numerical_passive * degrees_per_radian},
      {"active_force_N_per_m", active_.thrust},
      {"passive_force_N_per_m", passive_.thrust},
      {"active_normal_force_N", active_pad.normal_force},
      {"passive_normal_force_N", passive_pad.normal_force},
      {"active_normal_pressure_Pa", active_pad.normal_pressure},
      {"passive_normal_pressure_Pa", passive_pad.normal_pressure},
      {"active_wedge_weight_N_per_m", active_.weight},
      {"passive_wedge_weight_N_per_m", passive_.weight},
  };
  write_trial_wedges(context);
  output::write_file_atomically(context.output_dir / "summary.json", summary.dump(2) + "\n");
  const auto png = context.output_dir / "trial_wedges.png";
  output::run_plot_script("plot_theory.py",
                          {(context.output_dir / "theory.h5").string(),
                           (context.output_dir / "summary.json").string(), png.string()},
                          {png});
  return summary;
}

// Thrust of every trial wedge against θ, the curve whose extremes are the
// active and passive states; NaN where a trial wedge is not admissible.
void TheoryCommand::write_trial_wedges(const RunContext& context) const
{
  using namespace theory;
  const auto thrust_or_nan = [&](EarthPressureState state, double theta) {
    const auto range = wedge_->admissible_slip_angles(state);
    return theta > range.lower && theta < range.upper ? wedge_->trial_thrust(state, theta)
                                                      : std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<double> theta_deg, active, passive;
  std::ostringstream csv;
  csv << "slip_angle_deg,active_thrust_N_per_m,passive_thrust_N_per_m\n";
  for (double t = 0.25; t < 180.0; t += 0.25) {
    theta_deg.push_back(t);
    active.push_back(thrust_or_nan(EarthPressureState::active, t / degrees_per_radian));
    passive.push_back(thrust_or_nan(EarthPressureState::passive, t / degrees_per_radian));
    csv << t << "," << active.back() << "," << passive.back() << "\n";
  }
  output::write_file_atomically(context.output_dir / "trial_wedges.csv", csv.str());
  output::Hdf5File h5(context.output_dir / "theory.h5");
  h5.write("/trial_wedge/slip_angle", theta_deg, "deg");
  h5.write("/trial_wedge/active_thrust", active, "N/m");
  h5.write("/trial_wedge/passive_thrust", passive, "N/m");
  h5.set_attribute("/", "material", material_.name);
  h5.commit();
}

} // namespace beltsim::app
