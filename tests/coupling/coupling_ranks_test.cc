// The coupled span's measurements on MPI ranks (mpiexec -np 1, 2, 3): each rank books the contacts
// it computes, and the sums over the ranks must be what one process booking them all measures.
// Only the order of the additions differs, hence the round-off tolerance.
#include "compressed_lattice.h"
#include "coupling/belt_load_sampler.h"
#include "coupling/coarse_grained_stress.h"
#include "dem/mpi/slab_decomposition.h"

#include <gtest/gtest.h>
#include <mpi.h>
#include <random>

namespace beltsim::coupling {
namespace {

int world(int* rank = nullptr)
{
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank)
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
  return size;
}

// Relative to the largest magnitude of `serial`: sums of some hundred terms in another order.
void expect_equal_to_round_off(const std::vector<double>& split, const std::vector<double>& serial,
                               const char* what)
{
  ASSERT_EQ(split.size(), serial.size()) << what;
  double scale = 0.0;
  for (double v : serial)
    scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0.0) << what;
  for (std::size_t k = 0; k < serial.size(); ++k)
    EXPECT_NEAR(split[k], serial[k], 1e-12 * scale) << what << " " << k;
}

std::vector<double> flat(const BeltLoadWindow& w)
{
  std::vector<double> out{w.duration, w.belt_power, w.absorbed_power, w.gravity_power};
  out.insert(out.end(), w.belt_force.data(), w.belt_force.data() + 3);
  for (const Eigen::Vector3d& f : w.loads.forces)
    out.insert(out.end(), f.data(), f.data() + 3);
  for (const auto& p : w.wing_pressure)
    out.insert(out.end(), p.begin(), p.end());
  return out;
}

} // namespace

// A fixed set of contacts on a flat two-span belt, dealt out to the ranks in turn; windows are
// read after two of four steps and at the end, as the coupling loop reads its window's halves:
// a window read twice must not count the first part twice.
TEST(BeltLoadSamplerOnRanks, SumsOverTheRanksToWhatOneProcessMeasures)
{
  int rank = 0;
  const int ranks = world(&rank);
  const double a = 0.6;
  fem::BeltSurface fe;
  fe.n_along = 7;
  fe.n_across = 5;
  for (std::size_t i = 0; i < fe.n_along; ++i)
    for (std::size_t j = 0; j < fe.n_across; ++j)
      fe.positions.emplace_back(a * i / 6.0, -0.3 + 0.15 * j, 0.0);
  const BeltWall wall(fe, a, 2, 1, 0.0);
  dem::WallSet walls;
  const int id = walls.add_mesh(wall.mesh(0));
  const BeltWaveMotion motion(wall, Frame::lab, PeriodicBeltField(6, 5, a));
  trough::TroughSection top;
  top.length = 2 * a;
  const WingBins bins{4, 0.02, 0.12};
  const dem::Vec3 gravity(0, 0, -9.81);
  BeltLoadSampler serial(wall, motion, id, top, fe, bins, gravity);
  BeltLoadSampler split(wall, motion, id, top, fe, bins, gravity);
  const dem::mpi::SlabDecomposition slabs(MPI_COMM_WORLD, 0.0, 2 * a, true);

  std::mt19937 random(7); // the same contacts on every rank
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t triangles = walls.mesh(id).n_triangles();
  for (int step = 0; step < 4; ++step) {
    dem::ParticleStore all, mine;
    dem::WallContactList every, own;
    every.set_blocks(1);
    own.set_blocks(1);
    double power = 0.0, own_power = 0.0;
    for (int k = 0; k < 60; ++k) {
      const bool here = k % ranks == rank;
      const dem::Vec3 v(unit(random), unit(random), unit(random) - 0.5);
      for (dem::ParticleStore* p : {&all, &mine})
        if (p == &all || here) {
          p->add(k, dem::Vec3::Zero(), 0.01, 2500.0, 0);
          p->v.back() = v;
        }
      dem::WallContactRecord r;
      r.wall = id;
      r.triangle = static_cast<int>(unit(random) * static_cast<double>(triangles));
      const double b0 = unit(random), b1 = (1.0 - b0) * unit(random);
      r.bary = dem::Vec3(b0, b1, 1.0 - b0 - b1);
      r.force = dem::Vec3(unit(random) - 0.5, unit(random) - 0.5, unit(random));
      r.normal_force = r.force.z();
      r.wall_velocity = dem::Vec3(2.0, 0.0, 0.1 * unit(random));
      // On a wing, up to past the bins' reach.
      const trough::Panel wing = k % 2 ? trough::Panel::left_wing : trough::Panel::right_wing;
      const Eigen::Vector2d yz = top.point_on_wing(wing, 0.15 * unit(random));
      r.reference_point = dem::Vec3(2 * a * unit(random), yz.x(), yz.y());
      r.power = unit(random) - 0.7;
      power += r.power;
      every.block(0).push_back(r);
      if (here) {
        own.block(0).push_back(r);
        own_power += r.power;
      }
    }
    const double t = 1e-4 * (step + 1), dt = 1e-4;
    serial.record({t, dt, all, walls, every, 0, every.size(), power, nullptr});
    split.record({t, dt, mine, walls, own, 0, own.size(), own_power, &slabs});
    if (step == 1)
      expect_equal_to_round_off(flat(split.window()), flat(serial.window()), "first half");
  }
  const std::vector<double> whole = flat(split.window());
  expect_equal_to_round_off(whole, flat(serial.window()), "whole window");
  // Every rank holds the same window.
  std::vector<double> first = whole;
  MPI_Bcast(first.data(), static_cast<int>(first.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_EQ(first, whole);
}

// The compressed lattice on slabs: each rank samples the pairs and wall contacts it computes, and
// the stress summed over the ranks is the one process's, bin by bin.
TEST(CoarseGrainedStressOnRanks, SumsOverTheRanksToWhatOneProcessMeasures)
{
  using Lattice = test::CompressedLattice;
  const auto sampled = [](bool distributed) {
    dem::DemSystem dem(Lattice::settings(), Lattice::materials());
    if (distributed)
      dem.set_decomposition(
          std::make_unique<dem::mpi::SlabDecomposition>(MPI_COMM_WORLD, 0.0, Lattice::box, true));
    Lattice::fill(dem);
    dem.keep_pair_forces(true);
    dem.step();
    const BeltWall wall = Lattice::belt_wall(2);
    const BeltWaveMotion motion(wall, Frame::lab, PeriodicBeltField(5, 2, Lattice::box / 2));
    CoarseGrainedStress stress({{0.0, 0.0}, {0.3 * Lattice::ny * Lattice::dy, 0.0}}, 4,
                               Lattice::box / 2, 2, 0.006);
    stress.sample(dem, motion);
    stress.sum_over_ranks(dem);
    std::vector<double> out;
    for (std::size_t p = 0; p < 2; ++p)
      for (std::size_t b = 0; b < 4; ++b)
        for (int span = 0; span < 2; ++span) {
          const dem::Mat3 s = stress.mean(p, b, span);
          out.insert(out.end(), s.data(), s.data() + 9);
        }
    return out;
  };
  expect_equal_to_round_off(sampled(true), sampled(false), "stress");
}

TEST(SlabDecompositionBroadcast, GivesEveryRankRankZerosValues)
{
  int rank = 0;
  world(&rank);
  const dem::mpi::SlabDecomposition slabs(MPI_COMM_WORLD, 0.0, 1.0, true);
  std::vector<double> values{1.0 + rank, -2.5 * rank, 1e-300};
  slabs.broadcast(values, 0);
  EXPECT_EQ(values, (std::vector<double>{1.0, 0.0, 1e-300}));
}

} // namespace beltsim::coupling
