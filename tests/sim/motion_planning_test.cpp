// Joint-space lines (sim/motion_planning.h): the pick-and-place transfer's fallback.
#include "sim/motion_planning.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "sim/ik.h"
#include "sim/panda.h"
#include "sim/standard_scenes.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

// joint_line: every waypoint within max_step of the last, the end at the target, and a hand
// path longer than the straight line by more than max_detour refused.
TEST(MotionPlanning, JointLineReachesTheTargetInSmallStepsAndBoundsTheDetour) {
  World world(standard_world_spec());
  const PlanningScene scene = planning_scene(world);
  const int tcp = scene.tcp_link();
  const Eigen::VectorXd q0 = panda_ready_posture();
  // A target the arm reaches: the ready posture with every arm joint turned, the hand turned
  // by most of a quarter turn.
  Eigen::VectorXd q1 = q0;
  q1.head(panda::kArmDofs) +=
      (Eigen::VectorXd(panda::kArmDofs) << 0.3, -0.2, 0.2, 0.3, 0.4, -0.3, 0.8).finished();
  const Pose T1 = scene.model->link_pose(scene.robot_base, q1, tcp);
  std::vector<Eigen::VectorXd> line;
  std::string why;
  ASSERT_TRUE(joint_line(scene, IkOptions{}, 0.01, 1.0, q0, T1, {}, &line, &why)) << why;
  ASSERT_GE(line.size(), 2u);
  EXPECT_EQ(line.front(), q0);
  for (size_t k = 1; k < line.size(); ++k)
    EXPECT_LE((line[k] - line[k - 1]).head(panda::kArmDofs).cwiseAbs().maxCoeff(), 0.01 + 1e-9);
  const Pose end = scene.model->link_pose(scene.robot_base, line.back(), tcp);
  EXPECT_LT((end.translation() - T1.translation()).norm(), 2e-3);
  EXPECT_LT(rotation_angle(end.linear().transpose() * T1.linear()), 1e-2);

  // A veto half-way along the joint that turns most (both ends pass it) refuses a waypoint in
  // the middle.
  Eigen::Index j = 0;
  (line.back() - q0).head(panda::kArmDofs).cwiseAbs().maxCoeff(&j);
  const double a = q0[j], b = line.back()[j];
  ASSERT_GT(std::abs(b - a), 0.05);
  auto middle = [&](const Eigen::VectorXd& q) {
    return std::abs(q[j] - 0.5 * (a + b)) > 0.25 * std::abs(b - a);
  };
  EXPECT_FALSE(joint_line(scene, IkOptions{}, 0.01, 1.0, q0, T1, middle, &line, &why));
  EXPECT_NE(why.find("collides"), std::string::npos) << why;

  EXPECT_FALSE(joint_line(scene, IkOptions{}, 0.01, 0.0, q0, T1, {}, &line, &why));
  EXPECT_NE(why.find("travel"), std::string::npos) << why;
}

}  // namespace
}  // namespace shelfplan
