#pragma once
// The restart tests' scene (tests/dem/system/restart_test.cc, and on ranks
// tests/dem/mpi/restart_on_ranks_test.cc).

#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"
#include "dem/particles/lattice_insertion.h"
#include "dem/sensors/load_profile.h"
#include "dem/sensors/pressure_pad.h"

namespace beltsim::dem::test {

// Polydisperse spheres with friction and EPSD rolling resistance poured onto an oscillating
// mesh floor inside a periodic box: every kind of history is in play.
inline DemSystem restart_scene()
{
  DemSettings s;
  s.time_step = 1e-5;
  s.rolling_model = RollingModelKind::epsd;
  s.periodic_x = true;
  s.domain_lower = Vec3(0, -0.05, -0.05);
  s.domain_upper = Vec3(0.03, 0.05, 0.2);
  s.sort_interval = 150;
  PairProperties pair = pair_properties(0.5, 0.5, 0.1);
  pair.rolling_damping = 0.3;
  DemSystem dem(s, single_material(pair));
  TriangleMesh floor = flat_grid(-0.01, 0.04, -0.02, 0.02, 0.0, 10, 8);
  WallMotionSettings rock;
  rock.kind = WallMotionKind::oscillation;
  rock.axis = Vec3::UnitX();
  rock.amplitude = 0.05;
  rock.frequency = 5.0;
  const int wall = dem.walls().add_mesh(std::move(floor));
  dem.walls().set_motion(wall, std::make_unique<RigidMeshMotion>(rock));
  SizeDistributionSettings sizes;
  sizes.kind = SizeDistributionKind::uniform_diameter;
  sizes.d_min = 0.003;
  sizes.d_max = 0.005;
  std::mt19937_64 rng(1);
  for (const auto& p : lattice_insertion(Vec3(0, -0.015, 0.002), Vec3(0.03, 0.015, 0.03),
                                         *make_size_distribution(sizes), 1000, rng))
    dem.add_particle(p.x, p.radius, 0);
  return dem;
}

// The scene with a pressure pad and a load profile on its floor.
inline DemSystem restart_scene_with_sensors()
{
  DemSystem dem = restart_scene();
  PressurePadSettings pad;
  pad.name = "floor pad";
  pad.centre = Vec3(0.015, 0.0, 0.0);
  pad.length_u = pad.length_v = 0.02;
  pad.interval = 2e-3; // 200 steps: the restart at step 8000 falls on a sample boundary
  dem.add_sensor(std::make_unique<PressurePad>(pad));
  LoadProfileSettings profile;
  profile.name = "floor profile";
  profile.origin = Vec3(0.0, -0.015, 0.0);
  profile.direction = Vec3::UnitY();
  profile.bin_width = 0.005;
  profile.n_bins = 6;
  profile.lateral_width = 0.03;
  ProfileWindow all, band;
  all.name = "all";
  band.name = "band";
  band.frequency = 5.0;
  band.phase_centre = 0.25;
  profile.windows = {all, band};
  dem.add_sensor(std::make_unique<LoadProfile>(profile));
  return dem;
}

inline const PressurePad& pad_of(const DemSystem& dem)
{
  return dynamic_cast<const PressurePad&>(*dem.sensors()[0]);
}
inline const LoadProfile& profile_of(const DemSystem& dem)
{
  return dynamic_cast<const LoadProfile&>(*dem.sensors()[1]);
}

} // namespace beltsim::dem::test
