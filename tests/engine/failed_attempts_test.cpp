// The replanning loop's memory of actions that did not move the object, and the planner's use
// of it: an action tried from a pose is not offered again there; the memory is cleared once
// the object moves.
#include "engine/planner/failed_attempts.h"

#include <gtest/gtest.h>

namespace shelfplan {
namespace {

Action hfvc_action(const Eigen::Vector3d& subgoal, const Eigen::Vector3d& contact) {
  Action a;
  a.kind = SkillKind::kHfvc;
  a.subgoal = make_pose(subgoal);
  a.contact_world = contact;
  return a;
}

Action pick_place_action(const Eigen::Vector3d& placement, const Pose& object_T_tcp) {
  Action a;
  a.kind = SkillKind::kPickPlace;
  a.subgoal = make_pose(placement);
  Grasp g;
  g.object_T_tcp = object_T_tcp;
  a.pick_place.grasp = g;
  return a;
}

TEST(FailedAttempts, SameAttemptWithinTolerancesOnly) {
  const Pose at = make_pose({0, 0, 0.05});
  const Action a = hfvc_action({0.1, 0, 0.05}, {-0.03, 0, 0.05});
  EXPECT_TRUE(
      same_attempt(attempt_signature(a, at),
                   attempt_signature(hfvc_action({0.105, 0, 0.05}, {-0.03, 0.004, 0.05}), at)));
  // Another contact for the same subgoal, or another subgoal: a different attempt.
  EXPECT_FALSE(same_attempt(attempt_signature(a, at),
                            attempt_signature(hfvc_action({0.1, 0, 0.05}, {0, 0.03, 0.05}), at)));
  EXPECT_FALSE(
      same_attempt(attempt_signature(a, at),
                   attempt_signature(hfvc_action({0.1, 0.05, 0.05}, {-0.03, 0, 0.05}), at)));
  Action turned = a;
  turned.subgoal.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_FALSE(same_attempt(attempt_signature(a, at), attempt_signature(turned, at)));
  // The skill matters even at equal poses.
  Action pp = a;
  pp.kind = SkillKind::kPickPlace;
  EXPECT_FALSE(same_attempt(attempt_signature(a, at), attempt_signature(pp, at)));
}

TEST(FailedAttempts, GraspsCompareInTheWorldWhateverTheObjectFrame) {
  // The same world grasp written in two object frames (perception relabelled the axes).
  const Pose tcp_world =
      make_pose({0, 0, 0.15}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  const Pose frame_a = make_pose({0, 0, 0.05});
  const Pose frame_b = make_pose(
      {0, 0, 0.05}, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  const Action a = pick_place_action({0.1, 0.1, 0.05}, frame_a.inverse() * tcp_world);
  const Action b = pick_place_action({0.1, 0.1, 0.05}, frame_b.inverse() * tcp_world);
  EXPECT_TRUE(same_attempt(attempt_signature(a, frame_a), attempt_signature(b, frame_b)));
  // A grasp from the side instead of from above is another attempt.
  const Pose side = make_pose(
      {-0.05, 0, 0.05}, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  const Action c = pick_place_action({0.1, 0.1, 0.05}, frame_a.inverse() * side);
  EXPECT_FALSE(same_attempt(attempt_signature(a, frame_a), attempt_signature(c, frame_a)));
}

TEST(FailedAttempts, RemembersWhileStillAndForgetsOnceMoved) {
  FailedAttempts memory;
  const Pose p0 = make_pose({0, 0, 0.05});
  const Action a = hfvc_action({0.1, 0, 0.05}, {-0.03, 0, 0.05});
  const Action b = hfvc_action({0, 0.1, 0.05}, {0, -0.03, 0.05});
  memory.observe(p0);
  EXPECT_TRUE(memory.at_current_pose().empty());
  memory.executing(a, p0);
  memory.observe(make_pose({0.002, 0.001, 0.05}));  // perception noise: still there
  ASSERT_EQ(memory.at_current_pose().size(), 1u);
  EXPECT_TRUE(same_attempt(memory.at_current_pose()[0], attempt_signature(a, p0)));
  memory.executing(b, p0);
  memory.observe(p0);
  EXPECT_EQ(memory.at_current_pose().size(), 2u);
  memory.executing(a, p0);
  memory.observe(make_pose({0.04, 0, 0.05}));  // moved: a failure elsewhere says nothing here
  EXPECT_TRUE(memory.at_current_pose().empty());
  // Slow creep does not accumulate into "still": each pose is compared with the stay's first.
  memory.executing(a, p0);
  memory.observe(make_pose({0.0435, 0, 0.05}));  // 3.5 mm from where the stay began
  EXPECT_EQ(memory.at_current_pose().size(), 1u);
  memory.executing(b, p0);
  memory.observe(make_pose({0.047, 0, 0.05}));  // 3.5 mm from the last, 7 mm from the first
  EXPECT_TRUE(memory.at_current_pose().empty());
}

}  // namespace
}  // namespace shelfplan
