#include "../dem_test_scene.h"
#include "dem/system/run_control.h"

#include <gtest/gtest.h>
#include <sstream>

namespace beltsim::dem {
namespace {

DemSystem falling_sphere()
{
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5)));
  dem.add_particle(Vec3::Zero(), 0.005, 0);
  return dem;
}

} // namespace

TEST(RunControl, AdvancesByStepsAndToATime)
{
  DemSystem dem = falling_sphere();
  RunControl run(dem, nullptr, "test");
  ASSERT_TRUE(run.advance(250));
  EXPECT_EQ(dem.step_count(), 250);
  ASSERT_TRUE(run.advance_to(0.005));
  EXPECT_EQ(dem.step_count(), 500);
  EXPECT_NEAR(dem.time(), 0.005, 1e-12);
  EXPECT_EQ(run.steps_done(), 500);
  // Free fall under velocity Verlet is exact for constant gravity.
  EXPECT_NEAR(dem.particles().x[0].z(), -0.5 * 9.81 * 0.005 * 0.005, 1e-12);
}

TEST(RunControl, WritesCheckpointsAtItsCadenceFromTheOrigin)
{
  DemSystem dem = falling_sphere();
  RunControl run(dem, nullptr, "test");
  ASSERT_TRUE(run.advance(30));
  std::vector<long> written;
  run.set_checkpoint(40, dem.step_count(), [&] { written.push_back(dem.step_count()); });
  ASSERT_TRUE(run.advance(100));
  EXPECT_EQ(written, (std::vector<long>{70, 110}));
}

TEST(RunControl, StopsWhenInterrupted)
{
  DemSystem dem = falling_sphere();
  RunControl run(dem, nullptr, "test");
  ASSERT_TRUE(run.advance(10));
  run.set_checkpoint(1, 0, [] { InterruptGuard::request(); }); // Ctrl-C after the next step
  EXPECT_FALSE(run.advance(100));
  EXPECT_EQ(dem.step_count(), 11);
  EXPECT_TRUE(RunControl::interrupted());
}

TEST(RunControl, PrintsProgressWithRateAndEta)
{
  DemSystem dem = falling_sphere();
  std::ostringstream out;
  RunControl run(dem, &out, "test", 1000, 0.0); // a line at every 200th step
  run.set_stage("fall");
  run.set_status([] { return std::string("status"); });
  ASSERT_TRUE(run.advance(400));
  const std::string text = out.str();
  EXPECT_NE(text.find("test: fall, t = 0.002 s, step 200/1000, "), std::string::npos) << text;
  EXPECT_NE(text.find("particle-steps/s, ETA "), std::string::npos) << text;
  EXPECT_NE(text.find(", status\n"), std::string::npos) << text;
}

} // namespace beltsim::dem
