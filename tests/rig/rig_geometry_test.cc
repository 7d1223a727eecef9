#include "rig/rig_geometry.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::rig {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

RigGeometry paper_rig()
{
  RigGeometry g;
  g.trough.wing_angle = 35.0 * deg;
  g.trough.surcharge_angle = 15.0 * deg;
  return g;
}

TEST(RigGeometry, SidesRiseFromTheJunctionsAtTheMeanAngle)
{
  const RigGeometry g = paper_rig();
  for (Panel s : both_wings) {
    const dem::Vec3 top = g.point_on_side(s, g.trough.wing_length, 0.0);
    EXPECT_NEAR(std::abs(top.y()), 0.11 + 0.19 * std::cos(35.0 * deg), 1e-15);
    EXPECT_NEAR(top.z(), 0.19 * std::sin(35.0 * deg), 1e-15);
    EXPECT_NEAR(g.inward_normal(s, g.trough.wing_angle).dot(g.up_side(s, g.trough.wing_angle)), 0.0,
                1e-15);
    // The inward normal points towards the centre line.
    EXPECT_LT(g.inward_normal(s, g.trough.wing_angle).y() * side_sign(s), 0.0);
  }
}

TEST(RigGeometry, FillSurfaceMeetsTheSidesAtTheMaterialEdge)
{
  const RigGeometry g = paper_rig();
  const dem::Vec3 edge = g.point_on_side(Panel::right_wing, g.trough.loaded_wing_length, 0.0);
  EXPECT_NEAR(g.trough.fill_surface_height(edge.y()), edge.z(), 1e-15);
  EXPECT_NEAR(g.trough.fill_surface_height(0.0) - edge.z(), edge.y() * std::tan(15.0 * deg), 1e-15);
  EXPECT_DOUBLE_EQ(g.trough.fill_surface_height(-0.05), g.trough.fill_surface_height(0.05));
}

TEST(RigGeometry, FillAreaMatchesAnIndependentQuadrature)
{
  const RigGeometry g = paper_rig();
  // Integrate the depth between the trough bottom and the fill surface across y.
  const double y_edge = 0.11 + 0.13 * std::cos(35.0 * deg);
  const int n = 200000;
  double area = 0.0;
  for (int i = 0; i < n; ++i) {
    const double y = -y_edge + (i + 0.5) * 2.0 * y_edge / n;
    const double bottom = std::abs(y) <= 0.11 ? 0.0 : (std::abs(y) - 0.11) * std::tan(35.0 * deg);
    area += (g.trough.fill_surface_height(y) - bottom) * 2.0 * y_edge / n;
  }
  EXPECT_NEAR(g.trough.fill_area(), area, 1e-9);
  EXPECT_NEAR(g.trough.fill_area(), 0.0369, 2e-4);
}

TEST(RigGeometry, InsideTroughKeepsSpheresOffTheWalls)
{
  const RigGeometry g = paper_rig();
  EXPECT_TRUE(g.trough.inside(0.0, 0.006, 0.005));
  EXPECT_FALSE(g.trough.inside(0.0, 0.004, 0.005));
  // Just inside the right side at 0.1 m up it: distance to the side plane below r.
  const dem::Vec3 p = g.point_on_side(Panel::right_wing, 0.1, 0.0) +
                      0.004 * g.inward_normal(Panel::right_wing, g.trough.wing_angle);
  EXPECT_FALSE(g.trough.inside(p.y(), p.z(), 0.005));
  const dem::Vec3 q = g.point_on_side(Panel::right_wing, 0.1, 0.0) +
                      0.006 * g.inward_normal(Panel::right_wing, g.trough.wing_angle);
  EXPECT_TRUE(g.trough.inside(q.y(), q.z(), 0.005));
}

TEST(RigGeometry, TroughMeshJoinsBaseAndSidesAtSharedJunctionEdges)
{
  const RigGeometry g = paper_rig();
  const dem::TriangleMesh m = trough_mesh(g, 0.02, 1);
  ASSERT_EQ(m.n_triangles(), 6u);
  ASSERT_EQ(m.n_vertices(), 8u);
  double area = 0.0;
  for (std::size_t t = 0; t < m.n_triangles(); ++t)
    area += m.area(t);
  EXPECT_NEAR(area, (0.22 + 2 * 0.19) * (0.065 + 0.04), 1e-12);
  // Every junction edge is shared: no triangle has a boundary edge along x.
  int boundary = 0;
  for (std::size_t t = 0; t < m.n_triangles(); ++t)
    for (int e = 0; e < 3; ++e)
      boundary += m.edge_neighbour(t, e) < 0;
  EXPECT_EQ(boundary, 2 + 3 * 2); // the two top edges and two end edges per quad
  int moving = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
    moving += moving_side(g, m.reference_vertex(v)).has_value();
  EXPECT_EQ(moving, 4);
  EXPECT_EQ(moving_side(g, g.point_on_side(Panel::left_wing, 0.1, 0.0)), Panel::left_wing);
  EXPECT_FALSE(moving_side(g, g.junction(Panel::right_wing)).has_value());
}

TEST(RigGeometry, RejectsASurchargeSteeperThanTheSides)
{
  RigGeometry g = paper_rig();
  g.trough.surcharge_angle = 40.0 * deg;
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g = paper_rig();
  g.trough.loaded_wing_length = 0.2;
  EXPECT_THROW(g.validate(), std::invalid_argument);
}

} // namespace
} // namespace beltsim::rig
