// `beltsim diagnose` on MPI ranks: each simulation runs whole on one rank (app/rig_run_batch.h),
// so the diagnosis on 1, 2 and 3 ranks is the serial one, value for value.  With kept packings,
// on 2 ranks the perturbed runs of a DEM mechanism start from packings the other rank filled.
#include "tests/app/runs_on_ranks.h"
#include "tests/app/tiny_diagnosis.h"

#include <gtest/gtest.h>

namespace beltsim::test {
namespace {

const std::string mpiexec = BELTSIM_MPIEXEC;

TEST(DiagnoseOnRanks, GivesTheSerialDiagnosisOnOneTwoAndThreeRanks)
{
  const RunsOnRanks runs(mpiexec + " ",
                         "diagnose " + tiny_rig + tiny_diagnosis +
                             "--set \"diagnosis/signature packing=kept\" " +
                             tiny_recordings("diagnose_ranks_synth"),
                         "diagnose_ranks");
  const nlohmann::json& serial = runs.summary(0);
  EXPECT_EQ(serial["simulations"].get<int>(), 5); // 3 seeds, 2 perturbed
  for (int np = 1; np <= 3; ++np) {
    const nlohmann::json& on_ranks = runs.summary(np);
    EXPECT_EQ(on_ranks["ranks"].get<int>(), np);
    for (const auto& [key, value] : serial.items())
      if (key != "wall_s" && key != "ranks" && key != "output_dir")
        EXPECT_EQ(on_ranks[key], value) << key << " on " << np << " ranks";
  }
}

TEST(DiagnoseOnRanks, BadInputExitsTwoOnEveryRank)
{
  const ProcessResult r =
      run_beltsim("diagnose " + tiny_rig + tiny_diagnosis +
                      "--set \"diagnosis/signature seeds=4\" --recording \"left bottom=" +
                      BELTSIM_SOURCE_DIR "/tests/recordings/data/iscan-7.50-left_bottom.csv\"",
                  mpiexec + " -np 2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("diagnosis/signature seeds"), std::string::npos) << r.err;
}

// Ctrl-C on rank 1 alone stops its run; rank 0 learns it at the end of the batch and every rank
// exits 130: no rank waits for a result that will not come.
TEST(DiagnoseOnRanks, CtrlCOnOneRankStopsEveryRank)
{
  const std::string dir = fresh_directory("diagnose_ranks_interrupt");
  const ProcessResult r =
      run_beltsim("diagnose " + tiny_rig + tiny_diagnosis +
                      tiny_recordings("diagnose_ranks_synth") + "--output " + dir,
                  "bash " BELTSIM_SOURCE_DIR "/tests/rig/interrupt_one_rank.sh " + dir +
                      "/parameters.prm 1 " + mpiexec + " -np 2");
  EXPECT_EQ(r.exit_code, 130) << r.err;
}

} // namespace
} // namespace beltsim::test
