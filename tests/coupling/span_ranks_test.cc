// `beltsim span` on MPI ranks (mpiexec -np N, oversubscribed on a 2-core machine): the CI case
// (cases/span_river_sand_ci.prm), shortened (below), serially and on 1, 2 and 3 ranks, and the
// span's behaviour on ranks at bad input and Ctrl-C.  The DEM runs on slabs, the FE on rank 0.
//
// One rank runs the serial code, so its summary must equal the serial run's to the last digit.
// Other rank counts agree with it within the seed spread (tests/app/runs_on_ranks.h), sigma over
// the seeds 1-6 of the shortened case run serially (docs/coupling.md, "On MPI ranks").
#include "tests/app/runs_on_ranks.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace beltsim::test {
namespace {

const std::string mpiexec = BELTSIM_MPIEXEC " -np ";
const std::string span_case = "span " BELTSIM_SOURCE_DIR "/cases/span_river_sand_ci.prm ";
// A 0.3 + 0.1 s fill (the pour lands within 0.25 s), a 0.1 s speed ramp and two iterations: the
// second window runs on the relaxed FE shape that rank 0 solved and every rank took.
const std::string shortened = "--set threads=1 --set \"fill/settle time=0.3\" "
                              "--set \"fill/resettle time=0.1\" "
                              "--set \"coupling/speed ramp time=0.1\" "
                              "--set \"coupling/max iterations=2\" ";

// Seeds 1-6 (means in brackets).  The sag is the FE's under the second window's loads; K of the
// first window (the idler shape) bins the coarse-grained stress along the whole box.
const std::vector<SeedSpread> compared = {
    {"/midspan_sag_m", 4.52e-5},       // (3.867 mm)
    {"/mean_wing_pressure_Pa", 15.1},  // (760 Pa)
    {"/rigid_lateral_ratio", 0.0510},  // (0.935)
    {"/belt_vertical_load_N", 1.08},   // (294.0 N)
    {"/flexure_resistance_N", 0.0083}, // (0.232 N)
    {"/particles", 10.0},              // (2760)
};

// The serial run and the runs on 1, 2 and 3 ranks; exit 1: not converged within the two
// iterations, which the comparison does not need.
const RunsOnRanks& runs()
{
  static const RunsOnRanks r(BELTSIM_MPIEXEC, span_case + shortened, "span_ranks", {0, 1});
  return r;
}

const nlohmann::json& summary(int np)
{
  return runs().summary(np);
}

// The summary without what depends on the machine rather than on the physics.
nlohmann::json physics(nlohmann::json s)
{
  for (const char* key : {"dem_s", "fe_s", "coupling_s", "output_dir"})
    s.erase(key);
  for (nlohmann::json& h : s.at("history"))
    for (const char* key : {"dem_s", "fe_s"})
      h.erase(key);
  return s;
}

TEST(SpanOnRanks, OneRankIsTheSerialRunToTheLastDigit)
{
  EXPECT_EQ(physics(summary(1)), physics(summary(0)));
  EXPECT_EQ(summary(1)["ranks"], 1);
}

TEST(SpanOnRanks, ResultsAgreeWithTheSerialRunWithinTheSeedSpread)
{
  for (int np : {2, 3}) {
    const nlohmann::json& s = summary(np);
    EXPECT_EQ(s["ranks"], np);
    EXPECT_EQ(s["iterations"], summary(0)["iterations"]) << np;
    EXPECT_EQ(s["particles_lost"], 0) << np;
    EXPECT_EQ(s["wall_contacts_dropped"], 0) << np;
    // The belt carries the material, summed over the ranks on both sides (span_test.cc, 4.).
    EXPECT_NEAR(at(s, "/belt_vertical_load_N"), at(s, "/material_weight_N"),
                0.01 * at(s, "/material_weight_N"))
        << np;
    expect_within_seed_spread(runs(), np, compared);
  }
}

TEST(SpanOnRanks, OnlyRankZeroWritesAndParticlesArePiecesPerRank)
{
  summary(2); // the runs, if no test before made them
  const std::filesystem::path serial = "test-output/span_ranks_np0",
                              two = "test-output/span_ranks_np2";
  for (const char* f :
       {"summary.json", "span.h5", "belt.pvd", "particles.pvd", "walls.pvd", "span_states.png",
        "parameters.prm", "span_particles.pvtu", "span_particles_0.vtu", "span_particles_1.vtu",
        "snapshots/particles_000000.pvtu", "snapshots/particles_000000_1.vtu"})
    EXPECT_TRUE(std::filesystem::exists(two / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(two / "span_particles.vtu"));
  EXPECT_TRUE(std::filesystem::exists(two / "restart.bin")); // all ranks' particles, by rank 0
  EXPECT_TRUE(std::filesystem::exists(serial / "span_particles.vtu"));
  EXPECT_TRUE(std::filesystem::exists(serial / "restart.bin"));
}

// One iteration on 2 ranks, then its restart.bin continued to the second: on 2 ranks it is the
// straight run on 2 ranks (which wrote a checkpoint after its first iteration too) in every
// result; on 3 ranks and serially it is the same physics, within the seed spread.
TEST(SpanOnRanks, ARestartContinuesOnTheSameRanksBitIdenticallyAndOnOthersWithinTheSeedSpread)
{
  const std::string first = fresh_directory("span_ranks_first");
  const ProcessResult a = run_beltsim(
      span_case + shortened + "--set \"coupling/max iterations=1\" --json --output " + first,
      mpiexec + "2");
  ASSERT_TRUE(a.exit_code == 0 || a.exit_code == 1) << a.err;
  ASSERT_TRUE(std::filesystem::exists(first + "/restart.bin"));
  const nlohmann::json& straight = summary(2);
  for (int np : {2, 3, 1}) {
    const std::string dir = fresh_directory("span_ranks_continued_np" + std::to_string(np));
    const ProcessResult c = run_beltsim(span_case + shortened + "--set \"restart/file=" + first +
                                            "/restart.bin\" --json --output " + dir,
                                        np == 1 ? "" : mpiexec + std::to_string(np));
    ASSERT_TRUE(c.exit_code == 0 || c.exit_code == 1) << c.err;
    nlohmann::json s = c.summary();
    EXPECT_EQ(s["iterations"], straight["iterations"]) << np;
    if (np == 2) { // every result; the rebuild count is this process's own
      nlohmann::json expected = physics(straight);
      s.erase("neighbour_rebuilds");
      expected.erase("neighbour_rebuilds");
      EXPECT_EQ(physics(s), expected);
      continue;
    }
    for (const SeedSpread& r : compared)
      EXPECT_NEAR(at(s, r.pointer), at(straight, r.pointer), 4.0 * std::sqrt(2.0) * r.sigma)
          << r.pointer << " continued on " << np << " ranks";
  }
}

TEST(SpanOnRanksInput, ARestartFileOfAnotherSceneIsBadInputOnEveryRank)
{
  const std::string dir = fresh_directory("span_ranks_restart");
  const ProcessResult r = run_beltsim(span_case +
                                          "--set \"restart/file=" BELTSIM_SOURCE_DIR
                                          "/cases/span_river_sand_ci.prm\" --output " +
                                          dir,
                                      mpiexec + "2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("restart/file"), std::string::npos) << r.err;
}

TEST(SpanOnRanksInput, CtrlCOnOneRankStopsAllAfterTheSameStepAndWrites)
{
  // Ctrl-C reaches rank 1 alone two seconds after rank 0 wrote parameters.prm, in the fill.
  // Without the agreed stop rank 1 leaves and the others wait for it in the next reduction
  // until ctest's timeout.
  const std::string dir = fresh_directory("span_ranks_interrupt");
  const nlohmann::json summary = interrupted_on_one_of_two_ranks(
      BELTSIM_MPIEXEC, span_case + "--set threads=1", dir, "parameters.prm", 2);
  ASSERT_FALSE(summary.is_null());
  EXPECT_EQ(summary["ranks"], 2);
  EXPECT_TRUE(std::filesystem::exists(dir + "/span_particles_1.vtu"));
}

} // namespace
} // namespace beltsim::test
