#pragma once

#include "dem/system/dem_system.h"

namespace beltsim::dem::test {

// One material whose pair with itself has the given properties: the usual test scene.
inline MaterialTable single_material(const PairProperties& pair, double youngs = 5e7,
                                     double poisson = 0.3, double density = 2590.0)
{
  MaterialTable m;
  m.add({"glass", youngs, poisson, density}, pair);
  return m;
}

inline PairProperties pair_properties(double restitution, double friction,
                                      double rolling_friction = 0.0)
{
  PairProperties p;
  p.restitution = restitution;
  p.friction = friction;
  p.rolling_friction = rolling_friction;
  return p;
}

// Settings without gravity and with a tiny time step for single-contact tests.
inline DemSettings quiet_settings(double dt = 1e-6)
{
  DemSettings s;
  s.time_step = dt;
  s.gravity = Vec3::Zero();
  s.skin = 2e-4;
  return s;
}

// Positions of the owned particles indexed by particle id, so runs that sort differently compare.
inline std::vector<Vec3> positions_by_id(const DemSystem& dem)
{
  std::vector<Vec3> x(dem.particles().n_owned());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[dem.particles().id[i]] = dem.particles().x[i];
  return x;
}

// Runs until `done` holds or max_steps pass; returns whether done held.
template <class F>
bool run_until(DemSystem& dem, long max_steps, F&& done)
{
  for (long k = 0; k < max_steps; ++k) {
    dem.step();
    if (done())
      return true;
  }
  return false;
}

} // namespace beltsim::dem::test
