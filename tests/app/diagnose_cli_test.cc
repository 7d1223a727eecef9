// `beltsim synth` then `beltsim diagnose` end to end on a cheap 10 mm rig case (5 Hz, short
// settling), and their input validation: bad input exits 2 before anything runs, naming the
// parameter or file.
#include "tests/app/run_beltsim.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

namespace beltsim::test {
namespace {

const std::string rig_case = BELTSIM_SOURCE_DIR "/cases/rig_river_sand.prm ";
const std::string sample = BELTSIM_SOURCE_DIR "/tests/recordings/data/iscan-7.50-left_bottom.csv";

// Ten 0.2 s cycles after a short fill: the cheapest rig that still has a start-up cycle to drop,
// 3 training cycles, a gap, 3 held-out cycles and one for the alignment.
const std::string cheap = "--set threads=1 --set rig/frequency=5 --set \"fill/settle time=0.1\" "
                          "--set \"fill/resettle time=0.05\" --set measurement/cycles=10 ";

void expect_bad_input(const std::string& arguments, const std::string& named)
{
  const ProcessResult r = run_beltsim(arguments + " --check");
  EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << arguments << "\n" << r.err;
}

TEST(DiagnoseCommand, RejectsBadInputNamingTheParameterOrFile)
{
  const std::string d = "diagnose " + rig_case;
  expect_bad_input(d, "diagnosis/recordings");
  expect_bad_input(d + "--recording \"left botom=" + sample + "\"", "left botom");
  expect_bad_input(d + "--recording \"left bottom=/nonexistent.csv\"", "/nonexistent.csv");
  expect_bad_input(d + "--recording \"left bottom=" + sample + "\"", "holds 0.6 cycles");
  expect_bad_input(d + "--set \"diagnosis/mechanisms=gain\" --recording \"left bottom=" + sample +
                       "\"",
                   "unknown mechanism 'gain'");
  expect_bad_input(d + "--set diagnosis/seeds=2 --recording \"left bottom=" + sample + "\"",
                   "diagnosis/seeds");
  expect_bad_input(d + "--set \"diagnosis/signature packing=refilled\" --recording \"left bottom=" +
                       sample + "\"",
                   "diagnosis/signature packing");
  expect_bad_input(d + "--set diagnosis/refinements=9 --recording \"left bottom=" + sample + "\"",
                   "diagnosis/refinements");
  expect_bad_input(d + "--set \"diagnosis/contest share=1.5\" --recording \"left bottom=" + sample +
                       "\"",
                   "diagnosis/contest share");
  expect_bad_input(d + "--set diagnosis/partners=-1 --recording \"left bottom=" + sample + "\"",
                   "diagnosis/partners");
  expect_bad_input("rig " + rig_case + "--recording \"left bottom=" + sample + "\"",
                   "--recording is an option of beltsim diagnose");
  expect_bad_input("synth " + rig_case + "--set restart/file=/tmp/restart.bin", "restart/file");
  expect_bad_input("synth " + rig_case + "--set synth/effect=cohesion", "synth/effect size");
  expect_bad_input("synth " + rig_case + "--set synth/effect=sensor_glue", "synth/effect");
  expect_bad_input("synth " + rig_case + "--set \"synth/effect=sensor_gain, sensor_gain\"",
                   "synth/effect: 'sensor_gain' is given twice");
  expect_bad_input("synth " + rig_case +
                       "--set \"synth/effect=sensor_gain, sensor_creep\" "
                       "--set \"synth/effect size=1.05\"",
                   "synth/effect size: '1.05' has 1 of the 2 values");
  // A gain of 0.1 read as a change: out of range, known before any run.
  expect_bad_input("synth " + rig_case +
                       "--set synth/effect=sensor_gain --set \"synth/effect size=0.1\"",
                   "lies outside sensor/gain");
}

// The commands end to end on a hysteresis of 25 % over-read while unloading, about three times
// its detection limit on this case, in recordings of other packings at the case's time step.
// This checks the commands (files, keys, the mismatch found, the candidate scored), not the
// verdict: the truth's packing reads up to 350 Pa higher on the left bottom pad than the three
// seeds suggest, and the diagnosis named sensor_nonlinearity (docs/diagnosis.md, Measured).  The
// method's proof on concealed effects is tests/diagnosis/diagnosis_test.cc.
TEST(DiagnoseCommand, NamesAHysteresisInSynthesisedRecordings)
{
  const std::string dir = fresh_directory("diagnose_cli");
  const ProcessResult s =
      run_beltsim("synth " + rig_case + cheap +
                  "--set synth/effect=sensor_hysteresis --set \"synth/effect size=0.25\" "
                  "--set \"synth/time step factor=1\" --json --output " +
                  dir + "/synth");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto truth = s.summary();
  EXPECT_GT(truth["rmse_increase"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / "synth" / "summary.json"));
  std::string recordings;
  for (const char* pad : {"left bottom", "left top", "right bottom", "right top"})
    recordings +=
        std::string(" --recording \"") + pad + "=" + truth["files"][pad].get<std::string>() + "\"";
  const ProcessResult r = run_beltsim("diagnose " + rig_case + cheap + "--set diagnosis/seeds=3" +
                                      recordings + " --json --output " + dir + "/d");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto d = r.summary();
  for (const char* key : {"mismatch", "located", "mechanism", "parameter", "estimate", "ci_low",
                          "ci_high", "ranking", "detection_limits", "heldout_rmse_before_Pa",
                          "heldout_rmse_after_Pa", "simulations", "wall_s"})
    EXPECT_TRUE(d.contains(key)) << key;
  // 3 base runs, then 3 per contender that runs refine (rig_compliance's stroke) and per
  // refinement of the fit after the contest's.
  int contested = 0, winner_contested = 0;
  for (const auto& r : d["ranking"])
    if (!r["contest_lm"].is_null()) {
      ++contested;
      winner_contested += r["mechanism"] == d["mechanism"];
    }
  EXPECT_EQ(d["simulations"].get<int>(),
            3 * (1 + contested + d["refinements"].get<int>() - winner_contested));
  EXPECT_TRUE(d["mismatch"].get<bool>()) << d["sentence"];
  bool scored = false;
  for (const auto& r : d["ranking"])
    scored = scored || (r["mechanism"] == "sensor_hysteresis" && r["lm"].get<double>() > 0.0);
  EXPECT_TRUE(scored) << d["ranking"];
  EXPECT_GT(d["detection_limits"]["sensor_hysteresis"].get<double>(), 0.0);
  // 8 cycles: one score alone needs |z| > 3 to reject, and its limits lie further out.
  EXPECT_GT(d["test_z"].get<double>(), 3.0);
  EXPECT_GT(d["detection_limits_at_test"]["sensor_hysteresis"].get<double>(),
            d["detection_limits"]["sensor_hysteresis"].get<double>());
  namespace fs = std::filesystem;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "d" / "diagnosis.md"));
  EXPECT_TRUE(fs::exists(fs::path(dir) / "d" / "summary.json"));
}

// Several effects at once, given in any order: hidden in the order of the rig (the sensor's gain
// before its hysteresis), each at its value, each with its own rise of the RMSE alone.
TEST(SynthCommand, HidesSeveralEffectsInTheOrderOfTheRig)
{
  const std::string dir = fresh_directory("synth_several");
  const ProcessResult s = run_beltsim("synth " + rig_case + cheap +
                                      "--set \"synth/effect=sensor_hysteresis, sensor_gain\" "
                                      "--set \"synth/effect size=0.25, 1.05\" --json --output " +
                                      dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto truth = s.summary();
  ASSERT_EQ(truth["effects"].size(), 2u) << truth;
  EXPECT_EQ(truth["effects"][0]["effect"], "sensor_gain");
  EXPECT_EQ(truth["effects"][0]["parameter"], "sensor/gain");
  EXPECT_NEAR(truth["effects"][0]["value"].get<double>(), 1.05, 1e-12);
  EXPECT_EQ(truth["effects"][1]["effect"], "sensor_hysteresis");
  EXPECT_NEAR(truth["effects"][1]["value"].get<double>(), 0.25, 1e-12);
  for (const auto& e : truth["effects"])
    EXPECT_GT(e["rmse_increase"].get<double>(), 0.0) << e;
  EXPECT_GT(truth["rmse_increase"].get<double>(), 0.0);
  for (const char* pad : {"left bottom", "left top", "right bottom", "right top"})
    EXPECT_TRUE(std::filesystem::exists(truth["files"][pad].get<std::string>())) << pad;
}

// A DEM mechanism end to end on DEM recordings: rolling friction 0.88 where the case has 0.68,
// synthesised from another packing (seed offset 1000) with TekScan noise, diagnosed with the
// defaults (6 seeds, 3 poured signature seeds, 2 refinements) among another DEM candidate and
// two sensor ones.  Measured (docs/diagnosis.md, the contest): LM 39.1 against end-wall
// friction's 17.5, first estimate 0.901, refined to 1.116 (CI 0.729-1.504); 18 simulations.
TEST(DiagnoseCommand, NamesAndSizesARollingResistanceInDemRecordings)
{
  const std::string dir = fresh_directory("diagnose_cli_rolling");
  const ProcessResult s = run_beltsim("synth " + rig_case + cheap +
                                      "--set synth/effect=rolling_resistance --set \"synth/effect "
                                      "size=0.88\" --set \"synth/time step factor=1\" --json "
                                      "--output " +
                                      dir + "/synth");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  std::string recordings;
  for (const char* pad : {"left bottom", "left top", "right bottom", "right top"})
    recordings += std::string(" --recording \"") + pad + "=" +
                  s.summary()["files"][pad].get<std::string>() + "\"";
  const ProcessResult r = run_beltsim(
      "diagnose " + rig_case + cheap +
      "--set \"diagnosis/mechanisms=rolling_resistance, end_wall_friction, sensor_gain, "
      "sensor_nonlinearity\"" +
      recordings + " --json --output " + dir + "/d");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto d = r.summary();
  ASSERT_EQ(d["mechanism"], "rolling_resistance") << d["sentence"];
  EXPECT_EQ(d["parameter"], "material/rolling friction");
  EXPECT_LE(d["ci_low"].get<double>(), 0.88) << d["sentence"];
  EXPECT_GE(d["ci_high"].get<double>(), 0.88) << d["sentence"];
  EXPECT_GE(d["refinements"].get<int>(), 1);
  // 6 base runs, 3 per DEM candidate, 3 per refinement (no contest: the end wall scores below
  // half of rolling resistance).
  EXPECT_EQ(d["simulations"].get<int>(), 12 + 3 * d["refinements"].get<int>());
  EXPECT_LT(d["heldout_rmse_after_Pa"].get<double>(), d["heldout_rmse_before_Pa"].get<double>());
}

} // namespace
} // namespace beltsim::test
