// `beltsim shear` end to end on a small, fast cell: the physics of the cell is checked in
// tests/calibration/periodic_shear_test.cc; here the command's outputs and its input checks.
#include "tests/app/run_beltsim.h"

#include <filesystem>
#include <gtest/gtest.h>

using beltsim::test::fresh_directory;
using beltsim::test::run_beltsim;

TEST(ShearCli, WritesOneResultPerNormalStressAndTheFit)
{
  const auto dir = fresh_directory("shear_small");
  const auto run = run_beltsim(
      "shear --set threads=1 --set \"material/particle diameter=0.01\" --set \"dem/time "
      "step=3e-5\" --set \"shear/cell length=0.06\" --set \"shear/cell width=0.05\" --set "
      "\"shear/fill height=0.08\" --set \"shear/normal stresses=2000, 4000\" --set \"shear/shear "
      "speed=0.02\" --set \"shear/shear distance=0.01\" --set \"shear/consolidation time=0.3\" "
      "--json --output " +
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = run.summary();
  ASSERT_EQ(summary["tests"].size(), 2u);
  // The servo holds the normal stress: measured 17-18 % below the target in this 140-sphere cell
  // (after 0.15 s of consolidation it was still 14 times the target).
  for (const auto& t : summary["tests"]) {
    const double target = t["normal_stress_target_Pa"].get<double>();
    EXPECT_NEAR(t["normal_stress_Pa"].get<double>(), target, 0.3 * target);
  }
  // Between frictionless spheres' macroscopic friction, about 0.1 (5.7 deg), and the 30 deg that
  // frictional spheres hardly exceed (docs/calibration.md: 25-30 deg); measured 16.0 deg.
  const double phi = summary["internal_friction_angle_deg"].get<double>();
  EXPECT_GT(phi, 5.7);
  EXPECT_LT(phi, 35.0);
  EXPECT_DOUBLE_EQ(summary["material_file_internal_friction_angle_deg"].get<double>(), 46.0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/shear.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  EXPECT_TRUE(beltsim::test::is_png(dir + "/shear.png")) << run.err;
  EXPECT_NE(run.out.find("internal friction angle"), std::string::npos) << run.out;
}

TEST(ShearCli, RejectsACellNarrowerThanFiveDiameters)
{
  const auto run = run_beltsim("shear --set \"material/particle diameter=0.02\" --set "
                               "\"shear/cell width=0.06\"");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("shear/cell width"), std::string::npos) << run.err;
}
