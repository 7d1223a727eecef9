// `beltsim belt` end to end: the parameter names of issue 4, the outputs, and
// the flat-belt string sag through the CLI.
#include "tests/app/run_beltsim.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace beltsim::test {
namespace {

const std::string coarse = " --set 'mesh/elements along=10' --set 'mesh/elements centre=4'"
                           " --set 'mesh/elements wing=3'";

TEST(BeltCommand, WritesProfilesFieldsPlotAndSummary)
{
  const std::string dir = fresh_directory("belt_command_outputs");
  const ProcessResult r = run_beltsim("belt " BELTSIM_SOURCE_DIR "/cases/belt_default.prm" +
                                      coarse + " --output " + dir + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = r.summary();
  for (const char* key :
       {"midspan_sag_m", "max_wing_rotation_deg", "n_dofs", "factorize_s", "solve_s"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_GT(s["midspan_sag_m"].get<double>(), 0);
  EXPECT_GT(s["max_wing_rotation_deg"].get<double>(), 0);
  for (const char* file : {"belt.vtu", "belt.pvd", "belt_profiles.h5", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / file)) << file;
}

// Flat, bending-free belt: mid-span sag q a^2 / (8 T) within 2 %, with every
// parameter set by its issue-4 name.
TEST(BeltCommand, FlatBeltSagsLikeAStringThroughTheCli)
{
  const double a = 1.0, tension = 8000, line_load = 400, density = 1000, thickness = 0.01;
  const double q = line_load + density * 9.81 * thickness * 0.6;
  const std::string sets =
      " --set 'span/idler spacing=1.0' --set 'belt/trough angle=0'"
      " --set 'belt/centre width=0.2' --set 'belt/wing width=0.2'"
      " --set 'belt/thickness=0.01' --set 'belt/density=1000'"
      " --set 'belt/longitudinal modulus=0.5e6' --set 'belt/transverse modulus=50e6'"
      " --set 'belt/shear modulus=0.2e6' --set 'belt/poisson ratio=0.05'"
      " --set 'belt/tension=8000' --set 'belt/speed=0' --set 'load/line load=400'"
      " --set 'load/wing pressure=0'";
  const ProcessResult r = run_beltsim("belt" + coarse + sets + " --output " +
                                      fresh_directory("belt_command_string") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double expected = q * a * a / (8 * tension);
  EXPECT_NEAR(r.summary()["midspan_sag_m"].get<double>(), expected, 0.02 * expected);
}

TEST(BeltCommand, SlackBeltIsAnInputError)
{
  const ProcessResult r = run_beltsim("belt --set 'belt/tension=10' --set 'belt/speed=5'" + coarse +
                                      " --output " + fresh_directory("belt_command_slack"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("belt/tension"), std::string::npos) << r.err;
}

} // namespace
} // namespace beltsim::test
