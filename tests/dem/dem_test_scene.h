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

// A cohesive doublet of 2.5 mm spheres touching (10 um overlap) along `axis` from x0, drifting
// at `drift` while its particles move at +-`orbit` on top of it, so that it spins about its
// centre.  With `period` > 0 the domain is periodic along x over [0, period].
inline DemSystem cohesive_doublet(double period, const Vec3& x0, const Vec3& axis,
                                  const Vec3& drift, const Vec3& orbit)
{
  DemSettings s = quiet_settings(5e-6);
  if (period > 0.0) {
    s.periodic_x = true;
    s.domain_lower = Vec3(0, -1, -1);
    s.domain_upper = Vec3(period, 1, 1);
  }
  PairProperties pair = pair_properties(0.5, 0.5);
  pair.cohesion_energy_density = 6e5;
  DemSystem dem(s, single_material(pair));
  const double r = 2.5e-3, overlap = 1e-5;
  dem.add_particle(x0, r, 0);
  dem.add_particle(x0 + (2 * r - overlap) * axis, r, 0);
  dem.particles().v[0] = drift + orbit;
  dem.particles().v[1] = drift - orbit;
  return dem;
}

// Plane walls (material 0) on the faces of the box [lower, upper] normal to the axes
// from `first_axis` on (1: leave x open, e.g. periodic), normals into the box.
inline void add_box_planes(DemSystem& dem, const Vec3& lower, const Vec3& upper, int first_axis = 0)
{
  for (int d = first_axis; d < 3; ++d) {
    Vec3 lo_n = Vec3::Zero(), hi_n = Vec3::Zero();
    lo_n[d] = 1.0;
    hi_n[d] = -1.0;
    dem.walls().add_plane({lower, lo_n, 0, Vec3::Zero()});
    dem.walls().add_plane({upper, hi_n, 0, Vec3::Zero()});
  }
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
