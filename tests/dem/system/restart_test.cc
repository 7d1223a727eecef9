#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"
#include "dem/particles/lattice_insertion.h"
#include "dem/system/restart.h"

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
  floor.set_kinematics(rock);
  dem.walls().add_mesh(std::move(floor));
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

} // namespace

TEST(Restart, ContinuesBitIdentically)
{
  DemSystem a = scene();
  a.run(8000);
  std::stringstream file;
  write_restart(a, file);
  a.run(4000);

  DemSystem b = scene();
  read_restart(b, file);
  b.run(4000);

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
