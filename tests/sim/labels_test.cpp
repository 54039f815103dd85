// Labels a user can trust (issue 11, item 4): the label rule, the stall rule counted only once
// the command is established, the outcome read at rest, the fingertip's touching point, the
// approach planner the skill and the parameter filters share, and a small subset of the
// hand-designed label check (the whole of it is `shelfplan bench-labels`, docs/sim.md).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/hfvc_approach.h"
#include "sim/hfvc_skill.h"
#include "sim/label_bench.h"
#include "sim/panda.h"
#include "sim/skill_runner.h"
#include "sim/standard_scenes.h"

namespace shelfplan {
namespace {

// A case of the label bench by name (nullptr when there is none).
const LabelCase* find_label_case(const std::string& name) {
  static const std::vector<LabelCase> cases = label_bench_cases();
  for (const LabelCase& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

Outcome labelled(const Pose& start, const Pose& subgoal, const Pose& reached) {
  Outcome o;
  o.start_pose = start;
  o.subgoal = subgoal;
  evaluate_outcome(Primitive::cuboid(0.06, 0.10, 0.08), reached, PreconditionThresholds{}, &o);
  return o;
}

TEST(Labels, ARunThatDidNotMoveTheObjectIsNeverSatisfied) {
  const Pose start = make_pose(Eigen::Vector3d(0, 0, 0.04));
  const Pose subgoal = make_pose(Eigen::Vector3d(0.03, 0, 0.04));  // 3 cm: within 5 cm of start
  EXPECT_FALSE(labelled(start, subgoal, start).preconditions_satisfied);
  EXPECT_NEAR(labelled(start, subgoal, start).add_start_to_subgoal, 0.03, 1e-12);
  // Half-way progress is the bar: 60 % there is satisfied, 40 % is not.
  EXPECT_TRUE(
      labelled(start, subgoal, make_pose(Eigen::Vector3d(0.018, 0, 0.04))).preconditions_satisfied);
  EXPECT_FALSE(
      labelled(start, subgoal, make_pose(Eigen::Vector3d(0.012, 0, 0.04))).preconditions_satisfied);
  // A subgoal equal to the start is never satisfied.
  EXPECT_FALSE(labelled(start, start, start).preconditions_satisfied);
  // Far subgoals keep the 5 cm cap; a fault always fails.
  const Pose far = make_pose(Eigen::Vector3d(0.20, 0, 0.04));
  EXPECT_FALSE(
      labelled(start, far, make_pose(Eigen::Vector3d(0.14, 0, 0.04))).preconditions_satisfied);
  EXPECT_TRUE(
      labelled(start, far, make_pose(Eigen::Vector3d(0.16, 0, 0.04))).preconditions_satisfied);
  Outcome faulted;
  faulted.start_pose = start;
  faulted.subgoal = subgoal;
  faulted.status = ExecutionStatus::kFault;
  faulted.faults = {Fault::kTimeLimit};
  evaluate_outcome(Primitive::cuboid(0.06, 0.10, 0.08), subgoal, {}, &faulted);
  EXPECT_FALSE(faulted.preconditions_satisfied);
}

TEST(Labels, APushIntoTheBackWallIsNotSatisfiedAndEndsQuickly) {
  // The box stands 1 mm from the back wall; the subgoal is 3 cm further in, closer than the old
  // 5 cm ADD bar, so a run that did nothing used to be labelled satisfied.
  WorldSpec spec = push_box_world_spec();
  spec.object_pose.translation().x() = 0.2 - 0.03 - 0.001;
  World world(spec);
  const Outcome out = execute_hfvc(world, front_push_parameter(spec, 0.03), SkillOptions{});
  EXPECT_FALSE(out.preconditions_satisfied) << out.message;
  EXPECT_LT((out.reached_pose.translation() - out.start_pose.translation()).norm(), 0.005);
  EXPECT_LT(out.sim_time_s, 20.0) << out.message;
}

TEST(Labels, AnObjectStillMovingIsNotRead) {
  // A box sliding at 0.3 m/s on a slippery floor (friction 0.05) takes ~0.6 s to stop: the
  // outcome must wait for it, not read it after a fixed settle time.
  WorldSpec spec = push_box_world_spec();
  spec.object.friction = 0.05;
  spec.object_pose.translation() << -0.1, 0.0, 0.04;
  World world(spec);
  WorldState s = world.save();
  s.object_linear_velocity << 0.3, 0, 0;
  world.restore(s);
  Outcome out;
  SkillRunner run(world, SkillOptions{}, &out, nullptr);
  ASSERT_TRUE(run.hold(0.01));
  run.finish(0.0);
  EXPECT_FALSE(out.settle_capped);
  EXPECT_GT(out.settle_time_s, 0.4);
  EXPECT_LT(out.final_speed, 0.005);
  EXPECT_LT(world.object_linear_velocity().norm(), 0.005);
  EXPECT_GT(world.object_pose().translation().x(), -0.1 + 0.05);  // it did slide on
}

TEST(Labels, TheFingertipTouchPointIsTheDeepestCornerOrEdge) {
  // Square on: the tip face's centre, the TCP.
  EXPECT_TRUE(fingertip_touch_point(Eigen::Vector3d(0, 0, -1), 0).isZero(1e-12));
  // Tilted about the TCP's x axis: the edge at y = +-1.5 cm that leads.
  const Eigen::Vector3d n(0, std::sin(0.3), -std::cos(0.3));
  const Eigen::Vector3d e = fingertip_touch_point(n, 0);
  EXPECT_NEAR(e.x(), 0, 1e-12);
  EXPECT_NEAR(e.y(), -panda::kFingerThickness, 1e-12);
  // Tilted about both axes: one corner.
  const Eigen::Vector3d c = fingertip_touch_point(Eigen::Vector3d(0.2, 0.3, -0.9).normalized(), 0);
  EXPECT_NEAR(c.x(), -0.5 * panda::kFingerWidth, 1e-12);
  EXPECT_NEAR(c.y(), -panda::kFingerThickness, 1e-12);
}

TEST(Labels, TheTouchingPointLandsOnTheParametersPointWhenTheHandIsTilted) {
  // The gelatin top slide along the left wall (label bench): the hand leans 60 deg sideways.
  const LabelCase* it = find_label_case("gelatin-top-slide-along-wall");
  ASSERT_NE(it, nullptr);
  World world(it->spec, it->world);
  const HfvcApproach a = plan_hfvc_approach(planning_scene(world), it->parameter, SkillOptions{});
  std::string why;
  for (const std::string& r : a.rejections) why += r + "\n";
  ASSERT_TRUE(a.feasible) << why;
  EXPECT_GT(a.tilt, 10 * M_PI / 180);
  // Where the plan puts the touching point: exactly on the contact point.
  EXPECT_LT((a.contact_tcp * a.touch_point_tcp - it->spec.object_pose * it->parameter.contact_point)
                .norm(),
            1e-9);
  const Outcome out = execute_hfvc(world, it->parameter, SkillOptions{});
  ASSERT_GE(out.touch_point_error, 0) << out.message;
  // Bullet reports an edge-on-face contact at the edge's ends and shares the force between
  // them at will: across the edge the measured point must be on the parameter's point, along
  // it anywhere on the edge (2 cm long). Before, the tip face's centre was put there and the
  // leading edge touched ~1 cm off, across the edge.
  const Eigen::Vector3d d = out.touch_point - it->spec.object_pose * it->parameter.contact_point;
  const Eigen::Matrix3d R = a.contact_tcp.linear();
  ASSERT_NEAR(a.touch_point_tcp.x(), 0, 1e-12) << "expected an edge along the TCP x axis";
  const Eigen::Vector3d along = R.col(0);
  EXPECT_LT((d - d.dot(along) * along).norm(), 0.003)
      << a.message << " measured " << out.touch_point.transpose();
  EXPECT_LT(std::abs(d.dot(along)), 0.5 * panda::kFingerWidth + 0.002);
}

TEST(Labels, ASlideWhoseForceTakesOneSecondIsNotStoppedEarly) {
  // The same top slide with its command ramped over 1 s: the object cannot move before the
  // press has built up. The old rule (0.3 s grace, then 0.1 s without progress) ended it
  // unmoved; the stall rule now counts only from the established force.
  const LabelCase* it = find_label_case("gelatin-top-slide-along-wall");
  ASSERT_NE(it, nullptr);
  SkillOptions o;
  o.command_ramp_time = 1.0;
  World world(it->spec, it->world);
  const Outcome out = execute_hfvc(world, it->parameter, o);
  ASSERT_GE(out.contact_time_s, 0) << out.message;
  ASSERT_GE(out.established_time_s, 0) << out.message;
  EXPECT_GT(out.established_time_s - out.contact_time_s, 0.5) << out.message;
  // It kept going past the ramp and the object did start to slide (the old rule stopped it
  // 0.4 s after contact, unmoved). Whether this slow start then reaches the subgoal is not the
  // point here (measured: it slides ~6 mm, then the hand slips).
  EXPECT_GT(out.sim_time_s - out.contact_time_s, 1.0) << out.message;
  EXPECT_GT((out.reached_pose.translation() - out.start_pose.translation()).norm(), 0.002)
      << out.message;
}

TEST(Labels, AFailedStartSynthesisSimulatesNothing) {
  const LabelCase* it = find_label_case("box-pull-with-a-push-contact");
  ASSERT_NE(it, nullptr);
  World world(it->spec, it->world);
  const Outcome out = execute_hfvc(world, it->parameter, SkillOptions{});
  EXPECT_FALSE(out.preconditions_satisfied);
  EXPECT_TRUE(out.has_fault(Fault::kSynthesisFailed)) << out.message;
  EXPECT_EQ(out.steps, 0);  // decided before simulating a step (its time: tests/bench/sim_bench)
}

TEST(Labels, TheApproachPlannerAgreesWithTheSkill) {
  // A parameter the planner rejects is a no_approach of the skill, before anything moves.
  WorldSpec spec = push_box_world_spec();
  spec.object_pose.translation().y() = 0.3 - 0.05 - 0.001;  // against the left wall
  World world(spec);
  HfvcParameter p;
  p.contact_point << 0, 0.05, 0;  // the face touching the wall
  p.contact_normal << 0, 1, 0;
  p.subgoal = spec.object_pose;
  p.subgoal.translation().y() -= 0.04;
  const HfvcApproach a = plan_hfvc_approach(planning_scene(world), p, SkillOptions{});
  EXPECT_FALSE(a.feasible);
  const Outcome out = execute_hfvc(world, p, SkillOptions{});
  EXPECT_EQ(out.status, ExecutionStatus::kNoApproach) << out.message;
  EXPECT_EQ(out.steps, 0);
  // A feasible one is planned (how long it takes: tests/bench/sim_bench, not a timed test).
  World world2(push_box_world_spec());
  const HfvcApproachPlanner planner(planning_scene(world2), SkillOptions{});
  const HfvcApproach b = planner.plan(front_push_parameter(push_box_world_spec(), 0.05));
  EXPECT_TRUE(b.feasible) << b.message;
}

TEST(Labels, HeldOutStyleSubset) {
  // Two of the bench's cases: a push that works and one into the back wall.
  for (const LabelCase& c : label_bench_cases()) {
    if (c.name != "box-front-push-middle" && c.name != "box-push-into-back-wall") continue;
    const LabelCaseResult r = run_label_case(c, SkillOptions{});
    EXPECT_EQ(r.outcome.preconditions_satisfied, c.expect_success)
        << c.name << ": " << r.outcome.message;
    EXPECT_FALSE(r.outcome.settle_capped) << c.name;
    if (r.outcome.preconditions_satisfied) {
      EXPECT_TRUE(r.half_way);
    }
  }
}

TEST(Labels, ATopSlideDragsTheCanMostOfTheWay) {
  // The 8.2 cm potted meat can dragged along its length by a top contact: with the velocity
  // directions supplying the floor friction through stiffness alone it stalled exactly half-way
  // (25.0 of 50 mm, not satisfied); with the force QP's reaction fed forward it ends within a
  // few millimetres (2.8 mm measured).
  const LabelCase* it = find_label_case("meat-top-slide-long-axis");
  ASSERT_NE(it, nullptr);
  const LabelCaseResult r = run_label_case(*it, SkillOptions{});
  EXPECT_TRUE(r.outcome.preconditions_satisfied) << r.outcome.message;
  EXPECT_TRUE(r.outcome.faults.empty()) << r.outcome.message;
  EXPECT_LT(r.outcome.add_to_subgoal, 0.25 * r.outcome.add_start_to_subgoal) << r.outcome.message;
}

TEST(Labels, ALightObjectPushedAwayByTheApproachIsInContact) {
  // The 28 g foam brick slides away under the approaching fingertip before the F/T reading
  // reaches 1 N: that used to end no_contact although the hand was pushing it.
  const LabelCase* it = find_label_case("brick-front-push");
  ASSERT_NE(it, nullptr);
  const LabelCaseResult r = run_label_case(*it, SkillOptions{});
  EXPECT_NE(r.outcome.status, ExecutionStatus::kNoContact) << r.outcome.message;
  EXPECT_GE(r.outcome.contact_time_s, 0) << r.outcome.message;
  EXPECT_GE(r.outcome.established_time_s, 0) << r.outcome.message;
}

}  // namespace
}  // namespace shelfplan
