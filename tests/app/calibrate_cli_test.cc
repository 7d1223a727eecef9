// `beltsim calibrate` end to end on a small lifted-cylinder scene (10 mm
// spheres, 8 cm tube): the physics of the test itself is checked in
// tests/calibration/; here the command's search, outputs and exit codes.
#include "tests/app/run_beltsim.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using beltsim::test::fresh_directory;
using beltsim::test::run_beltsim;

namespace {

const std::string small_scene =
    "--set threads=1 --set \"material/particle diameter=0.01\" --set \"dem/time step=3e-5\" "
    "--set \"calibration/cylinder diameter=0.08\" --set \"calibration/fill height=0.08\" "
    "--set \"calibration/lift speed=0.1\" --set \"calibration/max rest time=0.3\" ";

std::string read(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

} // namespace

TEST(CalibrateCli, WritesAMaterialFileThatOtherCommandsRead)
{
  const auto dir = fresh_directory("calibrate_wide");
  const auto run = run_beltsim("calibrate " + small_scene +
                               "--set \"material/repose angle min=5\" --set \"material/repose "
                               "angle max=45\" --json --output " +
                               dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = run.summary();
  EXPECT_TRUE(summary["converged"].get<bool>());
  EXPECT_EQ(summary["trials"].size(), 1u);
  const double angle = summary["angle_of_repose_deg"].get<double>();
  EXPECT_GE(angle, 5.0);
  EXPECT_LE(angle, 45.0);
  const std::string material = read(dir + "/material_calibrated.prm");
  EXPECT_NE(material.find("set rolling friction"), std::string::npos);
  EXPECT_NE(material.find("converged"), std::string::npos);
  EXPECT_TRUE(beltsim::test::is_png(dir + "/calibration.png")) << run.err;
  // The written file is a valid material section for every command.
  const auto theory =
      run_beltsim("theory " + dir + "/material_calibrated.prm --output " + dir + "/theory");
  EXPECT_EQ(theory.exit_code, 0) << theory.err;
}

TEST(CalibrateCli, UnreachableTargetFailsButKeepsItsOutputs)
{
  const auto dir = fresh_directory("calibrate_unreachable");
  const auto run = run_beltsim("calibrate " + small_scene +
                               "--set \"material/rolling friction=0.3\" --set "
                               "\"calibration/lower bound=0.25\" --set \"calibration/upper "
                               "bound=0.35\" --set \"material/repose angle min=60\" --set "
                               "\"material/repose angle max=70\" --output " +
                               dir);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("cannot be reached"), std::string::npos) << run.err;
  EXPECT_NE(read(dir + "/material_calibrated.prm").find("NOT converged"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
}

TEST(CalibrateCli, RejectsATubeNarrowerThanSixDiameters)
{
  const auto run = run_beltsim("calibrate --set \"material/particle diameter=0.02\" --set "
                               "\"calibration/cylinder diameter=0.1\"");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("calibration/cylinder diameter"), std::string::npos) << run.err;
}

namespace {

// The small scene with the internal friction as a second target: the shear cell of
// tests/app/shear_cli_test.cc at one normal stress.
const std::string two_targets =
    small_scene + "--set \"calibration/targets=repose and internal friction\" "
                  "--set \"shear/cell length=0.06\" --set \"shear/cell width=0.05\" "
                  "--set \"shear/fill height=0.08\" --set \"shear/normal stresses=2000\" "
                  "--set \"shear/shear speed=0.02\" --set \"shear/shear distance=0.01\" ";

} // namespace

// The default material's targets (river sand: 32-34 deg, 46 +- 2 deg) on the small scene.
TEST(CalibrateCli, TwoTargetsOutOfReachAreReportedWithTheClosestTrial)
{
  const auto dir = fresh_directory("calibrate_two_targets");
  const auto run = run_beltsim("calibrate " + two_targets + "--json --output " + dir);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const auto summary = run.summary();
  const auto& trials = summary["trials"];
  ASSERT_GE(trials.size(), 3u) << run.out; // the start and the design
  // Each trial has its progress line.
  EXPECT_NE(run.out.find("calibrate: trial " + std::to_string(trials.size()) + ":"),
            std::string::npos)
      << run.out;
  // Measured on this scene: Table 1's 46 deg is out of reach (-3 to 22 deg over 6 trials: the 1 cm
  // travel of this cell is mostly its transient); the search says so, in one of its two ways.
  const std::string message = summary["message"].get<std::string>();
  EXPECT_TRUE(message.find("cannot both be reached") != std::string::npos ||
              message.find("no trial inside both target bands") != std::string::npos)
      << message;
  // The chosen trial is a measured one, and none misses the targets by less.
  const auto miss = [&](const nlohmann::json& t) {
    const double repose = t["repose_angle_deg"].get<double>(),
                 phi = t["internal_friction_angle_deg"].get<double>();
    const double lo = summary["target_min_deg"].get<double>(),
                 hi = summary["target_max_deg"].get<double>();
    const double centre = summary["internal_friction_target_deg"].get<double>(),
                 tol = summary["internal_friction_tolerance_deg"].get<double>();
    const double mr = repose < lo ? lo - repose : repose > hi ? repose - hi : 0.0;
    const double mf = std::max(std::abs(phi - centre) - tol, 0.0);
    return mr * mr + mf * mf;
  };
  double least = INFINITY;
  bool chosen_is_a_trial = false;
  for (const auto& t : trials) {
    least = std::min(least, miss(t));
    chosen_is_a_trial |= t["repose_angle_deg"] == summary["repose_angle_deg"] &&
                         t["internal_friction_angle_deg"] == summary["internal_friction_angle_deg"];
  }
  EXPECT_TRUE(chosen_is_a_trial);
  EXPECT_DOUBLE_EQ(miss(summary), least);
  // Honest: a target reported out of reach is missed by the chosen trial.
  EXPECT_GT(miss(summary), 0.0);
  EXPECT_NE(read(dir + "/material_calibrated.prm").find("NOT converged"), std::string::npos);
  EXPECT_TRUE(beltsim::test::is_png(dir + "/tradeoff.png")) << run.err;
}

TEST(CalibrateCli, TwoTargetsRejectBadInputBeforeRunning)
{
  const auto unknown = run_beltsim("calibrate --set \"calibration/targets=internal friction\"");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("calibration/targets"), std::string::npos) << unknown.err;

  const auto tolerance = run_beltsim("calibrate " + two_targets +
                                     "--set \"calibration/internal friction tolerance=30\"");
  EXPECT_EQ(tolerance.exit_code, 2);
  EXPECT_NE(tolerance.err.find("internal friction tolerance"), std::string::npos) << tolerance.err;

  const auto start = run_beltsim("calibrate " + two_targets +
                                 "--set \"calibration/particle friction range=0.6, 0.9\"");
  EXPECT_EQ(start.exit_code, 2);
  EXPECT_NE(start.err.find("calibration/particle friction range [0.6"), std::string::npos)
      << start.err;

  const auto band = run_beltsim("calibrate " + two_targets +
                                "--set \"material/internal friction angle=85\" --set "
                                "\"calibration/internal friction tolerance=10\"");
  EXPECT_EQ(band.exit_code, 2);
  EXPECT_NE(band.err.find("material/internal friction angle = 85"), std::string::npos) << band.err;
}
