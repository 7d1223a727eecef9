#include "fem/idler_supports.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

const double thickness = 9e-3;

TEST(IdlerRollLines, ThreeRollsOnTheBeltUnderside)
{
  const TroughCrossSection section(TroughSection{}, thickness);
  const std::vector<RollLine> rolls = idler_roll_lines(IdlerSet{}, section);
  ASSERT_EQ(rolls.size(), 3u);
  EXPECT_NEAR(rolls[0].start.y(), -thickness / 2, 1e-12);
  EXPECT_NEAR((rolls[0].end - rolls[0].start).norm(), 0.22, 1e-12);
  // Wing rolls start at the underside fold and rise at the trough angle.
  const RollLine& right = rolls[2];
  EXPECT_NEAR((right.start - section.point(section.fold_s(), -thickness / 2)).norm(), 0, 1e-12);
  const Eigen::Vector2d d = right.end - right.start;
  EXPECT_NEAR(std::atan2(d.y(), d.x()), TroughSection{}.wing_angle, 1e-12);
  EXPECT_NEAR(d.norm(), IdlerSet{}.wing_roll_length, 1e-12);
  EXPECT_NEAR(right.normal.dot(d), 0, 1e-12);
  EXPECT_GT(right.normal.y(), 0);
}

class TwoNodeSupports : public ::testing::Test
{
protected:
  // Node 0 on the centre roll, node 1 on the right wing roll, node 2 on the
  // underside fold, which a centre roll longer than the centre panel reaches.
  void add_nodes(IdlerSupports& s)
  {
    const double h = thickness / 2;
    EXPECT_TRUE(s.add_node(NodeDofs{{0, 1, 2}}, NodeDofs{{0, 1, 2}}, section.point(0.05, -h)));
    EXPECT_TRUE(s.add_node(NodeDofs{{3, 4, 5}}, NodeDofs{{3, 4, 5}}, section.point(0.2, -h)));
    EXPECT_TRUE(
        s.add_node(NodeDofs{{6, 7, 8}}, NodeDofs{{6, 7, 8}}, section.point(section.fold_s(), -h)));
    EXPECT_FALSE(s.add_node(NodeDofs{{9, 10, 11}}, NodeDofs{{9, 10, 11}},
                            section.point(0.2, h))); // top face
  }
  TroughCrossSection section{TroughSection{}, thickness};
  std::vector<RollLine> rolls = idler_roll_lines(IdlerSet{0.23, 0.19}, section);
};

TEST_F(TwoNodeSupports, ConstraintsAreNormalDisplacementsOfTheRolls)
{
  IdlerSupports s(rolls, ContactModel::bilateral);
  add_nodes(s);
  const std::vector<LinearConstraint> lines = s.constraints();
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].dof, 2u); // centre: u_z = 0
  EXPECT_TRUE(lines[0].entries.empty());
  // Wing: u_z = (sin / cos) u_y, i.e. u.n = 0 with n = (-sin, cos).
  EXPECT_EQ(lines[1].dof, 5u);
  ASSERT_EQ(lines[1].entries.size(), 1u);
  EXPECT_EQ(lines[1].entries[0].first, 4u);
  EXPECT_NEAR(lines[1].entries[0].second, std::tan(TroughSection{}.wing_angle), 1e-12);
  // Fold node on both rolls: u_y = u_z = 0.
  EXPECT_EQ(lines[2].dof, 7u);
  EXPECT_EQ(lines[3].dof, 8u);
}

TEST_F(TwoNodeSupports, UnilateralContactReleasesPullingRollsAndCatchesPenetration)
{
  IdlerSupports s(rolls, ContactModel::unilateral);
  add_nodes(s);
  std::vector<double> residual(12, 0.0), solution(12, 0.0);
  residual[2] = 10.0;  // centre roll pushes up: stays
  residual[5] = -10.0; // wing roll would pull the belt down: released
  solution[5] = 1e-3;
  EXPECT_TRUE(s.update_active_set(residual, solution));
  EXPECT_EQ(s.n_active_contacts(), 3u); // centre + two at the fold
  EXPECT_NEAR(s.total_reaction(residual).z(), 0.0, 1e-12);

  // Released node moves into the roll: contact again.
  residual[5] = 0;
  solution[4] = 0;
  solution[5] = -1e-3;
  EXPECT_TRUE(s.update_active_set(residual, solution));
  EXPECT_EQ(s.n_active_contacts(), 4u);
  EXPECT_FALSE(s.update_active_set(residual, std::vector<double>(12, 0.0)));

  IdlerSupports bilateral(rolls, ContactModel::bilateral);
  add_nodes(bilateral);
  residual[2] = -10.0;
  EXPECT_FALSE(bilateral.update_active_set(residual, solution));
}

TEST_F(TwoNodeSupports, PeriodicTwinsAndPinAddToTheReaction)
{
  IdlerSupports s(rolls, ContactModel::bilateral);
  EXPECT_TRUE(
      s.add_node(NodeDofs{{0, 1, 2}}, NodeDofs{{3, 4, 5}}, section.point(0.0, -thickness / 2)));
  s.set_pin(NodeDofs{{0, 1, 2}}, NodeDofs{{3, 4, 5}}); // pin on a roll node: not counted twice
  s.set_pin(NodeDofs{{6, 7, 8}}, NodeDofs{{6, 7, 8}});
  const std::vector<double> r = {1, 2, 3, 10, 20, 30, 100, 200, 300};
  const Eigen::Vector3d sum = s.total_reaction(r);
  EXPECT_DOUBLE_EQ(sum.x(), 111);
  EXPECT_DOUBLE_EQ(sum.y(), 222);
  EXPECT_DOUBLE_EQ(sum.z(), 333);
  EXPECT_EQ(s.constraints().size(), 5u); // u_z, and u_x, u_y of two pins
}

} // namespace
} // namespace beltsim::fem
