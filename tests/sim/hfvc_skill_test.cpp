// HFVC skill executions end to end: planning, approach, synthesis every step, control.
#include <gtest/gtest.h>

#include "sim/hfvc_skill.h"
#include "sim/panda.h"

namespace shelfplan {
namespace {

WorldSpec base_spec() {
  WorldSpec spec;
  spec.robot_base.translation() << -0.60, 0, -0.40;
  return spec;
}

TEST(HfvcSkill, FrontPushMovesABox) {
  WorldSpec spec = base_spec();
  spec.object.primitive = Primitive::cuboid(0.06, 0.10, 0.08);
  spec.object.mass = 0.3;
  spec.object.friction = 0.4;
  spec.object_pose.translation() << -0.08, 0, 0.04;
  World world(spec);
  HfvcParameter p;
  p.contact_point << -0.03, 0, 0;
  p.contact_normal << -1, 0, 0;
  p.subgoal = spec.object_pose;
  p.subgoal.translation().x() += 0.06;
  const Outcome out = execute_hfvc(world, p, SkillOptions{});
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_TRUE(out.faults.empty()) << out.message;
  const double moved = out.reached_pose.translation().x() - spec.object_pose.translation().x();
  EXPECT_GE(moved, 0.04);
  EXPECT_LT(out.add_to_subgoal, 0.05);
  EXPECT_TRUE(out.preconditions_satisfied);
  EXPECT_GT(out.syntheses, 100);
}

TEST(HfvcSkill, PivotAgainstTheBackWallRotatesABox) {
  // problems/hfvc/box_pivot_wall.yaml: a cracker box tipped about its bottom back edge.
  WorldSpec spec = base_spec();
  spec.object.primitive = Primitive::cuboid(0.06, 0.158, 0.21);
  spec.object.mass = 0.411;
  spec.object.friction = 0.5;
  spec.object_pose.translation() << 0.098176, 0, 0.105;
  World world(spec);
  HfvcParameter p;
  p.contact_point << -0.03, 0, 0.07;
  p.contact_normal << -1, 0, 0;
  p.subgoal.translation() << 0.135897, 0.0, 0.108928;
  p.subgoal.linear() =
      Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Outcome out = execute_hfvc(world, p, SkillOptions{});
  EXPECT_GE(out.contact_time_s, 0) << out.message;
  const double tilt =
      rotation_angle(out.start_pose.linear().transpose() * out.reached_pose.linear());
  EXPECT_GT(tilt, 3.0 * M_PI / 180) << out.message;
}

TEST(HfvcSkill, ExecutionsFromARestoredStateAreIdentical) {
  WorldSpec spec = base_spec();
  spec.object.primitive = Primitive::cuboid(0.06, 0.10, 0.08);
  spec.object.mass = 0.3;
  spec.object_pose.translation() << -0.08, 0.05, 0.04;
  World world(spec);
  const WorldState start = world.save();
  HfvcParameter p;
  p.contact_point << -0.03, 0, 0;
  p.contact_normal << -1, 0, 0;
  p.subgoal = spec.object_pose;
  p.subgoal.translation().x() += 0.05;
  const Outcome a = execute_hfvc(world, p, SkillOptions{});
  const WorldState after_a = world.save();
  world.restore(start);
  EXPECT_TRUE(world.save() == start);
  const Outcome b = execute_hfvc(world, p, SkillOptions{});
  EXPECT_TRUE(world.save() == after_a);
  EXPECT_EQ(a.reached_pose.matrix(), b.reached_pose.matrix());
  EXPECT_EQ(a.steps, b.steps);
}

}  // namespace
}  // namespace shelfplan
