#pragma once

#include "dem/contact/contact_model.h"
#include "dem/contact/rolling_resistance.h"
#include "dem/core/vec3.h"

namespace beltsim::dem {

// Numerical and physical settings of one DEM scene (parsed from .prm files in app/).
struct DemSettings
{
  double time_step = 1e-5;
  // Refuse time steps above this fraction of the Rayleigh time / contact period.
  double max_time_step_fraction = 0.2;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  ContactModelKind contact_model = ContactModelKind::hertz_mindlin;
  RollingModelKind rolling_model = RollingModelKind::none;
  double skin = 5e-4; // Verlet skin [m]
  // Particles leaving this box are removed and counted (along x only if not periodic).
  Vec3 domain_lower = Vec3::Constant(-1e3);
  Vec3 domain_upper = Vec3::Constant(1e3);
  bool periodic_x = false;        // conveyor axis; the period is domain_upper.x - domain_lower.x
  int sort_interval = 1000;       // steps between spatial (cell-order) sorts; 0 = never
  bool integrate_rotation = true; // false freezes all spins (non-rotating spheres)
};

} // namespace beltsim::dem
