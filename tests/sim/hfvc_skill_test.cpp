// HFVC skill executions end to end: planning, approach, synthesis every step, control.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/catalogue.h"
#include "shelfplan/source_dir.h"
#include "sim/hfvc_approach.h"
#include "sim/hfvc_skill.h"
#include "sim/hfvc_skill_problem.h"
#include "sim/panda.h"
#include "sim/skill_parameters.h"
#include "sim/standard_scenes.h"

namespace shelfplan {
namespace {

TEST(HfvcSkill, FrontPushMovesABox) {
  const WorldSpec spec = push_box_world_spec();
  World world(spec);
  const HfvcParameter p = front_push_parameter(spec, 0.06);
  const Outcome out = execute_hfvc(world, p, SkillOptions{});
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_TRUE(out.faults.empty()) << out.message;
  const double moved = out.reached_pose.translation().x() - spec.object_pose.translation().x();
  EXPECT_GE(moved, 0.04);
  EXPECT_LT(out.add_to_subgoal, 0.05);
  EXPECT_TRUE(out.preconditions_satisfied);
  EXPECT_GT(out.syntheses, 100);
}

// The est-primitive scorer's shortcut: the same push, the arm set at the end of its entry line
// instead of driven there, gives the same result in a fraction of the simulated time.
TEST(HfvcSkill, TeleportedTransitPushesLikeTheDrivenOne) {
  const WorldSpec spec = push_box_world_spec();
  const HfvcParameter p = front_push_parameter(spec, 0.06);
  World driven_world(spec), teleported_world(spec);
  const Outcome driven = execute_hfvc(driven_world, p, SkillOptions{});
  SkillOptions teleport;
  teleport.teleport_transit = true;
  const Outcome teleported = execute_hfvc(teleported_world, p, teleport);
  ASSERT_EQ(teleported.status, ExecutionStatus::kCompleted) << teleported.message;
  EXPECT_TRUE(teleported.faults.empty()) << teleported.message;
  EXPECT_EQ(teleported.preconditions_satisfied, driven.preconditions_satisfied);
  EXPECT_TRUE(teleported.preconditions_satisfied);
  EXPECT_NEAR(teleported.reached_pose.translation().x(), driven.reached_pose.translation().x(),
              0.005);
  EXPECT_LT(teleported.sim_time_s, 0.6 * driven.sim_time_s);
}

TEST(HfvcSkill, ACallersPoseEstimatorIsUsedAtItsPeriod) {
  const WorldSpec spec = push_box_world_spec();
  const HfvcParameter p = front_push_parameter(spec, 0.06);
  // A stale (50 ms) estimate 2 mm off sideways: the push must still work.
  SkillOptions o;
  int calls = 0;
  o.pose_estimator = [&calls](const World& w) {
    ++calls;
    Pose T = w.object_pose();
    T.translation().y() += 0.002;
    return T;
  };
  o.pose_estimator_period = 0.05;
  World world(spec);
  const Outcome out = execute_hfvc(world, p, o);
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_GE(out.reached_pose.translation().x() - spec.object_pose.translation().x(), 0.04);
  EXPECT_GE(calls, 5);
  EXPECT_LE(calls, out.sim_time_s / 0.05 + 2);
  EXPECT_LT(calls, out.syntheses);  // held between calls
  // An estimate 30 cm off is really what synthesis acts on: the push cannot succeed.
  o.pose_estimator = [](const World& w) {
    Pose T = w.object_pose();
    T.translation().x() += 0.3;
    return T;
  };
  World world2(spec);
  const Outcome wrong = execute_hfvc(world2, p, o);
  EXPECT_FALSE(wrong.preconditions_satisfied) << wrong.message;
}

// A thin slab standing in the middle (2.3 cm deep, 8.8 cm tall, a scaled pudding box) pushed
// high on its front: it tips over its back bottom edge onto its face, with the hand following
// only the first half of the turn (the slab falls the rest of the way) and holding its
// orientation loosely (10 N m/rad): the defaults (SkillOptions::topple_follow_fraction,
// topple_rotation_stiffness). In this idealised scene the old settings (1, 300) lay it down too;
// the perceived parameters of problems/tasks/slab_topple.yaml, where they do not, are
// cli.execute_topple's.
TEST(HfvcSkill, AHighPushTopplesAThinSlabOntoItsFace) {
  WorldSpec spec = standard_world_spec();
  spec.object.primitive = Primitive::cuboid(0.0227, 0.079, 0.0882);
  spec.object.mass = 0.09;
  spec.object_pose.translation() << -0.04, 0.0, 0.0441;
  HfvcParameter p;
  p.label = "slab-front-topple";
  p.contact_point << -0.0120, -0.0197, 0.022;
  p.contact_normal << -1, 0, 0;
  // R_y(90 deg) about the back bottom edge.
  p.subgoal.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.subgoal.translation() << 0.0168, 0.0, 0.0121;
  const SkillOptions o;
  World world(spec);
  const Outcome out = execute_hfvc(world, p, o);
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_TRUE(out.faults.empty()) << out.message;
  EXPECT_LT(out.up_axis_angle, 5 * M_PI / 180) << out.message;  // on its face, as aimed
  EXPECT_LT(out.add_to_subgoal, 0.01) << out.message;
  EXPECT_TRUE(out.preconditions_satisfied) << out.message;
}

// Where the approach planner lets the object go: a topple's halfway pose (45 deg of its 90,
// the centroid halfway) with topple_follow_fraction 0.5, else exactly the subgoal.
TEST(HfvcSkill, TheHandFollowsATopplePartWayAndASlideToTheEnd) {
  const Pose start = make_pose(Eigen::Vector3d(-0.04, 0, 0.044), Eigen::Matrix3d::Identity());
  const Pose topple =
      make_pose(Eigen::Vector3d(0.017, 0, 0.012),
                Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  const Pose slide = make_pose(Eigen::Vector3d(0.02, 0.01, 0.044),
                               Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  SkillOptions half;
  half.topple_follow_fraction = 0.5;
  const Pose h = hfvc_followed_pose(start, topple, half);
  EXPECT_NEAR(rotation_angle(start.linear().transpose() * h.linear()), M_PI / 4, 1e-9);
  EXPECT_LT((h.translation() - 0.5 * (start.translation() + topple.translation())).norm(), 1e-12);
  EXPECT_TRUE(hfvc_followed_pose(start, slide, half).isApprox(slide, 0));
  SkillOptions whole;
  whole.topple_follow_fraction = 1;
  EXPECT_TRUE(hfvc_followed_pose(start, topple, whole).isApprox(topple, 0));
  EXPECT_TRUE(hfvc_is_topple(start, topple));
  EXPECT_FALSE(hfvc_is_topple(start, slide));
}

// The soft rotation is for topples only: a push runs at the reference's 300 N m/rad whatever
// topple_rotation_stiffness says, step for step.
TEST(HfvcSkill, TheToppleRotationStiffnessLeavesAPushAlone) {
  const WorldSpec spec = push_box_world_spec();
  const HfvcParameter p = front_push_parameter(spec, 0.06);
  SkillOptions soft, stiff;
  soft.topple_rotation_stiffness = 10;
  stiff.topple_rotation_stiffness = 300;
  World w1(spec), w2(spec);
  const Outcome a = execute_hfvc(w1, p, soft);
  const Outcome b = execute_hfvc(w2, p, stiff);
  EXPECT_TRUE(a.preconditions_satisfied) << a.message;
  EXPECT_TRUE(a.reached_pose.isApprox(b.reached_pose, 0)) << a.message;
  EXPECT_EQ(a.syntheses, b.syntheses);
}

TEST(HfvcSkill, TopContactSlideDragsABoxAlongTheWall) {
  // problems/tasks/demo.yaml's gelatin box, yaw 90 deg, but 1 cm from the left wall (at the
  // task's 1 mm the fingertips' touching edge cannot reach the top face's centre line without
  // the tilted tip face entering the wall: no approach); its parameter
  // "top-slide-to-the-front" presses on the top face and drags it 5 cm to the front.
  WorldSpec spec = standard_world_spec();
  const auto gelatin = find_catalogue_entry("gelatin_box");
  ASSERT_TRUE(gelatin.has_value());
  spec.object.name = "gelatin_box";
  spec.object.primitive = gelatin->primitive;
  spec.object.mass = gelatin->mass;
  spec.object.friction = 0.6;
  spec.object_pose.linear() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  spec.object_pose.translation() << 0.05, 0.276, 0.0365;
  const std::vector<HfvcParameter> params =
      load_hfvc_parameters(std::string(SHELFPLAN_SOURCE_DIR) + "/problems/execute/demo_hfvc.yaml",
                           spec.object_pose, spec.object.primitive, spec.shelf);
  const auto it = std::find_if(params.begin(), params.end(), [](const HfvcParameter& p) {
    return p.label == "top-slide-to-the-front";
  });
  ASSERT_NE(it, params.end());
  ASSERT_GT(it->contact_normal.z(), 0.9);  // a top contact
  World world(spec);
  const Outcome out = execute_hfvc(world, *it, SkillOptions{});
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_TRUE(out.faults.empty()) << out.message;
  const Eigen::Vector3d towards =
      (it->subgoal.translation() - spec.object_pose.translation()).normalized();
  const double moved =
      (out.reached_pose.translation() - spec.object_pose.translation()).dot(towards);
  EXPECT_GE(moved, 0.02) << out.message;
  EXPECT_LT(out.up_axis_angle, 5 * M_PI / 180);  // slid, not tipped
  EXPECT_TRUE(out.preconditions_satisfied) << out.message;
}

// suite-1 task_000's lying sugar box 2 mm from the back wall, dragged 15 cm along y by a press
// on its top: the hand comes in rolled so that the fingers open along y, the drag's direction.
// Held by the default 300 N/m position spring the contact finger is pushed 10 mm open and the
// box moves 3 mm; held shut by the motor's force (SkillOptions::closed_finger_force) it drags it.
double max_finger_opening(const ExecutionLog& log) {
  double open = 0;
  for (const LogRow& r : log.rows)
    if (r.phase == "hfvc")
      open = std::max(
          {open, std::abs(r.q[panda::kFingerDof0]), std::abs(r.q[panda::kFingerDof0 + 1])});
  return open;
}

TEST(HfvcSkill, AClosedHandDoesNotGiveWayToATopSlidesDragAlongItsFingers) {
  WorldSpec spec = standard_world_spec();
  spec.object.primitive = Primitive::cuboid(0.032, 0.148, 0.054);
  spec.object.mass = 0.514;
  spec.object.friction = 0.5;
  spec.object_pose.translation() << 0.1816, 0.0253, 0.027;
  HfvcParameter p;
  p.label = "top-slide-along-the-back-wall";
  p.contact_point << -0.008, 0.037, 0.027;
  p.contact_normal << 0, 0, 1;
  p.subgoal = spec.object_pose;
  p.subgoal.translation().y() = -0.1227;
  SkillOptions spring;
  spring.log_period = 10;
  spring.closed_finger_force = 0;
  SkillOptions held_options = spring;
  held_options.closed_finger_force = 35;
  World spring_world(spec), held_world(spec);
  ExecutionLog spring_log, held_log;
  const Outcome sprung = execute_hfvc(spring_world, p, spring, &spring_log);
  const Outcome held = execute_hfvc(held_world, p, held_options, &held_log);
  ASSERT_EQ(held.status, ExecutionStatus::kCompleted) << held.message;
  EXPECT_GT(max_finger_opening(spring_log), 0.003) << sprung.message;
  EXPECT_LT(max_finger_opening(held_log), 0.001);
  const double moved = spec.object_pose.translation().y() - held.reached_pose.translation().y();
  EXPECT_GE(moved, 0.05) << held.message;
  EXPECT_TRUE(held.preconditions_satisfied) << held.message;
  EXPECT_LT(held.add_to_subgoal, sprung.add_to_subgoal - 0.05);
  // Locked like the spindle (SkillOptions::closed_finger_lock_force), the same drag: the finger
  // stays shut and the box goes 4 cm further than with the spring (not all the way here: where a
  // locked slide stalls is as sensitive to the contact as any top slide's, docs/sim.md).
  SkillOptions locked_options = spring;
  locked_options.closed_finger_lock_force = 100;
  World locked_world(spec);
  ExecutionLog locked_log;
  const Outcome locked = execute_hfvc(locked_world, p, locked_options, &locked_log);
  ASSERT_EQ(locked.status, ExecutionStatus::kCompleted) << locked.message;
  EXPECT_LT(max_finger_opening(locked_log), 0.001);
  EXPECT_LT(locked.add_to_subgoal, sprung.add_to_subgoal - 0.03) << locked.message;
  EXPECT_GT(locked_world.finger_lock(), 0);  // engaged with the hand shut
  // A skill without the option on the same world releases it.
  execute_hfvc(locked_world, p, spring);
  EXPECT_EQ(locked_world.finger_lock(), 0);
}

TEST(HfvcSkill, AssumedHandFrictionStaysAboveTheFloorsWhenThePadsCan) {
  EXPECT_DOUBLE_EQ(assumed_hand_friction(1.0, 0.4, 0.5), 0.5);   // plain margin
  EXPECT_DOUBLE_EQ(assumed_hand_friction(1.0, 0.6, 0.5), 0.8);   // half the surplus
  EXPECT_DOUBLE_EQ(assumed_hand_friction(0.5, 0.6, 0.5), 0.25);  // pads cannot drag: as is
}

// The standard world with a box of `size` (m), `mass` (kg) and floor friction 0.5 resting at
// `position` (its centre).
WorldSpec box_world_spec(const Eigen::Vector3d& size, double mass,
                         const Eigen::Vector3d& position) {
  WorldSpec spec = standard_world_spec();
  spec.object.primitive = Primitive::cuboid(size.x(), size.y(), size.z());
  spec.object.mass = mass;
  spec.object.friction = 0.5;
  spec.object_pose.translation() = position;
  return spec;
}

TEST(HfvcSkill, PivotAgainstTheBackWallRotatesABox) {
  // problems/hfvc/box_pivot_wall.yaml: a cracker box tipped about its bottom back edge.
  const WorldSpec spec = box_world_spec({0.06, 0.158, 0.21}, 0.411, {0.098176, 0, 0.105});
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
  const WorldSpec spec = push_box_world_spec(0.05);
  World world(spec);
  const WorldState start = world.save();
  const HfvcParameter p = front_push_parameter(spec, 0.05);
  const Outcome a = execute_hfvc(world, p, SkillOptions{});
  const WorldState after_a = world.save();
  world.restore(start);
  EXPECT_TRUE(world.save() == start);
  const Outcome b = execute_hfvc(world, p, SkillOptions{});
  EXPECT_TRUE(world.save() == after_a);
  EXPECT_EQ(a.reached_pose.matrix(), b.reached_pose.matrix());
  EXPECT_EQ(a.steps, b.steps);
}

TEST(HfvcSkill, TheSynthesisAssumesAFingertipPatch) {
  // A point push on open floor leaves the yaw about the hand point free (not well posed: the box
  // may turn away under the finger); the fingertip's 5 mm patch resists that torsion.
  const WorldSpec spec = push_box_world_spec();
  const World world(spec);
  const HfvcParameter p = front_push_parameter(spec, 0.05);
  const SkillOptions o;
  const HfvcProblem patch = hfvc_skill_problem(world, p, o, spec.object_pose);
  EXPECT_EQ(patch.hand.num_points(), o.hand_patch_points);
  EXPECT_GE(patch.hand.num_points(), 3);
  const HfvcCommand with_patch = HfvcSynthesizer(patch, o.hfvc).synthesize(spec.object_pose);
  ASSERT_TRUE(with_patch.ok()) << with_patch.message;
  EXPECT_TRUE(with_patch.diagnostics.well_posed);
  SkillOptions point = o;
  point.hand_patch_points = 1;
  const HfvcProblem single = hfvc_skill_problem(world, p, point, spec.object_pose);
  EXPECT_EQ(single.hand.num_points(), 1);
  const HfvcCommand with_point = HfvcSynthesizer(single, o.hfvc).synthesize(spec.object_pose);
  ASSERT_TRUE(with_point.ok()) << with_point.message;
  EXPECT_FALSE(with_point.diagnostics.well_posed);
}

// A 10 cm tall box on open floor, the finger on its top face `offset` along x from the centre:
// a top pivot, -x and `yaw_deg` about the vertical (docs/sim.md, "Why pivots fail").
HfvcProblem top_pivot_problem(const SkillOptions& o, double yaw_deg, double offset = 0.0) {
  const WorldSpec spec = box_world_spec({0.09, 0.06, 0.10}, 0.3, {0.0, 0.0, 0.05});
  const World world(spec);
  HfvcParameter p;
  p.contact_point << offset, 0.0, 0.05;
  p.contact_normal << 0, 0, 1;
  p.subgoal = spec.object_pose;
  p.subgoal.translation().x() -= 0.06;
  p.subgoal.linear() =
      Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return hfvc_skill_problem(world, p, o, spec.object_pose);
}

TEST(HfvcSkill, ThePivotBoundAppliesToTurnsInTheSameStablePoseOnly) {
  SkillOptions o;
  o.pivot_max_angular_acceleration = 0.5;
  const HfvcProblem pivot = top_pivot_problem(o, 30);
  EXPECT_DOUBLE_EQ(hfvc_skill_synthesis_options(pivot, o).force.max_angular_acceleration, 0.5);
  // A slide (no turn) and a topple (a turn that changes the stable pose) keep the default.
  const HfvcProblem slide = top_pivot_problem(o, 0);
  EXPECT_FALSE(
      std::isfinite(hfvc_skill_synthesis_options(slide, o).force.max_angular_acceleration));
  HfvcProblem topple = slide;
  topple.subgoal.linear() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_FALSE(
      std::isfinite(hfvc_skill_synthesis_options(topple, o).force.max_angular_acceleration));
  // Off (the default): the skill's options unchanged for a pivot too.
  const SkillOptions off;
  EXPECT_FALSE(std::isfinite(hfvc_skill_synthesis_options(top_pivot_problem(off, 30), off)
                                 .force.max_angular_acceleration));
}

TEST(HfvcSkill, BoundedPivotAccelerationCommandsAFirmerPress) {
  // Unbounded, the quasi-dynamic force QP balances the drag's tipping moment with a predicted
  // turn acceleration and asks for a light press; bounded, the press must carry it.
  SkillOptions o;
  const HfvcProblem problem = top_pivot_problem(o, 30);
  const HfvcCommand loose = HfvcSynthesizer(problem, hfvc_skill_synthesis_options(problem, o))
                                .synthesize(problem.current);
  o.pivot_max_angular_acceleration = 0.5;
  const HfvcCommand bounded = HfvcSynthesizer(problem, hfvc_skill_synthesis_options(problem, o))
                                  .synthesize(problem.current);
  ASSERT_TRUE(loose.ok()) << loose.message;
  ASSERT_TRUE(bounded.ok()) << bounded.message;
  ASSERT_EQ(loose.n_f, 1);
  ASSERT_EQ(bounded.n_f, 1);
  // Measured: 9.7 N unbounded, 23.8 N bounded.
  EXPECT_GT(std::abs(bounded.eta_f(0)), 1.5 * std::abs(loose.eta_f(0)))
      << "loose " << loose.eta_f.transpose() << ", bounded " << bounded.eta_f.transpose();
  EXPECT_LE(bounded.acceleration.tail<3>().cwiseAbs().maxCoeff(), 0.5 + 1e-6);
  // The finger 3 cm behind the centre: unbounded a 2.5 N press is "ok"; bounded, no forces
  // turn the box with so small a lever, so the generator's start check drops the parameter.
  SkillOptions off;
  const HfvcProblem behind = top_pivot_problem(off, 30, -0.03);
  EXPECT_TRUE(HfvcSynthesizer(behind, hfvc_skill_synthesis_options(behind, off))
                  .synthesize(behind.current)
                  .ok());
  EXPECT_FALSE(HfvcSynthesizer(behind, hfvc_skill_synthesis_options(behind, o))
                   .synthesize(behind.current)
                   .ok());
}

TEST(HfvcSkill, AStartPressAboveTheCapCanBeRefused) {
  // The demo's sugar box (3.9 x 8.9 x 14 cm) dragged 8.9 cm along y by a finger on its top 2.2 cm
  // behind the centre: mu * h = 7 cm against 4.45 cm to the leading edge, so only a hard press
  // behind the centre keeps it from tipping (the force QP asks for ~68 N; the hand caps 40 N).
  const WorldSpec spec = box_world_spec({0.039, 0.089, 0.14}, 0.41, {0.0, 0.05, 0.07});
  World world(spec);
  HfvcParameter p;
  p.contact_point << -0.0097, -0.0222, 0.07;
  p.contact_normal << 0, 0, 1;
  p.subgoal = spec.object_pose;
  p.subgoal.translation().y() += 0.089;
  SkillOptions o;
  EXPECT_TRUE(o.refuse_start_press_above_cap);  // the default since 2026-12-24
  o.refuse_start_press_above_cap = false;
  const HfvcCommand loose = hfvc_start_synthesis(hfvc_skill_scene(world), p, o, spec.object_pose);
  ASSERT_TRUE(loose.ok()) << loose.message;
  EXPECT_GT(loose.eta_f.norm(), o.max_hand_force);
  o.refuse_start_press_above_cap = true;
  const HfvcCommand refused = hfvc_start_synthesis(hfvc_skill_scene(world), p, o, spec.object_pose);
  EXPECT_EQ(refused.status, HfvcStatus::kInfeasibleForce);
  EXPECT_NE(refused.message.find("above the hand's 40 N cap"), std::string::npos)
      << refused.message;
  // The skill refuses it the same way, before a simulated step.
  const Outcome out = execute_hfvc(world, p, o);
  EXPECT_TRUE(out.has_fault(Fault::kSynthesisFailed)) << out.message;
  EXPECT_EQ(out.steps, 0);
}

TEST(HfvcSkill, ContactModesDoNotFlipUnderPoseEstimateNoise) {
  // A box pushed along the right wall it stands 1 mm from: with 0.7 mm of pose-estimate noise
  // per axis, the library's 0.5 mm stick/separation tolerances flip the wall and floor contacts
  // between sliding and separating from one synthesis to the next; the skill's do not.
  WorldSpec spec = push_box_world_spec();
  spec.object_pose.translation().y() = -(spec.shelf.width() / 2 - 0.05 - 0.001);
  const HfvcParameter p = front_push_parameter(spec, 0.05);
  auto flips = [&](const ContactOptions& c) {
    const std::vector<Plane> planes = spec.shelf.planes();
    const std::vector<EnvironmentContact> truth =
        find_environment_contacts(spec.object.primitive, spec.object_pose, p.subgoal, planes, c);
    int walls = 0;
    for (const EnvironmentContact& e : truth) walls += e.plane == "right";
    EXPECT_GT(walls, 0) << "the wall is a contact";
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0, 0.0007);
    int flipped = 0;
    for (int k = 0; k < 20; ++k) {
      Pose est = spec.object_pose;
      est.translation() += Eigen::Vector3d(n(rng), n(rng), n(rng));
      for (const EnvironmentContact& e :
           find_environment_contacts(spec.object.primitive, est, p.subgoal, planes, c))
        for (const EnvironmentContact& t : truth)
          if (t.plane == e.plane && t.object_point.isApprox(e.object_point) && t.mode != e.mode)
            ++flipped;
    }
    return flipped;
  };
  EXPECT_EQ(flips(SkillOptions{}.hfvc.contacts), 0);
  EXPECT_GT(flips(ContactOptions{}), 0);  // the library defaults: the test can tell
}

}  // namespace
}  // namespace shelfplan
