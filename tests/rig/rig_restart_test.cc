// `beltsim rig` restart read-back: 2 cycles straight against 1, restart, 1 more.  The
// straight run writes a checkpoint at N/2 too, because writing a restart rebuilds the neighbour
// lists (dem/system/restart.h); after that both runs must agree bit for bit.
#include "tests/app/run_beltsim.h"
#include "tests/rig/short_rig.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace beltsim::test {
namespace {

TEST(RigRestart, ContinuesBitIdentically)
{
  const std::string straight = fresh_directory("rig_restart_straight");
  const std::string first = fresh_directory("rig_restart_first_half");
  const std::string second = fresh_directory("rig_restart_second_half");
  const ProcessResult a = run_beltsim(short_rig +
                                      "--set measurement/cycles=2 --set "
                                      "\"restart/checkpoint interval=1\" --output " +
                                      straight);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const ProcessResult b = run_beltsim(short_rig + "--set measurement/cycles=1 --output " + first);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  ASSERT_TRUE(std::filesystem::exists(first + "/restart.bin"));
  const ProcessResult c =
      run_beltsim(short_rig + "--set measurement/cycles=2 --set \"restart/file=" + first +
                  "/restart.bin\" --output " + second);
  ASSERT_EQ(c.exit_code, 0) << c.err;

  // Pad series with 17 significant digits: identical, the samples after the restart included.
  // (Any difference in the particle state would grow into the pad forces within a few hundred
  // steps.)  The final restart files too, byte for byte: particles, histories and every
  // sensor's state.
  const std::string pads = read(straight + "/pads.csv");
  EXPECT_GT(pads.size(), 200u * 4 * 17); // 200 samples of four pads
  EXPECT_EQ(pads, read(second + "/pads.csv"));
  EXPECT_EQ(read(straight + "/restart.bin"), read(second + "/restart.bin"));
  // The continued run measured only the second half itself: its summary must still cover all,
  // from the profiles' force-time integrals that the restart carried.
  const auto sa = a.summary(), sc = c.summary();
  EXPECT_EQ(sc["cycles_run"], 2.0);
  EXPECT_EQ(sa["particles"], sc["particles"]);
  const auto expect_same_profiles = [&](const nlohmann::json& x, const nlohmann::json& y) {
    for (const char* key : {"open_profile_Pa", "closed_profile_Pa"}) {
      const std::vector<double> px = x[key], py = y[key];
      ASSERT_EQ(px.size(), py.size());
      for (std::size_t k = 0; k < px.size(); ++k)
        EXPECT_NEAR(py[k], px[k], 1e-9 * (1.0 + std::abs(px[k]))) << key << " bin " << k;
    }
  };
  expect_same_profiles(sa, sc);
  EXPECT_EQ(sa["pads"]["bottom"]["open_mean_Pa"], sc["pads"]["bottom"]["open_mean_Pa"]);

  // A restart that is already complete runs no further step.
  const ProcessResult d =
      run_beltsim(short_rig + "--set measurement/cycles=2 --set \"restart/file=" + straight +
                  "/restart.bin\" --output " + fresh_directory("rig_restart_done"));
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(d.summary()["cycles_run"], 2.0);
  expect_same_profiles(sa, d.summary());
}

TEST(RigRestart, CtrlCStopsTheRunWithExitCode130AndARestartFile)
{
  const std::string dir = fresh_directory("rig_interrupted");
  const ProcessResult r = run_beltsim(short_rig + "--set measurement/cycles=1000 --output " + dir,
                                      "timeout --preserve-status -s INT 8");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/restart.bin"));
}

TEST(RigRestart, RejectsAMissingFile)
{
  const ProcessResult r =
      run_beltsim(short_rig + "--set \"restart/file=/nonexistent/restart.bin\"");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("restart/file"), std::string::npos) << r.err;
}

} // namespace
} // namespace beltsim::test
