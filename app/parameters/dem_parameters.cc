#include "app/parameters/dem_parameters.h"

#include "app/case_parameters.h"
#include "app/input_error.h"
#include "dem/system/time_step_check.h"

#include <omp.h>

namespace beltsim::app {

// Defaults: the LIGGGHTS rig cross-check at 10 mm (shared/bench/liggghts/make_rig.py).
void DemParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  declare_threads(prm);
  prm.enter_subsection("dem");
  declare_quantity(prm, "time step", "2e-5", Double(1e-9, 1e-2), "s",
                   "DEM time step; refused above the max time step fraction of the Rayleigh time "
                   "(Hertz) or the contact period (linear).");
  declare_quantity(prm, "max time step fraction", "0.2", Double(1e-3, 1), "-",
                   "Largest allowed time step as a fraction of the critical time.");
  prm.declare_entry("contact model", "hertz mindlin",
                    dealii::Patterns::Selection("hertz mindlin|linear spring dashpot"),
                    "Normal/tangential contact law.");
  prm.declare_entry("rolling model", "epsd",
                    dealii::Patterns::Selection("none|epsd|epsd2|constant torque"),
                    "Rolling resistance: none, EPSD type C (Ai et al. 2011, k_r = 2.25 k_n "
                    "mu_r^2 R*^2), LIGGGHTS's epsd2 (k_r = k_t R*^2, no damper) or constant "
                    "directional torque.");
  declare_quantity(prm, "skin", "0.001", Double(1e-7, 1), "m",
                   "Verlet list skin; about a tenth of the particle diameter.");
  declare_quantity(prm, "seed", "49979687", Integer(0), "-",
                   "Seed of the random packing; other seeds give other packings.");
  prm.leave_subsection();
}

void DemParameters::declare_threads(dealii::ParameterHandler& prm)
{
  declare_quantity(prm, "threads", "0", dealii::Patterns::Integer(0, 1024), "-",
                   "OpenMP threads of the DEM; 0 uses all cores.");
}

void DemParameters::parse(dealii::ParameterHandler& prm)
{
  threads = prm.get_integer("threads");
  prm.enter_subsection("dem");
  settings = {};
  settings.time_step = prm.get_double("time step");
  settings.max_time_step_fraction = prm.get_double("max time step fraction");
  settings.contact_model = prm.get("contact model") == "hertz mindlin"
                               ? dem::ContactModelKind::hertz_mindlin
                               : dem::ContactModelKind::linear_spring_dashpot;
  const std::string rolling = prm.get("rolling model");
  settings.rolling_model = rolling == "none"    ? dem::RollingModelKind::none
                           : rolling == "epsd"  ? dem::RollingModelKind::epsd
                           : rolling == "epsd2" ? dem::RollingModelKind::epsd2
                                                : dem::RollingModelKind::constant_torque;
  settings.skin = prm.get_double("skin");
  seed = static_cast<std::uint64_t>(prm.get_integer("seed"));
  prm.leave_subsection();
}

void DemParameters::check_time_step(const dem::MaterialTable& materials, double min_diameter) const
{
  const auto model = dem::make_contact_model(settings.contact_model);
  const dem::CoefficientTable coefficients(*model, materials);
  dem::ParticleStore smallest;
  smallest.add(0, dem::Vec3::Zero(), 0.5 * min_diameter, materials.material(0).density, 0);
  try {
    dem::check_time_step(settings.time_step, settings.max_time_step_fraction, *model, materials,
                         coefficients, smallest);
  } catch (const std::runtime_error& error) {
    throw InputError("dem/time step: " + std::string(error.what()));
  }
}

int DemParameters::apply_threads() const
{
  if (threads > 0)
    omp_set_num_threads(threads);
  return omp_get_max_threads();
}

} // namespace beltsim::app
