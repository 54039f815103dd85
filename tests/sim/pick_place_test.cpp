// Antipodal grasp generation (sim/grasp.h), pick-and-place parameter files and an execution end
// to end (sim/pick_place_skill.h).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>

#include "geometry/input_error.h"
#include "geometry/scene.h"
#include "shelfplan/source_dir.h"
#include "sim/grasp.h"
#include "sim/motion_planning.h"
#include "sim/panda.h"
#include "sim/pick_place_skill.h"
#include "sim/skill_parameters.h"
#include "tests/scratch_path.h"

namespace shelfplan {
namespace {

// The pads are antipodal when both contact points (TCP +/- width/2 along the closing axis) lie
// on the object's surface with outward normals along -/+ the closing axis.
void expect_proper_frame(const Grasp& g) {
  const Eigen::Matrix3d R = g.object_T_tcp.linear();
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12) << g.label;
  EXPECT_NEAR(R.determinant(), 1, 1e-12) << g.label;
  EXPECT_NEAR((R.col(2) - g.approach).norm(), 0, 1e-12) << g.label;
  EXPECT_NEAR((R.col(1) - g.closing).norm(), 0, 1e-12) << g.label;
}

TEST(Grasp, CuboidPairsOnlyTheFacesThatFitTheHand) {
  // Sugar box scaled to 0.8 in z: only the 38 mm pair fits the 75 mm hand.
  const Primitive box = Primitive::cuboid(0.038, 0.089, 0.14);
  GraspOptions normals_only;
  normals_only.cuboid_approach_step = M_PI / 2;
  EXPECT_EQ(antipodal_grasps(box, normals_only).size(), 8u);  // -y, +y, -z, +z; two rolls
  const std::vector<Grasp> grasps = antipodal_grasps(box);
  ASSERT_EQ(grasps.size(), 24u);  // every 30 deg around x; two rolls
  int along_normals = 0;
  for (const Grasp& g : grasps) {
    expect_proper_frame(g);
    EXPECT_NEAR(std::abs(g.closing.x()), 1, 1e-12) << g.label;
    EXPECT_NEAR(g.approach.x(), 0, 1e-12) << g.label;
    EXPECT_DOUBLE_EQ(g.width, 0.038);
    // Both contact points on the two x faces, inside them.
    const Eigen::Vector3d p = g.object_T_tcp.translation();
    for (double s : {-1.0, 1.0}) {
      const Eigen::Vector3d c = p + s * 0.5 * g.width * g.closing;
      EXPECT_NEAR(std::abs(c.x()), 0.019, 1e-12) << g.label;
      EXPECT_LT(std::abs(c.y()), 0.0445) << g.label;
      EXPECT_LT(std::abs(c.z()), 0.07) << g.label;
    }
    EXPECT_GT(g.depth, 0.002);
    // Along a face normal the tips are `depth` past that face.
    const double half = box.support(g.approach);
    if (std::abs(std::abs(g.approach.y()) - 1) < 1e-12 ||
        std::abs(std::abs(g.approach.z()) - 1) < 1e-12) {
      ++along_normals;
      EXPECT_NEAR(p.dot(g.approach), -half + g.depth, 1e-12) << g.label;
    }
  }
  EXPECT_EQ(along_normals, 8);
}

TEST(Grasp, CylinderGraspsGoAcrossTheDiameter) {
  const Primitive can = Primitive::cylinder(0.033, 0.101);  // tomato soup can
  GraspOptions o;
  o.cylinder_axial_angles = 4;
  o.cylinder_side_angles = 6;
  o.cylinder_tilts = {};  // the tilted family: the next test
  const std::vector<Grasp> grasps = antipodal_grasps(can, o);
  // Axial: 2 approaches x 4 closing angles x 2 rolls; side: 6 approaches x 2 rolls. The height
  // (101 mm) does not fit.
  ASSERT_EQ(grasps.size(), 2u * 4 * 2 + 6 * 2);
  for (const Grasp& g : grasps) {
    expect_proper_frame(g);
    EXPECT_NEAR(g.closing.z(), 0, 1e-12) << g.label;
    EXPECT_DOUBLE_EQ(g.width, 0.066);
    const Eigen::Vector3d p = g.object_T_tcp.translation();
    // The pads touch the side where the chord through the axis along the closing direction
    // meets it: that chord must lie on the pads, i.e. the TCP is on the plane through the axis
    // spanned by the approach, and the tips are past the axis (side) or on it (axial).
    const Eigen::Vector3d off_plane = p - p.dot(g.approach) * g.approach;
    EXPECT_NEAR(off_plane.head<2>().norm(), 0, 1e-12) << g.label;
    if (std::abs(g.approach.z()) < 1e-9) {
      EXPECT_GT(p.dot(g.approach), 0) << "side grasp tips must pass the axis: " << g.label;
      EXPECT_LT(p.dot(g.approach), 0.12 - 0.033) << g.label;
    } else {
      EXPECT_NEAR(p.head<2>().norm(), 0, 1e-12) << g.label;
    }
  }
}

TEST(Grasp, TiltedCylinderGraspsKeepThePadsOnTheDiameter) {
  const Primitive can = Primitive::cylinder(0.037, 0.089);  // a master chef can at 0.73 scale
  GraspOptions o;
  o.cylinder_axial_angles = 4;
  o.cylinder_side_angles = 6;
  o.cylinder_tilts = {M_PI / 6};
  const std::vector<Grasp> grasps = antipodal_grasps(can, o);
  // Axial 16 and side 12 as above, plus 2 ends x 4 closing angles x 2 sides x 2 rolls tilted.
  ASSERT_EQ(grasps.size(), 16u + 12 + 32);
  int tilted = 0;
  for (const Grasp& g : grasps) {
    const double from_axis = std::acos(std::min(1.0, std::abs(g.approach.z())));
    if (std::abs(from_axis - M_PI / 6) > 1e-9) continue;
    ++tilted;
    SCOPED_TRACE(g.label);
    expect_proper_frame(g);
    EXPECT_NEAR(g.closing.z(), 0, 1e-12);
    EXPECT_DOUBLE_EQ(g.width, 0.074);
    const Eigen::Vector3d p = g.object_T_tcp.translation();
    // The TCP is on the plane through the axis normal to the closing axis, and the pads'
    // centre line passes through the centroid, so they cover the contact lines there.
    EXPECT_NEAR(p.dot(g.closing), 0, 1e-12);
    EXPECT_NEAR((p - p.dot(g.approach) * g.approach).norm(), 0, 1e-12);
    EXPECT_GE(p.dot(g.approach), o.tilted_tip_past_centre - 1e-12);
    // The fingertips stay inside the 2R x h section short of its far side, and the depth
    // counts from where the centre line enters it.
    const double radial = g.approach.head<2>().norm(), axial = std::abs(g.approach.z());
    const double leave = std::min(0.037 / radial, 0.0445 / axial);
    EXPECT_LE(p.dot(g.approach), leave - o.tip_clearance + 1e-12);
    EXPECT_NEAR(g.depth - p.dot(g.approach), leave, 1e-12);  // symmetric section: enter = leave
  }
  EXPECT_EQ(tilted, 32);
}

TEST(Grasp, ShortCylinderAlsoGraspsAcrossItsHeight) {
  const Primitive tuna = Primitive::cylinder(0.0425, 0.033);  // 85 mm diameter: too wide
  GraspOptions o;
  o.cylinder_side_angles = 4;
  const std::vector<Grasp> grasps = antipodal_grasps(tuna, o);
  ASSERT_EQ(grasps.size(), 8u);
  for (const Grasp& g : grasps) {
    EXPECT_NEAR(std::abs(g.closing.z()), 1, 1e-12);
    EXPECT_DOUBLE_EQ(g.width, 0.033);
  }
}

TEST(Grasp, TooWideObjectsHaveNone) {
  EXPECT_TRUE(antipodal_grasps(Primitive::cylinder(0.051, 0.139)).empty());  // master chef can
  EXPECT_TRUE(antipodal_grasps(Primitive::cuboid(0.08, 0.1, 0.2)).empty());
}

TEST(Grasp, MakeGraspRejectsWhatIsNotAntipodal) {
  const Primitive box = Primitive::cuboid(0.038, 0.089, 0.14);
  Grasp g;
  std::string why;
  EXPECT_FALSE(make_grasp(box, {0, 0, -1}, {1, 0, 0.2}, 0.03, 0, {}, &g, &why));
  EXPECT_FALSE(make_grasp(box, {0, 0, -1}, {1, 1, 0}, 0.03, 0, {}, &g, &why));
  EXPECT_NE(why.find("pair of cuboid faces"), std::string::npos) << why;
  EXPECT_FALSE(make_grasp(box, {0, 0, -1}, {0, 1, 0}, 0.03, 0, {}, &g, &why));  // 89 mm
  EXPECT_NE(why.find("exceeds"), std::string::npos) << why;
  EXPECT_FALSE(make_grasp(box, {0, 0, -1}, {1, 0, 0}, 0.03, 0.05, {}, &g, &why));  // off the box
  ASSERT_TRUE(make_grasp(box, {0, 0, -1}, {1, 0, 0}, 0.03, 0.02, {}, &g, &why)) << why;
  EXPECT_NEAR(g.object_T_tcp.translation().z(), 0.07 - 0.03, 1e-12);
  EXPECT_NEAR(std::abs(g.object_T_tcp.translation().y()), 0.02, 1e-12);
}

TEST(Grasp, RankingPrefersFromAboveAndDropsFromBelow) {
  const Primitive box = Primitive::cuboid(0.038, 0.089, 0.14);
  const Pose start = Pose::Identity();
  Pose place = Pose::Identity();
  place.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<Grasp> ranked = ranked_grasps(box, start, place, {});
  ASSERT_FALSE(ranked.empty());
  EXPECT_NEAR(ranked.front().approach.z(), -1, 1e-12);
  for (const Grasp& g : ranked) EXPECT_LT(g.approach.z(), 0.5) << g.label;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = scratch_path(name);
  std::ofstream(path) << text;
  return path;
}

Shelf no_top_shelf() {
  Shelf s;
  s.type = "no_top";
  s.walls = walls_of_type("no_top");
  return s;
}

TEST(PickPlaceParameters, ReadsTheShippedFile) {
  const Primitive box = Primitive::cuboid(0.038, 0.089, 0.14);
  const auto params = load_pick_place_parameters(
      SHELFPLAN_SOURCE_DIR "/problems/execute/middle_pick_place.yaml", box, no_top_shelf(), {});
  ASSERT_EQ(params.size(), 4u);
  ASSERT_TRUE(params[0].grasp.has_value());
  EXPECT_NEAR(params[0].grasp->approach.z(), -1, 1e-12);
  EXPECT_FALSE(params[1].grasp.has_value());
  EXPECT_NEAR(params[0].placement.translation().y(), -0.15, 1e-12);
  EXPECT_NEAR(params[0].placement.translation().z(), 0.07, 1e-12);  // resting on the floor
}

TEST(PickPlaceParameters, BadGraspsAndPlacementsAreInputErrors) {
  const Primitive box = Primitive::cuboid(0.038, 0.089, 0.14);
  const Shelf shelf = no_top_shelf();
  const std::string wide = write_temp("pp_wide.yaml",
                                      "pick_place:\n"
                                      "  - grasp: {approach: [0, 0, -1], closing: [0, 1, 0]}\n"
                                      "    placement: {position: [0, 0]}\n");
  EXPECT_THROW(load_pick_place_parameters(wide, box, shelf, {}), InputError);
  const std::string outside = write_temp("pp_out.yaml",
                                         "pick_place:\n"
                                         "  - placement: {position: [0.5, 0]}\n");
  EXPECT_THROW(load_pick_place_parameters(outside, box, shelf, {}), InputError);
  const std::string index = write_temp("pp_index.yaml",
                                       "pick_place:\n"
                                       "  - grasp: {index: 24}\n"
                                       "    placement: {position: [0, 0]}\n");
  EXPECT_THROW(load_pick_place_parameters(index, box, shelf, {}), InputError);
  const std::string typo = write_temp("pp_typo.yaml",
                                      "pick_place:\n"
                                      "  - placment: {position: [0, 0]}\n");
  EXPECT_THROW(load_pick_place_parameters(typo, box, shelf, {}), InputError);
}

// problems/tasks/middle_pick_place.yaml without the engine: the sugar box (z scaled by 0.8)
// standing in the middle of a shelf without a top, moved 20 cm to the right and turned 30 deg.
// The robot base is 0.10 m higher than the default: from the default a straight-down hand
// reaches TCP heights of only ~0.15 m at the shelf's centre, not enough to lift this box.
WorldSpec middle_spec() {
  WorldSpec spec;
  spec.robot_base.translation() << -0.60, 0, -0.30;
  spec.shelf = no_top_shelf();
  spec.object.primitive = Primitive::cuboid(0.038, 0.089, 0.14);
  spec.object.mass = 0.514 * 0.8;
  spec.object.friction = 0.5;
  spec.object_pose = placement_pose(spec.object.primitive, Placement{{0.0, 0.05}, 0.0, "z-"});
  return spec;
}

// The middle box placed 20 cm to the side from above, with `options`; the report and the
// world's finger lock after the skill if asked for.
Outcome place_from_above(const SkillOptions& options, PickPlaceReport* report = nullptr,
                         double* finger_lock_after = nullptr) {
  World world(middle_spec());
  PickPlaceParameter p;
  p.label = "from-above";
  p.placement =
      placement_pose(world.spec().object.primitive, Placement{{0.0, -0.15}, M_PI / 6, "z-"});
  const Outcome out = execute_pick_place(world, p, options, {}, nullptr, report);
  if (finger_lock_after) *finger_lock_after = world.finger_lock();
  return out;
}

TEST(PickPlaceSkill, MovesAnObjectPlacedInTheMiddle) {
  PickPlaceReport report;
  const Outcome out = place_from_above({}, &report);
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_TRUE(out.faults.empty()) << out.message;
  ASSERT_TRUE(report.grasp.has_value());
  EXPECT_NEAR(report.grip_width, 0.038, 0.003);
  const double moved = (out.reached_pose.translation() - out.start_pose.translation()).norm();
  EXPECT_GT(moved, 0.15);
  EXPECT_LT(out.add_to_subgoal, 0.01) << "reached " << out.reached_pose.translation().transpose();
  EXPECT_TRUE(out.preconditions_satisfied);
}

// A teleported what-if must end the placement as the fully driven run does, having moved the
// box, in less simulated time.
void expect_places_like_the_driven_one(const Outcome& teleported, const Outcome& driven) {
  ASSERT_EQ(teleported.status, ExecutionStatus::kCompleted) << teleported.message;
  EXPECT_TRUE(teleported.faults.empty()) << teleported.message;
  EXPECT_TRUE(teleported.preconditions_satisfied);
  EXPECT_EQ(teleported.preconditions_satisfied, driven.preconditions_satisfied);
  EXPECT_GT((teleported.reached_pose.translation() - teleported.start_pose.translation()).norm(),
            0.15);
  EXPECT_LT((teleported.reached_pose.translation() - driven.reached_pose.translation()).norm(),
            0.005);
  EXPECT_LT(
      rotation_angle(teleported.reached_pose.linear().transpose() * driven.reached_pose.linear()),
      2.0 * M_PI / 180);
  EXPECT_LT(teleported.sim_time_s, driven.sim_time_s);
}

TEST(PickPlaceSkill, TeleportedTransitPlacesLikeTheDrivenOne) {
  SkillOptions teleport;
  teleport.teleport_transit = true;
  expect_places_like_the_driven_one(place_from_above(teleport), place_from_above({}));
}

TEST(PickPlaceSkill, TeleportedCarryPlacesLikeTheDrivenOne) {
  // est-primitive's what-if: transit and transfer teleported, the object carried in the hand
  // pose it was lifted in.
  SkillOptions what_if;
  what_if.teleport_transit = true;
  what_if.teleport_carry = true;
  const Outcome driven = place_from_above({});
  const Outcome teleported = place_from_above(what_if);
  expect_places_like_the_driven_one(teleported, driven);
  // The transfer is most of the carry: at least a third of the simulated time goes.
  EXPECT_LT(teleported.sim_time_s, 0.67 * driven.sim_time_s);
}

TEST(PickPlaceSkill, LockedClosedFingersStillOpenAndGrasp) {
  // The lock holds only a hand commanded and found shut: the grasp opens, squeezes and lets go.
  SkillOptions locked;
  locked.closed_finger_lock_force = 100;
  PickPlaceReport report;
  double lock_after = -1;
  const Outcome out = place_from_above(locked, &report, &lock_after);
  ASSERT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_NEAR(report.grip_width, 0.038, 0.003);
  EXPECT_LT(out.add_to_subgoal, 0.01);
  EXPECT_EQ(lock_after, 0);  // the hand ends open
}

TEST(PickPlaceSkill, PicksACylinderAcrossItsDiameter) {
  // A tomato soup can standing in the middle; from the default base (it is lower than the box).
  WorldSpec spec = middle_spec();
  spec.robot_base.translation() << -0.60, 0, -0.40;
  spec.object.primitive = Primitive::cylinder(0.033, 0.101);
  spec.object.mass = 0.349;
  spec.object_pose = placement_pose(spec.object.primitive, Placement{{0.0, 0.05}, 0.0, "z-"});
  World world(spec);
  PickPlaceParameter p;
  p.placement = placement_pose(spec.object.primitive, Placement{{-0.05, 0.15}, 0.0, "z-"});
  PickPlaceReport report;
  const Outcome out = execute_pick_place(world, p, SkillOptions{}, {}, nullptr, &report);
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_NEAR(report.grip_width, 0.066, 0.003);
  EXPECT_LT(out.add_to_subgoal, 0.01);
  EXPECT_TRUE(out.preconditions_satisfied);
}

// A completed, fault-free pick-and-place that moved the object at least 15 cm and put it
// within 1 cm (ADD) of its placement.
void expect_moved_and_placed(const Outcome& out) {
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_TRUE(out.faults.empty()) << out.message;
  EXPECT_GT((out.reached_pose.translation() - out.start_pose.translation()).norm(), 0.15);
  EXPECT_LT(out.add_to_subgoal, 0.01);
  EXPECT_TRUE(out.preconditions_satisfied);
}

// The standing gelatin box in the middle of a shelf with a top: no straight-down hand fits
// under the top wall, and the hand tilted 30 deg down into the shelf cannot be carried back on
// its IK branch to 10 cm before the opening (the arm would fold onto its base). The entry line
// then starts where the arm still reaches, outside the opening by at least
// min_entry_clearance, and the pick-and-place runs.
WorldSpec standing_gelatin_box_in_the_middle() {
  WorldSpec spec;
  spec.robot_base.translation() << -0.60, 0, -0.40;  // the default of task files
  spec.shelf.friction = 0.6;
  spec.object.primitive = Primitive::cuboid(0.028, 0.085, 0.073);
  spec.object.mass = 0.097;
  spec.object.friction = 0.5;
  spec.object_pose = placement_pose(spec.object.primitive, Placement{{0.05, 0.0}, M_PI / 2, "z-"});
  return spec;
}

TEST(PickPlaceSkill, EntersUnderATopWallFromWhereTheArmReaches) {
  const WorldSpec spec = standing_gelatin_box_in_the_middle();
  PickPlaceParameter p;
  p.placement = placement_pose(spec.object.primitive, Placement{{-0.15, 0.0}, M_PI / 2, "z-"});

  SkillOptions full_entry_only;
  full_entry_only.min_entry_clearance = full_entry_only.entry_clearance;
  World before_fix(spec);
  EXPECT_FALSE(plan_pick_place(planning_scene(before_fix), p, full_entry_only).feasible);

  World world(spec);
  const SkillOptions o;
  const PickPlaceMotion plan = plan_pick_place(planning_scene(world), p, o);
  ASSERT_TRUE(plan.feasible) << plan.message;
  const double front = -spec.shelf.depth() / 2;
  const double entry_x = world.model()
                             .link_pose(spec.robot_base, plan.approach.entry,
                                        world.model().link_index(panda::kTcpLink))
                             .translation()
                             .x();
  EXPECT_LE(entry_x, front - o.min_entry_clearance + 1e-3);
  EXPECT_GT(entry_x, front - o.entry_clearance + 1e-3);  // shortened, not the full line

  const Outcome out = execute_pick_place(world, p, o);
  expect_moved_and_placed(out);
}

// A box standing 1 mm from the back wall, grasped from above across its width: the lift
// along the wall must not be refused for the wall being closer than the carried object's
// margin (it is lifted along it, not into it), and the box ends where it is placed.
TEST(PickPlaceSkill, LiftsAnObjectStandingAgainstTheBackWall) {
  WorldSpec spec = middle_spec();
  spec.object.primitive = Primitive::cuboid(0.05, 0.05, 0.10);
  spec.object.mass = 0.3;
  const double x = spec.shelf.depth() / 2 - 0.025 - 0.001;
  spec.object_pose = placement_pose(spec.object.primitive, Placement{{x, 0.0}, 0.0, "z-"});
  World world(spec);
  PickPlaceParameter p;
  p.placement = placement_pose(spec.object.primitive, Placement{{0.0, -0.1}, 0.0, "z-"});
  const Outcome out = execute_pick_place(world, p, SkillOptions{});
  expect_moved_and_placed(out);
}

TEST(PickPlaceSkill, SlipperyPadsLoseTheObject) {
  // Friction alone holds the object: with pads of friction 0.05 the 20 N squeeze per finger
  // holds 2 N, less than the box's 4 N weight, so it slides out on the lift.
  WorldOptions slippery;
  slippery.finger_friction = 0.05;
  World world(middle_spec(), slippery);
  PickPlaceParameter p;
  p.placement =
      placement_pose(world.spec().object.primitive, Placement{{0.0, -0.15}, M_PI / 6, "z-"});
  const Outcome out = execute_pick_place(world, p, SkillOptions{});
  EXPECT_EQ(out.status, ExecutionStatus::kFault) << out.message;
  EXPECT_TRUE(out.has_fault(Fault::kObjectLost)) << out.message;
  EXPECT_NE(out.message.find("lift"), std::string::npos) << out.message;
  EXPECT_FALSE(out.preconditions_satisfied);
}

TEST(PickPlaceSkill, InfeasibleGraspIsNoApproachAndTouchesNothing) {
  World world(middle_spec());
  const WorldState before = world.save();
  PickPlaceParameter p;
  Grasp from_below;
  ASSERT_TRUE(make_grasp(world.spec().object.primitive, {0, 0, 1}, {1, 0, 0}, 0.03, 0, {},
                         &from_below, nullptr));
  p.grasp = from_below;  // the hand would have to be under the shelf floor
  p.placement = placement_pose(world.spec().object.primitive, Placement{{0.0, -0.15}, 0.0, "z-"});
  const Outcome out = execute_pick_place(world, p, SkillOptions{});
  EXPECT_EQ(out.status, ExecutionStatus::kNoApproach) << out.message;
  EXPECT_FALSE(out.preconditions_satisfied);
  EXPECT_TRUE(world.save() == before);
}

}  // namespace
}  // namespace shelfplan

namespace shelfplan {
namespace {

// plan_pick is the first part of plan(): a grasp whose whole motion plans picks, and a grasp
// whose plan fails before the placement ("pre-grasp", "descent", "lift") does not pick.
TEST(PickPlaceSkill, PickPlanIsThePartOfTheWholePlanBeforeThePlacement) {
  World world(middle_spec());
  const PickPlaceMotionPlanner planner(planning_scene(world), SkillOptions{});
  const Pose placement =
      placement_pose(world.spec().object.primitive, Placement{{0.0, -0.15}, 0.0, "z-"});
  GraspOptions go;
  go.max_width = SkillOptions{}.max_grasp_width;
  int whole = 0;
  for (const Grasp& g :
       ranked_grasps(world.spec().object.primitive, world.object_pose(), placement, go)) {
    PickPlaceParameter p;
    p.grasp = g;
    p.placement = placement;
    const PickPlaceMotion all = planner.plan(p);
    const PickPlaceMotion pick = planner.plan_pick(g);
    SCOPED_TRACE(g.label + ": " + all.message + " / " + pick.message);
    const bool failed_early = all.message.find("pre-grasp") != std::string::npos ||
                              all.message.find("descent to the grasp") != std::string::npos ||
                              all.message.find("lift") != std::string::npos;
    if (all.feasible) {
      ++whole;
      EXPECT_TRUE(pick.feasible);
      EXPECT_EQ(pick.lift.size(), all.lift.size());
    }
    if (failed_early) {
      EXPECT_FALSE(pick.feasible);
    }
    if (!all.feasible && !failed_early) {
      EXPECT_TRUE(pick.feasible);
    }
  }
  EXPECT_GT(whole, 0);
}

// plan_place continues plan_pick: together they decide exactly what plan() decides for one
// grasp and placement, with the same waypoints, and without a feasible pick nothing is placed.
TEST(PickPlaceSkill, PickThenPlacePlanIsTheWholePlan) {
  World world(middle_spec());
  const PickPlaceMotionPlanner planner(planning_scene(world), SkillOptions{});
  const Primitive& box = world.spec().object.primitive;
  GraspOptions go;
  go.max_width = SkillOptions{}.max_grasp_width;
  int feasible = 0, infeasible = 0;
  for (const Placement& where :
       {Placement{{0.0, -0.15}, 0.0, "z-"}, Placement{{0.12, 0.2}, 0.5, "z-"},
        Placement{{-0.1, 0.1}, 0.0, "x+"}}) {
    const Pose placement = placement_pose(box, where);
    for (const Grasp& g : ranked_grasps(box, world.object_pose(), placement, go)) {
      PickPlaceParameter p;
      p.grasp = g;
      p.placement = placement;
      const PickPlaceMotion all = planner.plan(p);
      const PickPlaceMotion pick = planner.plan_pick(g);
      const PickPlaceMotion place = planner.plan_place(pick, placement);
      SCOPED_TRACE(g.label + ": " + all.message + " / " + place.message);
      EXPECT_EQ(place.feasible, all.feasible);
      if (!pick.feasible) {
        EXPECT_FALSE(place.feasible);
      }
      if (all.feasible) {
        ++feasible;
        EXPECT_EQ(place.transfer.size(), all.transfer.size());
        EXPECT_EQ(place.retreat.size(), all.retreat.size());
      } else if (pick.feasible) {
        ++infeasible;  // refused after the pick: what the parameter generator now checks
      }
    }
  }
  EXPECT_GT(feasible, 0);
}

}  // namespace
}  // namespace shelfplan

namespace shelfplan {
namespace {

// A 36 x 137 x 83 mm box (a perceived mustard bottle) lying in the middle of a back-wall shelf,
// from the default base: stood up on its end at the left front, gripped from above across its
// 36 mm, the hand turns a quarter turn while it carries. The straight TCP line of that transfer
// loses IK near its end; the straight joint-space line between its two ends does not.
struct StandUp {
  WorldSpec spec;
  Pose placement;
  Grasp grasp;
};

StandUp stand_up_scene() {
  StandUp s;
  s.spec = middle_spec();
  s.spec.robot_base = Pose::Identity();
  s.spec.robot_base.translation() << -0.60, 0, -0.40;
  s.spec.shelf.type = "back";
  s.spec.shelf.walls = walls_of_type("back");
  s.spec.object.primitive = Primitive::cuboid(0.0356, 0.1367, 0.0827);
  s.spec.object_pose =
      placement_pose(s.spec.object.primitive, Placement{{-0.0275, -0.1405}, 0.0, "z-"});
  s.placement = placement_pose(s.spec.object.primitive, Placement{{-0.16, 0.13}, 0.0, "y+"});
  GraspOptions go;
  go.max_width = SkillOptions{}.max_grasp_width;
  for (const Grasp& g : antipodal_grasps(s.spec.object.primitive, go))
    if (g.label == "close +x, approach -z, offset 0.000") s.grasp = g;
  return s;
}

TEST(PickPlaceSkill, StandsABoxUpAlongAJointSpaceLineWhereTheHandLineFails) {
  const StandUp s = stand_up_scene();
  ASSERT_FALSE(s.grasp.label.empty());
  World world(s.spec);
  PickPlaceParameter p;
  p.grasp = s.grasp;
  p.placement = s.placement;
  PickPlaceOptions tcp_line_only;
  tcp_line_only.joint_space_transfer = false;
  const PickPlaceMotion refused =
      PickPlaceMotionPlanner(planning_scene(world), SkillOptions{}, tcp_line_only).plan(p);
  EXPECT_FALSE(refused.feasible);
  EXPECT_NE(refused.message.find("transfer"), std::string::npos) << refused.message;

  const PickPlaceOptions pp;
  const PickPlaceMotion plan =
      PickPlaceMotionPlanner(planning_scene(world), SkillOptions{}).plan(p);
  ASSERT_TRUE(plan.feasible) << plan.message;
  EXPECT_TRUE(plan.joint_space_transfer);
  for (size_t k = 1; k < plan.transfer.size(); ++k)
    EXPECT_LE((plan.transfer[k] - plan.transfer[k - 1]).head(panda::kArmDofs).cwiseAbs().maxCoeff(),
              pp.transfer_joint_step + 1e-9);

  // In Bullet: the box ends standing on its end where it was placed, carried by friction.
  PickPlaceReport report;
  const Outcome out = execute_pick_place(world, p, SkillOptions{}, pp, nullptr, &report);
  EXPECT_EQ(out.status, ExecutionStatus::kCompleted) << out.message;
  EXPECT_TRUE(out.faults.empty()) << out.message;
  EXPECT_TRUE(report.joint_space_transfer);
  EXPECT_TRUE(out.preconditions_satisfied);
  EXPECT_LT(out.add_to_subgoal, 0.01);
  EXPECT_LT(rotation_angle(out.reached_pose.linear().transpose() * s.placement.linear()),
            5.0 * M_PI / 180);
  EXPECT_NEAR(out.reached_pose.translation().z(), 0.1367 / 2, 0.003);  // on its end
}

}  // namespace
}  // namespace shelfplan
