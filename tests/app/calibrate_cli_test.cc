// `beltsim calibrate` end to end on a small lifted-cylinder scene (10 mm
// spheres, 8 cm tube): the physics of the test itself is checked in
// tests/calibration/; here the command's search, outputs and exit codes.
#include "tests/app/run_beltsim.h"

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
