#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"
#include "dem/system/wall_contacts.h"

#include <gtest/gtest.h>
#include <omp.h>

namespace beltsim::dem {

namespace {

// A non-rotating sphere dropped onto a running belt (surface velocity 0.5 m/s along x).
Vec3 velocity_on_belt(bool mesh)
{
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  s.integrate_rotation = false;
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.6)));
  const Vec3 belt_speed(0.5, 0, 0.3); // the normal part must be ignored
  if (mesh) {
    TriangleMesh m = test::flat_grid(-0.2, 0.2, -0.05, 0.05, 0.0, 16, 4);
    m.set_surface_velocity(belt_speed);
    dem.walls().add_mesh(std::move(m));
  } else {
    dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, belt_speed});
  }
  dem.add_particle(Vec3(0, 0, 0.0026), 2.5e-3, 0);
  dem.run(20000); // friction mu g = 5.9 m/s^2 reaches 0.5 m/s in 0.09 s
  EXPECT_LT(dem.particles().x[0].x(), 0.2);
  return dem.particles().v[0];
}

} // namespace

TEST(WallContacts, RunningBeltCarriesAParticleAtItsSurfaceVelocity)
{
  for (bool mesh : {false, true}) {
    const Vec3 v = velocity_on_belt(mesh);
    EXPECT_NEAR(v.x(), 0.5, 0.005) << (mesh ? "mesh" : "plane");
    EXPECT_NEAR(v.z(), 0.0, 1e-3);
  }
}

namespace {

// A sphere squeezed symmetrically by `planes` planes (floor first, then side walls), each
// overlapping it by the same amount; returns the particle-steps over the slot limit.
std::size_t over_limit_after_one_step(int planes)
{
  DemSystem dem(test::quiet_settings(), test::single_material(test::pair_properties(0.5, 0.5)));
  const double r = 2.5e-3, gap = 0.99 * r;
  const Vec3 normals[] = {Vec3::UnitZ(), Vec3::UnitX(),  -Vec3::UnitX(),
                          Vec3::UnitY(), -Vec3::UnitY(), -Vec3::UnitZ()};
  for (int k = 0; k < planes; ++k)
    dem.walls().add_plane({-gap * normals[k], normals[k], 0, Vec3::Zero()});
  dem.add_particle(Vec3::Zero(), r, 0);
  dem.step();
  EXPECT_EQ(dem.wall_contact_count(), static_cast<std::size_t>(std::min(planes, 4)));
  return dem.wall_contacts_dropped();
}

} // namespace

TEST(WallContacts, ContactsBeyondTheSlotsAreCountedNotSilentlyLost)
{
  // The first step evaluates the contacts twice: once for the initial forces, once after the move.
  EXPECT_EQ(over_limit_after_one_step(4), 0u);
  EXPECT_EQ(over_limit_after_one_step(5), 2u);
  EXPECT_EQ(over_limit_after_one_step(6), 2u);
}

TEST(WallContacts, WallsAddedDuringARunAndParticlesThatReachAWallAreSeen)
{
  // Only particles near a wall at the last neighbour rebuild are checked against walls: a wall
  // added later, and a particle that was far from every wall, must still be caught.
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.6)));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  const double r = 2.5e-3;
  dem.add_particle(Vec3(0, 0, 0.05), r, 0); // falls 0.05 m onto the floor in about 0.1 s
  dem.run(10);
  EXPECT_EQ(dem.wall_contact_count(), 0u);
  const double top = dem.particles().x[0].z() + r;
  dem.walls().add_plane({Vec3(0, 0, top - 1e-6), -Vec3::UnitZ(), 0, Vec3::Zero()});
  dem.step();
  EXPECT_EQ(dem.wall_contact_count(), 1u) << "the ceiling added during the run";
  EXPECT_LT(dem.particles().force[0].z(), 0.0);
  dem.walls().plane(1).point.z() = 1.0; // lifted clear again
  dem.request_rebuild();
  dem.run(50000); // bounces die out (e = 0.6) well within 0.5 s
  EXPECT_EQ(dem.wall_contact_count(), 1u) << "the floor, reached from far away";
  EXPECT_NEAR(dem.particles().x[0].z(), r, 1e-4);
}

namespace {

// 2,500 spheres on a floor, apart from each other (no pair contacts), under a lid sliding over the
// back half: every sphere is near a wall, so the wall loop runs on all threads.  Positions after
// `steps` steps on `threads` threads, by particle id.
std::vector<Vec3> wall_only_run(int threads, long steps)
{
  omp_set_num_threads(threads);
  DemSettings s = test::quiet_settings(2e-6);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5, 0.2)));
  const double r = 2e-3, pitch = 5e-3;
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  TriangleMesh lid = test::flat_grid(-0.01, 0.26, 0.12, 0.26, 2.0 * r - 2e-5, 27, 14);
  lid.set_surface_velocity(Vec3(0.2, 0.1, 0));
  dem.walls().add_mesh(std::move(lid));
  for (int a = 0; a < 50; ++a)
    for (int b = 0; b < 50; ++b) {
      dem.add_particle(Vec3(pitch * a, pitch * b, r - 1e-5 * ((a * 7 + b * 3) % 5)), r, 0);
      dem.particles().v.back() = Vec3(0.05 * ((a + b) % 3 - 1), 0.02 * (a % 4), 0.0);
    }
  dem.run(steps);
  EXPECT_EQ(dem.pair_contacts(), 0u);
  EXPECT_GT(dem.wall_contact_count(), 2500u);
  return test::positions_by_id(dem);
}

} // namespace

TEST(WallContacts, ResultsDoNotDependOnTheThreadsOrOnHowTheParticlesAreShared)
{
  // The wall loop shares the particles by measured thread times, which differ from run to run;
  // each particle's wall forces must not depend on it.
  const int before = omp_get_max_threads();
  const std::vector<Vec3> serial = wall_only_run(1, 400), threaded = wall_only_run(2, 400);
  omp_set_num_threads(before);
  ASSERT_EQ(serial.size(), threaded.size());
  for (std::size_t i = 0; i < serial.size(); ++i)
    ASSERT_EQ(serial[i], threaded[i]) << "particle " << i;
}

} // namespace beltsim::dem

namespace beltsim::dem {
namespace {

// The rig's junction: a horizontal base (y < 0, normal +z) meets a side rising at 35° (y > 0)
// along the x axis, an included angle of 145°.  Each face is two squares along x, split
// diagonally, so that the sphere at x = 0 also sits on the edges between coplanar triangles.
const double side_angle = 35.0 * std::numbers::pi / 180.0;
const Vec3 base_normal = Vec3::UnitZ();
const Vec3 side_normal(0.0, -std::sin(side_angle), std::cos(side_angle));
const Vec3 up_side(0.0, std::cos(side_angle), std::sin(side_angle));

// The vertices of a face: its junction row (y = z = 0) and its far row, three along x each.
std::vector<Vec3> face(const Vec3& away)
{
  std::vector<Vec3> v;
  for (const double along : {0.0, 0.04})
    for (const double x : {-0.02, 0.0, 0.02})
      v.push_back(Vec3(x, 0, 0) + along * away);
  return v;
}

// Two squares between rows a (3 vertices from a0) and b, wound so that the normal is `normal`.
void add_squares(std::vector<std::array<int, 3>>& t, int a0, int b0, bool flip)
{
  for (int i = 0; i < 2; ++i) {
    const int a = a0 + i, b = b0 + i;
    if (flip) {
      t.push_back({a, b + 1, a + 1});
      t.push_back({a, b, b + 1});
    } else {
      t.push_back({a, a + 1, b + 1});
      t.push_back({a, b + 1, b});
    }
  }
}

// The fold as two meshes (base, side; LIGGGHTS's rig) or as one sharing the junction edge
// (beltsim's rig); the base's triangles come first in either.
std::vector<TriangleMesh> fold(bool one_mesh)
{
  std::vector<Vec3> base = face(-Vec3::UnitY()), side = face(up_side);
  std::vector<std::array<int, 3>> tb, ts;
  add_squares(tb, 0, 3, true);
  add_squares(ts, 0, 3, false);
  std::vector<TriangleMesh> out;
  if (!one_mesh) {
    out.emplace_back(base, tb, 0);
    out.emplace_back(side, ts, 0);
    return out;
  }
  // One mesh: the side's junction row is the base's.
  std::vector<Vec3> v = base;
  v.insert(v.end(), side.begin() + 3, side.end());
  for (auto t : ts) {
    for (int& k : t)
      k = k < 3 ? k : k + 3;
    tb.push_back(t);
  }
  out.emplace_back(v, tb, 0);
  return out;
}

struct FoldForces
{
  double base = 0.0, side = 0.0; // compressive normal force on each face [N]
  int contacts = 0, off_normal = 0;
};

// A frictionless sphere of radius r pressed into the fold by the body force
// -(a base_normal + b side_normal) per unit mass, run until it rests.
FoldForces press_into_fold(bool one_mesh, double a, double b, double r = 5e-3)
{
  DemSettings s = test::quiet_settings(1e-6);
  s.gravity = -(a * base_normal + b * side_normal);
  s.integrate_rotation = false;
  // e = 0.1: the statics do not depend on it, and the two-contact vibration dies out sooner.
  DemSystem dem(s, test::single_material(test::pair_properties(0.1, 0.0)));
  std::vector<int> walls;
  for (TriangleMesh& m : fold(one_mesh))
    walls.push_back(dem.walls().add_mesh(std::move(m)));
  // Touching both faces: c.n_b = c.n_s = r.
  dem.add_particle(r / (1.0 + std::cos(side_angle)) * (base_normal + side_normal), r, 0);
  dem.run(100000); // 0.1 s: 400 contact periods at the light load
  FoldForces f;
  dem.wall_contacts().for_each([&](const WallContactRecord& c) {
    const bool on_base = one_mesh ? c.triangle < 4 : c.wall == walls[0];
    const Vec3& n = on_base ? base_normal : side_normal;
    (on_base ? f.base : f.side) += c.normal_force;
    f.off_normal += (c.normal - n).norm() > 1e-12;
    ++f.contacts;
  });
  return f;
}

} // namespace

TEST(WallContacts, ASphereInTheRigsFoldCarriesTheStaticsOfItsLoadOnEitherMeshTopology)
{
  // Statics: the wall forces balance the load m (a n_b + b n_s), so the base carries m a and
  // the side m b exactly, whatever the stiffness; a face contact's normal is the face normal.
  // What remains is the decayed vibration (measured: 1e-11 relative after 0.1 s): 1e-9.  The
  // light load (overlaps 3-5 um) keeps the junction line 0.05 r outside the sphere, the heavy
  // one (0.47 and 0.75 mm) puts it 0.07 r inside: still two face contacts, no edge contact at the
  // concave junction, and the coplanar triangles under each contact point count once.
  const double m = 2590.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(5e-3, 3);
  for (const double g : {9.81, 2000 * 9.81})
    for (const bool one_mesh : {false, true}) {
      const FoldForces f = press_into_fold(one_mesh, 2.0 * g, g);
      const std::string label = std::string(one_mesh ? "one mesh" : "two meshes") + ", load " +
                                std::to_string(g / 9.81) + " g";
      EXPECT_EQ(f.contacts, 2) << label;
      EXPECT_EQ(f.off_normal, 0) << label;
      EXPECT_NEAR(f.base, 2.0 * m * g, 1e-9 * 2.0 * m * g) << label;
      EXPECT_NEAR(f.side, m * g, 1e-9 * m * g) << label;
    }
}

} // namespace beltsim::dem
