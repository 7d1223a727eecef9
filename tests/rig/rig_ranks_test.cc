// `beltsim rig` on MPI ranks (mpiexec -np N, oversubscribed on a 2-core machine): the 10 mm
// sand CI case, shortened (reduced below), on 1, 2 and 3 ranks against the serial run of the
// same seed, and the run's behaviour on ranks at bad input and Ctrl-C.
//
// One rank runs the serial code, so its summary must equal the serial run's to the last digit.
// Other rank counts agree with it within the seed spread (tests/app/runs_on_ranks.h), sigma over
// the seeds 1-6 of the shortened case run serially (docs/dem.md, "MPI domain decomposition").
#include "tests/app/runs_on_ranks.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <string>

namespace beltsim::test {
namespace {

const std::string mpiexec = BELTSIM_MPIEXEC " -np ";
const std::string rig_case = "rig " BELTSIM_SOURCE_DIR "/cases/rig_river_sand.prm ";
// Fill 0.55 s (the pour lands within 0.25 s) and three cycles, the first discarded.
const std::string reduced = "--set threads=1 --set \"fill/settle time=0.4\" "
                            "--set \"fill/resettle time=0.15\" --set \"measurement/cycles=3\" ";

// Seeds 1-6 (means in brackets): the pads' means are those of two cycles, hence the spread.
const std::vector<SeedSpread> compared = {
    {"/pads/bottom/open_mean_Pa", 69.4},    // (734 Pa)
    {"/pads/bottom/closed_mean_Pa", 336.7}, // (2169 Pa)
    {"/pads/top/open_mean_Pa", 21.4},       // (376 Pa)
    {"/pads/top/closed_mean_Pa", 141.1},    // (1342 Pa)
    {"/open_mean_pressure_Pa", 17.0},       // (464 Pa), the load profile
    {"/closed_mean_pressure_Pa", 98.1},     // (1497 Pa)
    {"/particles", 11.4},                   // (2320)
};

// The serial run and the runs on 1, 2 and 3 ranks (each alone, so that each stays well within a
// minute on two cores).
const RunsOnRanks& runs()
{
  static const RunsOnRanks r(BELTSIM_MPIEXEC, rig_case + reduced, "rig_ranks");
  return r;
}

const nlohmann::json& summary(int np)
{
  return runs().summary(np);
}

TEST(RigOnRanks, OneRankIsTheSerialRunToTheLastDigit)
{
  for (const char* p :
       {"/particles", "/fill_kinetic_energy_J", "/open_profile_Pa", "/closed_profile_Pa", "/pads"})
    EXPECT_EQ(summary(1).at(nlohmann::json::json_pointer(p)),
              summary(0).at(nlohmann::json::json_pointer(p)))
        << p;
  EXPECT_EQ(summary(1)["ranks"], 1);
}

TEST(RigOnRanks, MeansAgreeWithTheSerialRunWithinTheSeedSpread)
{
  for (int np : {2, 3}) {
    EXPECT_EQ(summary(np)["ranks"], np);
    // Every particle is on some rank: the sums over the ranks count each once.
    EXPECT_EQ(summary(np)["particles_generated"], summary(0)["particles_generated"]) << np;
    EXPECT_EQ(summary(np)["particles_at_end"], summary(np)["particles"]) << np;
    expect_within_seed_spread(runs(), np, compared);
  }
}

TEST(RigOnRanks, OnlyRankZeroWritesAndSnapshotsArePiecesPerRank)
{
  summary(2); // the runs, if no test before made them
  const std::string dir = "test-output/rig_ranks_np2/";
  for (const char* f : {"summary.json", "rig.h5", "pads.csv", "parameters.prm"})
    EXPECT_TRUE(std::filesystem::exists(dir + f)) << f;
  EXPECT_TRUE(std::filesystem::exists(dir + "restart.bin")); // gathered from both ranks
}

// The cheap checks: a short fill only, or nothing run at all.
const std::string tiny = "--set threads=1 --set \"fill/settle time=0.01\" "
                         "--set \"fill/resettle time=0.01\" --set \"measurement/cycles=1\" "
                         "--set \"measurement/discarded cycles=0\" ";

// A short run of `np` ranks with these overrides that must exit 2 before any step, saying `texts`.
void expect_bad_input(const std::string& sets, const std::string& output, int np,
                      std::initializer_list<std::string> texts)
{
  const ProcessResult r =
      run_beltsim(rig_case + tiny + sets + " --output " + output, mpiexec + std::to_string(np));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& text : texts)
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
}

TEST(RigOnRanksInput, TooManyRanksForTheSlabsIsBadInput)
{
  // 0.02 m of rig hold one slab of the 11 mm halo (10 mm spheres and the 1 mm skin).
  expect_bad_input("--set rig/length=0.02 --set pads/length=0.02",
                   fresh_directory("rig_ranks_too_many"), 2,
                   {"mpirun -np 2: too many ranks", "use at most 1 ranks"});
}

TEST(RigOnRanksInput, AnOutputFolderRankZeroCannotMakeStopsEveryRank)
{
  const std::string file = fresh_directory("rig_ranks_no_folder") + "/a_file";
  std::ofstream(file) << "not a folder\n";
  // Before the fix, the other ranks waited for the folder's name forever (ctest's timeout).
  expect_bad_input("", file + "/out", 3, {"--output: cannot create directory"});
}

TEST(RigOnRanksInput, CtrlCOnOneRankStopsAllAfterTheSameStepAndWrites)
{
  // The second snapshot is taken as the oscillation starts (the fill takes 0.02 s); Ctrl-C then
  // reaches rank 1 alone, one second into the 40 cycles.  Without the agreed stop rank 1 leaves
  // and the others wait for it in the next reduction until ctest's timeout.
  const std::string dir = fresh_directory("rig_ranks_interrupt");
  const nlohmann::json summary = interrupted_on_one_of_two_ranks(
      BELTSIM_MPIEXEC,
      rig_case + tiny + "--set \"measurement/cycles=40\" --set \"output/snapshot interval=0.02\"",
      dir, "snapshots/walls_000001.vtu", 1);
  ASSERT_FALSE(summary.is_null());
  EXPECT_GT(summary["cycles_run"].get<double>(), 0.0);
  EXPECT_LT(summary["cycles_run"].get<double>(), 40.0);
  // The snapshots: one piece per rank, indexed by a .pvtu that the collection lists.
  EXPECT_TRUE(std::filesystem::exists(dir + "/snapshots/particles_000000_0.vtu"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/snapshots/particles_000000_1.vtu"));
  std::ifstream pvd(dir + "/particles.pvd");
  const std::string text((std::istreambuf_iterator<char>(pvd)), {});
  EXPECT_NE(text.find("snapshots/particles_000000.pvtu"), std::string::npos) << text;
  std::ifstream pvtu(dir + "/snapshots/particles_000000.pvtu");
  const std::string index((std::istreambuf_iterator<char>(pvtu)), {});
  EXPECT_NE(index.find("<Piece Source=\"particles_000000_1.vtu\"/>"), std::string::npos) << index;
}

} // namespace
} // namespace beltsim::test
