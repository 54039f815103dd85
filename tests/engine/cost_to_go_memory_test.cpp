// RTA*'s memory of the cost-to-go at states the replanning loop has left.
#include "engine/planner/cost_to_go_memory.h"

#include <gtest/gtest.h>

namespace shelfplan {
namespace {

Pose yawed(const Eigen::Vector3d& p, double yaw) {
  Pose T = make_pose(p);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

TEST(CostToGoMemory, MatchesOnlyStatesWithinTheGoalTolerances) {
  CostToGoMemory m(Primitive::cuboid(0.06, 0.04, 0.1));
  m.raise(yawed({0.1, 0, 0.05}, 0), 0.7);
  EXPECT_EQ(m.lookup(yawed({0.11, 0.005, 0.05}, 0.1)), 0.7);  // 1.1 cm, 5.7 deg
  EXPECT_FALSE(m.lookup(yawed({0.12, 0, 0.05}, 0)));          // 2 cm
  EXPECT_FALSE(m.lookup(yawed({0.1, 0, 0.05}, 0.3)));         // 17 deg
}

// A box turned by a half turn about its up axis is the same state: perception may label it so.
TEST(CostToGoMemory, ComparesUpToTheBoxSymmetries) {
  CostToGoMemory m(Primitive::cuboid(0.06, 0.04, 0.1));
  m.raise(yawed({0.1, 0, 0.05}, 0), 0.4);
  EXPECT_EQ(m.lookup(yawed({0.1, 0, 0.05}, M_PI)), 0.4);
  EXPECT_FALSE(m.lookup(yawed({0.1, 0, 0.05}, M_PI / 2)));  // 6 x 4 cm: not the same
}

TEST(CostToGoMemory, ValuesOnlyGrow) {
  CostToGoMemory m(Primitive::cuboid(0.06, 0.04, 0.1));
  const Pose a = yawed({0, 0, 0.05}, 0);
  m.raise(a, 0.5);
  m.raise(a, 0.3);
  EXPECT_EQ(m.lookup(a), 0.5);
  m.raise(yawed({0.005, 0, 0.05}, 0), 0.9);  // the same state
  EXPECT_EQ(m.lookup(a), 0.9);
  EXPECT_EQ(m.size(), 1u);
}

}  // namespace
}  // namespace shelfplan
