// Restart files on ranks (dem/system/restart.h), under mpiexec -np 3.  The serial restart test's
// scene (../system/restart_scene.h: 1000 polydisperse spheres with friction and rolling
// resistance on a rocking mesh floor, periodic along x, a pad and a two-window load profile)
// runs on ranks 0 and 1, faces balanced every 3 rebuilds, writes a restart file at step 8100
// (mid-way through pad sample 40) and runs on to step 12000.  The file then continues for the
// same 3900 steps on the same 2 ranks, on all 3 and serially.
#include "../system/restart_scene.h"
#include "dem/system/restart.h"
#include "mpi_test_helpers.h"

#include <cmath>
#include <gtest/gtest.h>
#include <mpi.h>
#include <numeric>
#include <sstream>

namespace beltsim::dem {

namespace {

using test::decompose;
using test::gather_by_id;
using test::rank_zero;
using test::world_size;

const long steps_before = 8100, steps_after = 3900;

// What a run ends with, over all its ranks, by particle id.
struct Outcome
{
  std::vector<Vec3> x, v, omega;
  TimeSeries pad;
  std::vector<double> profile_all, profile_band;
  std::size_t particles = 0, removed = 0;
  double kinetic_energy = 0.0;
};

Outcome outcome(const DemSystem& dem, MPI_Comm comm)
{
  const DemSystem::Totals t = dem.totals_over_ranks();
  const auto n_ids = static_cast<std::size_t>(dem.next_id());
  return {gather_by_id(dem, dem.particles().x, n_ids, comm),
          gather_by_id(dem, dem.particles().v, n_ids, comm),
          gather_by_id(dem, dem.particles().omega, n_ids, comm),
          test::pad_of(dem).pressure(),
          test::profile_of(dem).pressure(0),
          test::profile_of(dem).pressure(1),
          t.particles,
          t.removed,
          dem.kinetic_energy()};
}

// The scene on the ranks of `comm` (MPI_COMM_SELF: the serial code).
DemSystem scene_on(MPI_Comm comm)
{
  DemSystem dem = test::restart_scene_with_sensors();
  decompose(dem, 0.0, 0.03, 3, comm);
  return dem;
}

// The file continued for steps_after on the ranks of `comm`.
Outcome continued(const std::string& file, MPI_Comm comm)
{
  DemSystem dem = scene_on(comm);
  std::istringstream in(file, std::ios::binary);
  agree_on_errors(dem, [&] { read_restart(dem, in); });
  dem.run(steps_after);
  return outcome(dem, comm);
}

double mean_after_restart(const TimeSeries& pad)
{
  const double t_restart = steps_before * 1e-5;
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < pad.time.size(); ++k)
    if (pad.time[k] > t_restart + 1e-3) { // the samples wholly after it
      sum += pad.value[k];
      ++n;
    }
  return sum / n;
}

double mean(const std::vector<double>& v)
{
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

class RestartOnRanks : public ::testing::Test
{
protected:
  // Ranks 0 and 1 run straight through and write the file on the way; every rank gets it.
  static void SetUpTestSuite()
  {
    if (world_size() != 3)
      return;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_split(MPI_COMM_WORLD, rank < 2 ? 0 : MPI_UNDEFINED, rank, &two_);
    if (two_ != MPI_COMM_NULL) {
      DemSystem dem = scene_on(two_);
      dem.run(steps_before);
      std::ostringstream out(std::ios::binary);
      write_restart(dem, out);
      file_ = out.str();
      dem.run(steps_after);
      straight_ = outcome(dem, two_);
    }
    long size = static_cast<long>(file_.size());
    MPI_Bcast(&size, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    file_.resize(static_cast<std::size_t>(size));
    MPI_Bcast(file_.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD);
  }
  static void TearDownTestSuite()
  {
    if (two_ != MPI_COMM_NULL)
      MPI_Comm_free(&two_);
  }
  void SetUp() override
  {
    if (world_size() != 3)
      FAIL() << "needs 3 MPI ranks, not " << world_size()
             << " (ctest: dem_mpi_restart_on_ranks_test runs it on 3)";
  }

  static inline MPI_Comm two_ = MPI_COMM_NULL;
  static inline std::string file_;
  static inline Outcome straight_; // on rank 0 and 1
};

TEST_F(RestartOnRanks, TheSameRankCountContinuesBitIdentically)
{
  // Every rank its own part back, and the faces with the balancer's rebuild counter: with the
  // counter not restored (a scratch build) the faces move at other rebuilds and particle 0
  // differs.
  if (two_ == MPI_COMM_NULL)
    return;
  const Outcome b = continued(file_, two_);
  ASSERT_EQ(b.particles + b.removed, b.x.size());
  EXPECT_EQ(b.particles, straight_.particles);
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    ASSERT_EQ(b.x[i], straight_.x[i]) << "particle " << i;
    ASSERT_EQ(b.v[i], straight_.v[i]) << "particle " << i;
    ASSERT_EQ(b.omega[i], straight_.omega[i]) << "particle " << i;
  }
  // The pad, its sample across the restart included (each rank's partial impulse summed).
  ASSERT_EQ(b.pad.value.size(), 60u); // 12000 steps in samples of 2 ms
  EXPECT_EQ(b.pad.time, straight_.pad.time);
  EXPECT_EQ(b.pad.value, straight_.pad.value);
  EXPECT_EQ(b.profile_all, straight_.profile_all);
  EXPECT_EQ(b.profile_band, straight_.profile_band);
}

TEST_F(RestartOnRanks, AnotherRankCountContinuesWithTheSamePhysics)
{
  // On 3 ranks and serially the force sums run in another order, and the heap's chaos turns
  // that round-off into another trajectory.  The tolerances are that chaos: nine serial
  // continuations of the file, particle 0 nudged by 0 to 8e-12 m, gave standard deviations of
  // 0.072 Pa (the pad's mean over the samples after the restart, mean 152.1 Pa), 0.013 Pa (the
  // load profile's mean over bins and the whole run, 114.9 Pa) and 7.9e-8 J (kinetic energy at
  // the end, 7.04e-5 J); two runs differ by 4 sqrt(2) sigma at most but for one in 10^4.  The
  // sample that straddles the restart (100 of its 200 steps before) agreed to all 17 digits in
  // those nine and on 3 ranks: we allow 1e-9 of it.  With the pair histories dropped on the
  // way into the new slabs (a scratch build) the 3-rank run missed all four: by 0.87 Pa,
  // 0.25 Pa, 1.6e-6 J and 4e-4 of the straddling sample.
  const Outcome three = continued(file_, MPI_COMM_WORLD);
  if (!rank_zero())
    return;
  const Outcome serial = continued(file_, MPI_COMM_SELF);
  const double sqrt2 = std::sqrt(2.0);
  const std::size_t straddling = 40;
  for (const auto& [name, c] : {std::pair{"3 ranks", three}, std::pair{"serial", serial}}) {
    std::printf("%s: pad after the restart %.3f Pa (straight %.3f), straddling sample %.17g Pa "
                "(%.17g), profile %.4f Pa (%.4f), kinetic energy %.4e J (%.4e)\n",
                name, mean_after_restart(c.pad), mean_after_restart(straight_.pad),
                c.pad.value[straddling], straight_.pad.value[straddling], mean(c.profile_all),
                mean(straight_.profile_all), c.kinetic_energy, straight_.kinetic_energy);
    // Every particle once: none lost or doubled on the way into the new slabs.
    EXPECT_EQ(c.particles + c.removed, c.x.size()) << name;
    ASSERT_EQ(c.pad.value.size(), straight_.pad.value.size()) << name;
    for (std::size_t k = 0; k < straddling; ++k) // the file's samples
      EXPECT_EQ(c.pad.value[k], straight_.pad.value[k]) << name << " sample " << k;
    EXPECT_NEAR(c.pad.value[straddling], straight_.pad.value[straddling],
                1e-9 * straight_.pad.value[straddling])
        << name;
    EXPECT_NEAR(mean_after_restart(c.pad), mean_after_restart(straight_.pad), 4 * sqrt2 * 0.072)
        << name;
    EXPECT_NEAR(mean(c.profile_all), mean(straight_.profile_all), 4 * sqrt2 * 0.013) << name;
    EXPECT_NEAR(c.kinetic_energy, straight_.kinetic_energy, 4 * sqrt2 * 7.9e-8) << name;
  }
}

TEST_F(RestartOnRanks, AFailureOnOneRankReachesEveryRank)
{
  // Rank 1 alone cannot read; every rank throws, none waits for it in a collective.
  DemSystem dem = scene_on(MPI_COMM_WORLD);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  try {
    agree_on_errors(dem, [&] {
      if (rank == 1)
        throw std::runtime_error("rank 1's own reason");
    });
    ADD_FAILURE() << "rank " << rank << " did not throw";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              rank == 1 ? "rank 1's own reason" : "rank 1 failed (its message says why)");
  }
  // Afterwards the ranks are in step: a collective completes.
  EXPECT_EQ(dem.sum_over_ranks(1.0), 3.0);
}

// A sensor whose state is its rank's own (as a pad's partial impulse was): one copy of it in a
// file would restart the other ranks wrong.
class PerRankSensor final : public Sensor
{
public:
  explicit PerRankSensor(int rank) : rank_(rank) {}
  std::string name() const override { return "per rank"; }
  void record(const SensorContext&) override {}
  std::vector<const TimeSeries*> series() const override { return {}; }
  void write_state(OutputArchive& out) const override { out.put(rank_); }
  void read_state(InputArchive& in) override { rank_ = in.get<int>(); }

private:
  int rank_;
};

TEST_F(RestartOnRanks, ASensorWhoseStateDiffersBetweenRanksIsRefusedOnEveryRank)
{
  DemSystem dem = scene_on(MPI_COMM_WORLD);
  dem.add_sensor(std::make_unique<PerRankSensor>(dem.decomposition()->rank()));
  dem.run(10);
  std::ostringstream out(std::ios::binary);
  try {
    write_restart(dem, out);
    ADD_FAILURE() << "written";
  } catch (const std::logic_error& error) {
    EXPECT_NE(std::string(error.what()).find("sensor 'per rank'"), std::string::npos)
        << error.what();
    EXPECT_EQ(std::string(error.what()).find("floor pad"), std::string::npos) << error.what();
  }
  EXPECT_EQ(dem.sum_over_ranks(1.0), 3.0); // every rank threw: they are still in step
}

} // namespace
} // namespace beltsim::dem
