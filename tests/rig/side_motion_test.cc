#include "rig/side_motion.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::rig {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

DriveSettings paper_drive()
{
  return {35.0 * deg, 2.5, 0.012, 0.19};
}

TEST(DriveSideAngle, FollowsTheTurnbuckleGeometry)
{
  const DriveSideAngle drive(paper_drive());
  EXPECT_NEAR(drive.angle(0.0), 35.0 * deg, 1e-15);
  // Phase 0.25: plate at the top of its stroke, s = 6 mm: closed (steepest).
  EXPECT_NEAR(drive.angle(0.1), 35.0 * deg + std::asin(0.006 / 0.19), 1e-12);
  // Phase 0.75: open (flattest).
  EXPECT_NEAR(drive.angle(0.3), 35.0 * deg - std::asin(0.006 / 0.19), 1e-12);
  EXPECT_NEAR((drive.angle(0.1) - 35.0 * deg) / deg, 1.8098, 1e-3);
}

TEST(DriveSideAngle, RateMatchesFiniteDifference)
{
  const DriveSideAngle drive(paper_drive());
  const double h = 1e-6;
  for (double t : {0.0, 0.03, 0.1, 0.17, 0.25, 0.31, 0.399}) {
    const double fd = (drive.angle(t + h) - drive.angle(t - h)) / (2.0 * h);
    EXPECT_NEAR(drive.rate(t), fd, 1e-8 * std::max(1.0, std::abs(fd))) << "t = " << t;
  }
  // Peak rate at the mid-stroke: ½·stroke·2πf / r_a.
  EXPECT_NEAR(drive.rate(0.0), 0.006 * 2.0 * std::numbers::pi * 2.5 / 0.19, 1e-12);
}

TEST(DriveSideAngle, RejectsLeverArmShorterThanHalfTheStroke)
{
  DriveSettings s = paper_drive();
  s.lever_arm = 0.005;
  EXPECT_THROW(DriveSideAngle{s}, std::invalid_argument);
}

TEST(TableSideAngle, InterpolatesAndRepeats)
{
  const TableSideAngle table({0.0, 0.1, 0.3, 0.4}, {0.6, 0.7, 0.5, 0.6});
  EXPECT_DOUBLE_EQ(table.frequency(), 2.5);
  EXPECT_NEAR(table.angle(0.05), 0.65, 1e-12);
  EXPECT_NEAR(table.angle(0.2), 0.6, 1e-12);
  EXPECT_NEAR(table.angle(0.45), 0.65, 1e-12); // next cycle
  EXPECT_NEAR(table.rate(0.2), -1.0, 1e-12);
  EXPECT_THROW(TableSideAngle({0.0, 0.1}, {0.6, 0.7}), std::invalid_argument);
}

TEST(TableSideAngle, ReadsCsvInDegrees)
{
  const auto path = std::filesystem::temp_directory_path() / "beltsim_side_angle_table.csv";
  std::ofstream(path) << "time_s,angle_deg\n0,35\n0.2,37\n0.4,35\n";
  const auto table = read_side_angle_table(path.string());
  EXPECT_NEAR(table->angle(0.1), 36.0 * deg, 1e-12);
  std::filesystem::remove(path);
}

TEST(SideKinematics, TurnsBothSidesSteeperAndMovesTheirVerticesRigidly)
{
  RigGeometry g;
  g.trough.wing_angle = 35.0 * deg;
  g.trough.surcharge_angle = 15.0 * deg;
  const DriveSideAngle drive(paper_drive());
  TroughSideMotion motion(g, drive, 1.0);
  const dem::WallContactList no_contacts;
  dem::TriangleMesh mesh = trough_mesh(g, 0.01, 0);
  motion.place({1.1, 0.0, 0, no_contacts}, mesh); // phase 0.25: closed
  const double beta = drive.angle(0.1);
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
    const auto side = moving_side(g, mesh.reference_vertex(v));
    if (!side) { // the hinges stay
      EXPECT_EQ((mesh.vertex(v) - mesh.reference_vertex(v)).norm(), 0.0);
      EXPECT_EQ(mesh.vertex_velocity(v).norm(), 0.0);
      continue;
    }
    const dem::Vec3 d = mesh.vertex(v) - g.junction(*side) - dem::Vec3(mesh.vertex(v).x(), 0, 0);
    EXPECT_NEAR(std::atan2(d.z(), std::abs(d.y())), beta, 1e-12);
    EXPECT_NEAR(d.norm(), g.trough.wing_length, 1e-12);
    EXPECT_GT(d.y() * side_sign(*side), 0.0); // still on its own side
    // Vertex velocity: |ω × r| = (dβ/dt) r.
    EXPECT_NEAR(mesh.vertex_velocity(v).norm(), drive.rate(0.1) * g.trough.wing_length, 1e-12);
  }
  motion.place({1.05, 0.0, 0, no_contacts}, mesh); // closing, mid-stroke
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
    const auto side = moving_side(g, mesh.reference_vertex(v));
    if (!side)
      continue;
    const dem::Vec3 tip = mesh.vertex(v) - g.junction(*side) - dem::Vec3(mesh.vertex(v).x(), 0, 0);
    const dem::Vec3 u = mesh.vertex_velocity(v);
    // Closing (β growing) moves the tip towards the centre line and up, perpendicular to the side.
    EXPECT_LT(u.y() * side_sign(*side), 0.0);
    EXPECT_GT(u.z(), 0.0);
    EXPECT_NEAR(u.dot(tip), 0.0, 1e-12);
  }
}

TEST(SideKinematics, RestsBeforeTheStart)
{
  RigGeometry g;
  g.trough.wing_angle = 35.0 * deg;
  const DriveSideAngle drive(paper_drive());
  const SideKinematics k(g, Panel::left_wing, drive, 1.0);
  const dem::RigidMotion m = k.at(0.5);
  EXPECT_TRUE(m.rotation.isIdentity(0.0));
  EXPECT_EQ(m.angular_velocity.norm(), 0.0);
}

} // namespace
} // namespace beltsim::rig
