#pragma once
// A simple cubic lattice of spheres, overlapping by different amounts along y and z, in a box
// periodic along x: a static packing whose every contact force a coarse-grained stress must book,
// on one rank or on several (coarse_grained_stress_test.cc, coupling_ranks_test.cc).

#include "../dem/dem_test_scene.h"
#include "coupling/belt_wall.h"

namespace beltsim::coupling::test {

struct CompressedLattice
{
  static constexpr double r = 0.005, dx = 2 * r - 1e-5, dy = 2 * r - 4e-5, dz = 2 * r - 1e-4;
  static constexpr int nx = 40, ny = 15, nz = 15;
  static constexpr double box = nx * dx; // the period along x [m]

  static dem::DemSettings settings()
  {
    dem::DemSettings s = dem::test::quiet_settings(1e-7);
    s.periodic_x = true;
    s.domain_lower = dem::Vec3(0, -1, -1);
    s.domain_upper = dem::Vec3(box, 1, 1);
    s.skin = 1e-4;
    return s;
  }
  static dem::MaterialTable materials()
  {
    return dem::test::single_material(dem::test::pair_properties(0.5, 0.5));
  }
  // Adds the spheres; under a decomposition each rank keeps its own.
  static void fill(dem::DemSystem& dem)
  {
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k)
          dem.add_particle(dem::Vec3((i + 0.5) * dx, (j - ny / 2) * dy, (k - nz / 2) * dz), r, 0);
  }
  // A flat belt below the lattice, `spans` idler spans over the box: what bins the stress.
  static BeltWall belt_wall(int spans)
  {
    const double span = box / spans;
    fem::BeltSurface surface;
    surface.n_along = 6;
    surface.n_across = 2;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 2; ++j)
        surface.positions.emplace_back(span * i / 5.0, j - 0.5, -1.0);
    return BeltWall(surface, span, spans, 1, 0.0);
  }
};

} // namespace beltsim::coupling::test
