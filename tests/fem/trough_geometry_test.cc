#include "fem/trough_geometry.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

TEST(TroughCrossSection, DefaultIsThe600mmRigTrough)
{
  const TroughSection shape;
  EXPECT_NEAR(shape.belt_width(), 0.6, 1e-12);
  EXPECT_NEAR(shape.wing_angle * 180 / M_PI, 35.0, 1e-12);

  const TroughCrossSection section(shape, 9e-3);
  const Eigen::Vector2d edge = section.point(section.edge_s(), 0);
  EXPECT_NEAR(edge.x(), 0.11 + 0.19 * std::cos(shape.wing_angle), 1e-12);
  EXPECT_NEAR(edge.y(), 0.19 * std::sin(shape.wing_angle), 1e-12);
  const Eigen::Vector2d left = section.point(-section.edge_s(), 0);
  EXPECT_NEAR(left.x(), -edge.x(), 1e-12);
  EXPECT_NEAR(left.y(), edge.y(), 1e-12);
}

TEST(TroughCrossSection, NormalsPointIntoTheTroughAndOffsetsArePlane)
{
  const TroughCrossSection section(TroughSection{}, 9e-3);
  EXPECT_GT(section.normal(Panel::right_wing).y(), 0);
  EXPECT_LT(section.normal(Panel::right_wing).x(), 0);
  EXPECT_GT(section.normal(Panel::left_wing).x(), 0);

  // The top face of a wing, including its mitred fold point, lies on one plane
  // at distance h/2 from the mid-surface.
  const double h = 4.5e-3;
  const Eigen::Vector2d n = section.normal(Panel::right_wing);
  const Eigen::Vector2d mid_fold = section.point(section.fold_s(), 0);
  for (double s : {section.fold_s(), 0.2, section.edge_s()})
    EXPECT_NEAR((section.point(s, h) - mid_fold).dot(n), h, 1e-12);
  // ... and the same point also lies on the centre panel's top plane.
  EXPECT_NEAR(section.point(section.fold_s(), h).y(), h, 1e-12);
}

TEST(TroughCrossSection, TopWidthIsShortenedByTheMitres)
{
  const TroughSection shape;
  const double thickness = 9e-3;
  const TroughCrossSection section(shape, thickness);
  // Inner side of each fold: shortened by 2 (h/2) tan(beta/2).
  const double expected = shape.belt_width() - 2 * thickness * std::tan(shape.wing_angle / 2);
  EXPECT_NEAR(section.top_width(), expected, 1e-12);

  TroughSection flat;
  flat.wing_angle = 0;
  EXPECT_NEAR(TroughCrossSection(flat, thickness).top_width(), 0.6, 1e-12);
}

TEST(TroughCrossSection, PanelsSplitAtTheFolds)
{
  const TroughCrossSection section(TroughSection{}, 9e-3);
  EXPECT_EQ(section.panel(0.0), Panel::centre);
  EXPECT_EQ(section.panel(0.11), Panel::centre);
  EXPECT_EQ(section.panel(0.12), Panel::right_wing);
  EXPECT_EQ(section.panel(-0.12), Panel::left_wing);
  EXPECT_THROW(TroughCrossSection(TroughSection{0.2, 0.2, 2.0}, 9e-3), std::invalid_argument);
}

} // namespace
} // namespace beltsim::fem
