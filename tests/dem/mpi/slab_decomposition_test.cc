#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"
#include "dem/mpi/slab_balance.h"
#include "dem/mpi/slab_decomposition.h"
#include "dem/sensors/pressure_pad.h"
#include "dem/system/dem_system.h"
#include "dem/system/run_control.h"
#include "mpi_test_helpers.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <mpi.h>
#include <random>

namespace beltsim::dem {

namespace {

const double r = 2.5e-3;

using test::decompose;
using test::gather_by_id;
using test::rank_zero;
using test::world_size;

// A cohesive doublet lying along x, spinning about z while drifting along x, in a periodic
// domain of length 0.03 m (one halo of 5.2 mm fits into a slab on up to five ranks) or in open
// space.  Lying along x, its two particles sit on different ranks whenever it straddles a face.
DemSystem doublet(bool periodic, double x0 = 0.025)
{
  return test::cohesive_doublet(periodic ? 0.03 : 0.0, Vec3(x0, 0, 0), Vec3::UnitX(),
                                Vec3(0.5, 0, 0), Vec3(0, 0.01, 0));
}

// The tangential spring of the doublet's pair, oriented from particle 0 to 1, on whichever rank
// the pair is computed.
Vec3 doublet_spring(const DemSystem& dem)
{
  Vec3 t = Vec3::Zero();
  for (const VerletList::Entry& e : dem.neighbours().touching_entries(dem.particles()))
    t += e.a == 0 ? e.h.tangential : Vec3(-e.h.tangential);
  MPI_Allreduce(MPI_IN_PLACE, t.data(), 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return t;
}

} // namespace

TEST(SlabDecomposition, PairHistoryTravelsWithTheSmallerId)
{
  // The doublet's spins start at rest, so its contact slides and loads the tangential spring
  // for the first ~1000 steps (to ~2e-7 m) before the spins catch up.  Started 0.5 mm below a
  // face, particle 0, which carries the pair's history, crosses it within 200 steps: once the
  // inner face between ranks 0 and 1, once the periodic face from the last rank to rank 0.  The
  // spring must match the open-space run's throughout: it does to ~1e-19 m, while a history
  // left behind (the hand-off disabled) restarts from zero and differs by 4e-9 m.
  const int n_ranks = world_size();
  for (const double face : {0.03 / n_ranks, 0.03}) {
    DemSystem open = doublet(false, face - 5e-4), periodic = doublet(true, face - 5e-4);
    decompose(periodic, 0.0, 0.03);
    double largest = 0.0, worst = 0.0;
    for (int k = 0; k < 600; ++k) {
      open.step();
      periodic.step();
      const Vec3 expected = doublet_spring(open) / n_ranks; // every rank ran the open doublet
      largest = std::max(largest, expected.norm());
      worst = std::max(worst, (doublet_spring(periodic) - expected).norm());
    }
    if (rank_zero())
      std::printf("face %.3f m: spring up to %.2e m, differs by %.2e m\n", face, largest, worst);
    EXPECT_GT(largest, 1e-8) << "face " << face; // the spring is loaded while it crosses
    EXPECT_LT(worst, 1e-6 * largest) << "face " << face;
  }
}

TEST(SlabDecomposition, CrossingRanksAndThePeriodicFaceKeepsContacts)
{
  // The serial periodic test (tests/dem/system/dem_system_test.cc) on N ranks: the doublet
  // crosses every slab face, the periodic one between the last and first rank included, and
  // must move as in open space, never losing its contact (and so its cohesion and spring).
  DemSystem open = doublet(false), periodic = doublet(true);
  decompose(periodic, 0.0, 0.03);
  const int n_ranks = world_size();
  std::vector<double> owned_by(n_ranks, 0.0); // steps each rank owned particle 0
  double split_steps = 0.0;                   // steps with the two particles on different ranks
  for (int k = 0; k < 26000; ++k) {
    open.step();
    periodic.step();
    const DemSystem::Totals t = periodic.totals_over_ranks();
    ASSERT_EQ(t.pair_contacts, 1u) << "step " << k;
    ASSERT_EQ(t.particles, 2u) << "step " << k;
    const auto& ids = periodic.particles().id;
    const std::size_t n = periodic.particles().n_owned();
    for (std::size_t i = 0; i < n; ++i)
      if (ids[i] == 0)
        owned_by[periodic.decomposition()->rank()] += 1.0;
    split_steps += n == 1 ? 0.5 : 0.0; // counted once by each of the two ranks
  }
  MPI_Allreduce(MPI_IN_PLACE, owned_by.data(), n_ranks, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &split_steps, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  for (int rank = 0; rank < n_ranks; ++rank)
    EXPECT_GT(owned_by[rank], 0.0) << "rank " << rank << " never held particle 0";
  if (n_ranks > 1) {
    EXPECT_GT(split_steps, 100.0); // it straddled faces, the pair computed across ranks
  }

  const std::vector<Vec3> x = gather_by_id(periodic, periodic.particles().x, 2),
                          v = gather_by_id(periodic, periodic.particles().v, 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t j = open.particles().id[0] == static_cast<std::int64_t>(i) ? 0 : 1;
    Vec3 d = x[i] - open.particles().x[j];
    d.x() -= 0.03 * std::round(d.x() / 0.03);
    // As in the serial test: a lost spring or cohesion shows up far above these.
    EXPECT_LT(d.norm(), 1e-9) << "particle " << i;
    EXPECT_LT((v[i] - open.particles().v[j]).norm(), 1e-7) << "particle " << i;
  }
  EXPECT_GT(0.025 + 0.5 * periodic.time(), 2 * 0.03 + 0.02); // crossed the period twice
}

TEST(SlabDecomposition, CtrlCOnOneRankStopsEveryRankAfterTheSameStep)
{
  // Ctrl-C reaches the last rank alone, after step 11.  Serial, the run stops there (as in
  // run_control_test); on ranks the stop is agreed in step 12's reduction, so every rank stops
  // after step 12, and none waits in a reduction the others have left.
  DemSystem dem = doublet(true);
  decompose(dem, 0.0, 0.03);
  RunControl run(dem, nullptr, "test");
  ASSERT_TRUE(run.advance(10));
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == world_size() - 1)
    run.set_checkpoint(1, 0, [] { InterruptGuard::request(); });
  EXPECT_FALSE(run.advance(100));
  EXPECT_EQ(dem.step_count(), world_size() > 1 ? 12 : 11);
  EXPECT_TRUE(RunControl::interrupted());
}

TEST(SlabDecomposition, PeriodicPackingConservesMomentumAndEnergy)
{
  // The serial energy test's dense, frictionless, elastic packing (velocity_verlet_test.cc),
  // made periodic along x and 12 spheres long so that it spans three slabs, drifting at 0.5 m/s
  // so that particles migrate.  Pair forces are equal and opposite on whichever rank computes
  // them and the frictionless y and z planes push along y and z only, so the x momentum may
  // change by round-off alone: some 1e-16 per particle and step, growing as a random walk over
  // 192 particles and 2e4 steps to ~1e-13 of sum m|v|; we allow 1e-12.  The energy bound is
  // the serial test's.
  DemSettings s = test::quiet_settings(2e-6);
  const double a = 0.99 * 2 * r;
  const int nx = 12, n = 4;
  const double length = nx * a, side = n * a;
  s.periodic_x = true;
  s.domain_lower = Vec3(0, -1, -1);
  s.domain_upper = Vec3(length, 1, 1);
  DemSystem dem(s, test::single_material(test::pair_properties(1.0, 0.0)));
  test::add_box_planes(dem, Vec3::Zero(), Vec3::Constant(side), 1);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> speed(0.0, 0.05);
  std::vector<Vec3> v0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        dem.add_particle(Vec3(i + 0.5, j + 0.5, k + 0.5) * a, r, 0);
        v0.emplace_back(0.5 + speed(rng), speed(rng), speed(rng));
      }
  // Velocities by id, before the decomposition drops the other ranks' particles.
  for (std::size_t i = 0; i < dem.particles().n_owned(); ++i)
    dem.particles().v[i] = v0[dem.particles().id[i]];
  decompose(dem, 0.0, length, 1); // the faces move at every rebuild

  const auto momentum = [&] {
    double m[2] = {0.0, 0.0}; // x momentum, sum of m |v|
    for (std::size_t i = 0; i < dem.particles().n_owned(); ++i) {
      m[0] += dem.particles().mass[i] * dem.particles().v[i].x();
      m[1] += dem.particles().mass[i] * dem.particles().v[i].norm();
    }
    MPI_Allreduce(MPI_IN_PLACE, m, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return std::pair{m[0], m[1]};
  };
  dem.step();
  const auto [p0, scale] = momentum();
  const double e0 = dem.kinetic_energy() + dem.elastic_energy();
  double worst_energy = 0.0, worst_momentum = 0.0;
  for (int block = 0; block < 10; ++block) {
    dem.run(2000);
    const double e = dem.kinetic_energy() + dem.elastic_energy();
    worst_energy = std::max(worst_energy, std::abs(e - e0) / e0);
    worst_momentum = std::max(worst_momentum, std::abs(momentum().first - p0) / scale);
  }
  const DemSystem::Totals t = dem.totals_over_ranks();
  if (rank_zero())
    std::printf("%d ranks: %zu pair contacts, momentum drift %.2e, energy drift %.2e\n",
                world_size(), t.pair_contacts, worst_momentum, worst_energy);
  EXPECT_EQ(t.particles, 192u);
  EXPECT_GT(t.pair_contacts, 100u); // a dense packing (144 to 158 contacts at the end)
  EXPECT_LT(worst_momentum, 1e-12);
  EXPECT_LT(worst_energy, 1e-4);
  EXPECT_GT(dem.neighbour_rebuilds(), 5u); // it drifted 20 mm: particles migrated
}

namespace {

// What a settled box measures, over all ranks.
struct SettledBox
{
  double floor_load;   // mean vertical load on the floor over the last 0.1 s / weight
  double pad_pressure; // mean over the last 0.1 s on the central 40 x 20 mm of the floor [Pa]
  double coordination; // 2 * pair contacts / particles
  double kinetic_energy;
  double owned; // by this rank at the end
};

// 250 spheres of 5 mm, a jittered lattice 52 mm long dropped into a 30 mm wide box with a
// meshed floor, settled for 0.3 s and measured for 0.1 s.  `nudge` moves particle 0 along x at
// the start: a seed of round-off size for the chaos that another summation order seeds as well.
// The box is `lx` long: 60 mm holds the lattice evenly, 120 mm leaves its upper half empty.
SettledBox settle_box(bool decomposed, double nudge, double lx = 0.06, int balance_every = 0)
{
  DemSettings s;
  s.time_step = 1e-5;
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5)));
  const double ly = 0.03, window = 0.1;
  const int floor = dem.walls().add_mesh(
      test::flat_grid(0, lx, 0, ly, 0, static_cast<int>(std::lround(lx / 0.01)), 3));
  // The side walls; the floor is the mesh.
  for (int d = 0; d < 2; ++d) {
    Vec3 n = Vec3::Zero();
    n[d] = 1.0;
    dem.walls().add_plane({Vec3::Zero(), n, 0, Vec3::Zero()});
    dem.walls().add_plane({Vec3(lx, ly, 0), -n, 0, Vec3::Zero()});
  }
  dem.wall_loads(floor).set_window(window);
  PressurePadSettings pad;
  pad.wall = floor;
  pad.centre = Vec3(0.03, 0.5 * ly, 0); // under the lattice's middle
  pad.length_u = 0.04;
  pad.length_v = 0.02;
  pad.interval = window;
  const PressurePad& pressure = dem.add_sensor(std::make_unique<PressurePad>(pad));
  if (decomposed)
    decompose(dem, 0.0, lx, balance_every);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
  int n = 0;
  for (int k = 1; k <= 5; ++k)
    for (int j = 1; j <= 5; ++j)
      for (int i = 1; i <= 10; ++i, ++n) {
        Vec3 x = Vec3(i, j, k) * 5.2e-3 + Vec3(jitter(rng), jitter(rng), jitter(rng));
        x.x() += n == 0 ? nudge : 0.0;
        dem.add_particle(x, r, 0);
      }
  dem.run(40000);
  const double weight = n * 4.0 / 3.0 * M_PI * r * r * r * 2590.0 * 9.81;
  double load = 0.0;
  for (const Vec3& f : dem.wall_loads(floor).averaged_triangle_forces())
    load -= f.z();
  const DemSystem::Totals t = dem.totals_over_ranks();
  return {load / weight, pressure.pressure().value.back(),
          2.0 * static_cast<double>(t.pair_contacts) / static_cast<double>(t.particles),
          dem.kinetic_energy(), static_cast<double>(dem.particles().n_owned())};
}

} // namespace

TEST(SlabDecomposition, SettledBoxMeasuresAsOnOneRank)
{
  // The same box serial (on every rank) and decomposed.  A settled packing is not reproducible
  // to round-off across rank counts: the order of the force sums differs and settling is
  // chaotic.  The tolerances come from that chaos: nine serial runs, particle 0 nudged by 0 to
  // 8e-12 m, gave standard deviations of 0.0118 (floor load / weight, mean 0.995), 9.6 Pa (pad,
  // mean 247 Pa) and 0.060 (coordination, mean 3.76).  Two such runs differ by 4 sqrt(2)
  // sigma at most but for one in 10^4: 0.067, 54 Pa and 0.34.
  const SettledBox serial = settle_box(false, 0.0), ranks = settle_box(true, 0.0);
  if (rank_zero())
    std::printf("serial: floor load / weight %.4f, pad %.1f Pa, coordination %.3f\n"
                "decomposed: floor load / weight %.4f, pad %.1f Pa, coordination %.3f\n",
                serial.floor_load, serial.pad_pressure, serial.coordination, ranks.floor_load,
                ranks.pad_pressure, ranks.coordination);
  EXPECT_LT(std::abs(ranks.floor_load - serial.floor_load), 0.067);
  EXPECT_LT(std::abs(ranks.pad_pressure - serial.pad_pressure), 54.0);
  EXPECT_LT(std::abs(ranks.coordination - serial.coordination), 0.34);
  // Settled, and the floor carries the weight but for what the side walls hold by friction.
  EXPECT_LT(ranks.kinetic_energy, 1e-5);
  EXPECT_GT(ranks.floor_load, 0.9);
  EXPECT_LT(ranks.floor_load, 1.05);
}

TEST(SlabBalance, FacesSplitTheCountsEquallyAndKeepTheHaloWidth)
{
  using mpi::balanced_faces;
  const std::vector<double> three{0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  // Even counts: the equal slabs.
  const std::vector<double> even(30, 5.0);
  const std::vector<double> same = balanced_faces(three, even, 0.1);
  for (int r = 0; r < 4; ++r)
    EXPECT_NEAR(same[r], three[r], 1e-15);
  // 40 particles in the first bin of ten, 20 in the second: 20 per slab at x = 0.05, 0.1 of the
  // bins' uniform interpolation.
  std::vector<double> heap(10, 0.0);
  heap[0] = 40.0;
  heap[1] = 20.0;
  const std::vector<double> split = balanced_faces(three, heap, 0.01);
  EXPECT_NEAR(split[1], 0.05, 1e-15);
  EXPECT_NEAR(split[2], 0.1, 1e-15);
  EXPECT_EQ(split.front(), 0.0);
  EXPECT_EQ(split.back(), 1.0);
  // A halo of 0.2 pushes the faces up to one halo apart, in order.
  const std::vector<double> wide = balanced_faces(three, heap, 0.2);
  EXPECT_NEAR(wide[1], 0.2, 1e-15);
  EXPECT_NEAR(wide[2], 0.4, 1e-15);
  // The same at the upper end, pushed down.
  std::reverse(heap.begin(), heap.end());
  const std::vector<double> down = balanced_faces(three, heap, 0.2);
  EXPECT_NEAR(down[1], 0.6, 1e-15);
  EXPECT_NEAR(down[2], 0.8, 1e-15);
  // Nothing to balance, or no room for three halos: the faces stay.
  EXPECT_EQ(balanced_faces(three, std::vector<double>(10, 0.0), 0.1), three);
  EXPECT_EQ(balanced_faces(three, heap, 0.34), three);
}

TEST(SlabDecomposition, BalancedSlabsCarryEqualCountsAndMeasureAsOnOneRank)
{
  // The settled box's lattice in a box twice as long: equal slabs would leave the upper half's
  // ranks empty (on 2 ranks rank 0 holds all 250).  With the faces moved every 5 rebuilds each
  // rank ends with 250 / ranks within 10 %, and the box measures as serially within the chaos
  // band: nine serial runs of this box, particle 0 nudged by 0 to 8e-12 m, gave standard
  // deviations of 0.0091 (floor load / weight, mean 0.985), 10.8 Pa (pad, mean 203 Pa) and
  // 0.170 (coordination, mean 2.52: the lattice still creeps into the empty half, 4e-5 J); 4
  // sqrt(2) sigma, as above: 0.051, 61 Pa and 0.96.
  const SettledBox serial = settle_box(false, 0.0, 0.12), ranks = settle_box(true, 0.0, 0.12, 5);
  double counts[2] = {ranks.owned, ranks.owned}; // the fewest and the most on a rank
  MPI_Allreduce(MPI_IN_PLACE, &counts[0], 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &counts[1], 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  const double fair = 250.0 / world_size();
  if (rank_zero())
    std::printf("balanced on %d ranks: %.0f to %.0f particles per rank (fair %.1f)\n"
                "serial: floor load / weight %.4f, pad %.1f Pa, coordination %.3f\n"
                "decomposed: floor load / weight %.4f, pad %.1f Pa, coordination %.3f\n",
                world_size(), counts[0], counts[1], fair, serial.floor_load, serial.pad_pressure,
                serial.coordination, ranks.floor_load, ranks.pad_pressure, ranks.coordination);
  EXPECT_GE(counts[0], fair * (1.0 - 0.1));
  EXPECT_LE(counts[1], fair * (1.0 + 0.1));
  EXPECT_LT(std::abs(ranks.floor_load - serial.floor_load), 0.051);
  EXPECT_LT(std::abs(ranks.pad_pressure - serial.pad_pressure), 61.0);
  EXPECT_LT(std::abs(ranks.coordination - serial.coordination), 0.96);
}

} // namespace beltsim::dem
