#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"
#include "dem/particles/lattice_insertion.h"
#include "dem/sensors/load_profile.h"
#include "dem/sensors/pressure_pad.h"
#include "dem/system/restart.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <sstream>

namespace beltsim::dem {

namespace {

// Polydisperse spheres with friction and EPSD rolling resistance poured onto an oscillating
// mesh floor inside a periodic box: every kind of history is in play.
DemSystem scene()
{
  DemSettings s;
  s.time_step = 1e-5;
  s.rolling_model = RollingModelKind::epsd;
  s.periodic_x = true;
  s.domain_lower = Vec3(0, -0.05, -0.05);
  s.domain_upper = Vec3(0.03, 0.05, 0.2);
  s.sort_interval = 150;
  PairProperties pair = test::pair_properties(0.5, 0.5, 0.1);
  pair.rolling_damping = 0.3;
  DemSystem dem(s, test::single_material(pair));
  TriangleMesh floor = test::flat_grid(-0.01, 0.04, -0.02, 0.02, 0.0, 10, 8);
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
DemSystem scene_with_sensors()
{
  DemSystem dem = scene();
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

const PressurePad& pad_of(const DemSystem& dem)
{
  return dynamic_cast<const PressurePad&>(*dem.sensors()[0]);
}
const LoadProfile& profile_of(const DemSystem& dem)
{
  return dynamic_cast<const LoadProfile&>(*dem.sensors()[1]);
}

// A scene run 12000 steps straight through, with a restart written at step 8000 (which
// rebuilds the neighbour lists), and a fresh one that reads that file and runs the rest.
template <class Scene>
std::pair<DemSystem, DemSystem> straight_and_restarted(Scene make)
{
  std::pair<DemSystem, DemSystem> runs{make(), make()};
  runs.first.run(8000);
  std::stringstream file;
  write_restart(runs.first, file);
  runs.first.run(4000);
  read_restart(runs.second, file);
  runs.second.run(4000);
  return runs;
}

} // namespace

TEST(Restart, SensorsContinueWithWhatTheyMeasuredBefore)
{
  const auto [a, b] = straight_and_restarted(scene_with_sensors);

  const TimeSeries &pa = pad_of(a).pressure(), &pb = pad_of(b).pressure();
  ASSERT_EQ(pa.value.size(), 60u); // 12000 steps of 1e-5 s in samples of 2 ms
  EXPECT_GT(*std::max_element(pa.value.begin(), pa.value.end()), 0.0); // the pad is loaded
  EXPECT_EQ(pa.time, pb.time);
  EXPECT_EQ(pa.value, pb.value);
  for (std::size_t w = 0; w < 2; ++w) {
    EXPECT_EQ(profile_of(a).accumulated_time(w), profile_of(b).accumulated_time(w)) << w;
    EXPECT_EQ(profile_of(a).pressure(w), profile_of(b).pressure(w)) << w;
  }
  EXPECT_GT(profile_of(a).accumulated_time(1), 0.0);
  EXPECT_LT(profile_of(a).accumulated_time(1), 0.5 * profile_of(a).accumulated_time(0));
}

TEST(Restart, ASensorTheFileDoesNotNameStartsAfresh)
{
  DemSystem a = scene();
  a.run(2000);
  std::stringstream file;
  write_restart(a, file);
  DemSystem b = scene_with_sensors();
  read_restart(b, file);
  b.run(400);
  EXPECT_EQ(pad_of(b).pressure().value.size(), 2u); // only what it measured after the restart
}

TEST(Restart, ContinuesBitIdentically)
{
  const auto [a, b] = straight_and_restarted(scene);

  ASSERT_GT(a.pair_contacts(), 30u); // a settled heap, not a gas
  ASSERT_EQ(a.particles().n_owned(), b.particles().n_owned());
  EXPECT_EQ(a.time(), b.time());
  for (std::size_t i = 0; i < a.particles().n_owned(); ++i) {
    ASSERT_EQ(a.particles().id[i], b.particles().id[i]);
    ASSERT_EQ(a.particles().x[i], b.particles().x[i]) << i;
    ASSERT_EQ(a.particles().omega[i], b.particles().omega[i]) << i;
  }
}

TEST(Restart, IdenticalStatesGiveIdenticalFiles)
{
  // Byte for byte, so that a restart can be checked by its hash (no padding bytes written).
  DemSystem a = scene(), b = scene();
  a.run(8000);
  b.run(8000);
  std::stringstream fa, fb;
  write_restart(a, fa);
  write_restart(b, fb);
  ASSERT_GT(a.pair_contacts(), 30u); // pair histories are in the file
  EXPECT_EQ(fa.str(), fb.str());
}

TEST(Restart, RejectsAForeignFile)
{
  DemSystem b = scene();
  std::stringstream junk("not a restart file at all, but long enough to read a header");
  EXPECT_THROW(read_restart(b, junk), std::runtime_error);
}

} // namespace beltsim::dem
