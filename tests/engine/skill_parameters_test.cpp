// engine/skills: parameter generation on hand-checked scenes (issue 11, items 1-3 and 11).
#include "engine/skills/skill_parameter.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "engine/skills/parameter_file.h"
#include "engine/skills/subgoals.h"
#include "engine/task_problem.h"
#include "engine/task_world.h"
#include "geometry/collision.h"
#include "geometry/contact_grid.h"
#include "geometry/input_error.h"
#include "geometry/scene.h"
#include "sim/hfvc_approach.h"
#include "sim/pick_place_skill.h"
#include "sim/skill_parameters.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

Pose yawed(double x, double y, double z, double yaw_deg = 0) {
  return make_pose(
      {x, y, z},
      Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}

SkillContext context(const Primitive& p, const Pose& pose, const Shelf& shelf = {}) {
  SkillContext c;
  c.primitive = p;
  c.object_pose = pose;
  c.shelf = shelf;
  c.robot_base = robot_base_pose(RobotSettings{});
  return c;
}

std::set<std::string> subgoal_labels(const ParameterSet& s, SkillKind kind) {
  std::set<std::string> out;
  for (const SubgoalPose& g : s.subgoals)
    if (g.kind == kind) out.insert(g.label);
  return out;
}

int filtered(const ParameterSet& s, FilterReason r) {
  const auto it = s.filtered.find(r);
  return it == s.filtered.end() ? 0 : it->second;
}

int filtered_unit(const ParameterSet& s, const std::string& unit) {
  int n = 0;
  for (const auto& [r, k] : s.filtered) n += unit == unit_of(r) ? k : 0;
  return n;
}

// Every kept subgoal and placement rests on the floor inside the shelf's free space, touching
// the walls at most.
void expect_subgoals_free(const SkillContext& c, const ParameterSet& s) {
  for (const SubgoalPose& g : s.subgoals) {
    SCOPED_TRACE(g.label);
    const CollisionResult r = check_object_shelf(c.shelf, c.primitive, g.pose);
    EXPECT_FALSE(r.in_collision) << r.shape_b << " penetration " << r.penetration_depth;
    EXPECT_EQ(placement_violation(c.shelf, c.primitive, g.pose, 1e-6), "");
    const double rest = c.primitive.support(g.pose.linear().transpose() * Eigen::Vector3d::UnitZ());
    EXPECT_NEAR(g.pose.translation().z(), rest, 1e-9);
  }
}

void expect_counts_consistent(const ParameterSet& s) {
  EXPECT_EQ(s.count(SkillKind::kHfvc), s.hfvc_subgoals_kept * s.contacts_kept -
                                           filtered(s, FilterReason::kCarriedHandCollides) -
                                           filtered(s, FilterReason::kApproachInfeasible) -
                                           filtered(s, FilterReason::kSynthesisInfeasible));
  EXPECT_EQ(s.hfvc_subgoal_candidates, s.hfvc_subgoals_kept + filtered_unit(s, "subgoal"));
  EXPECT_EQ(s.contact_candidates, s.contacts_kept + filtered_unit(s, "contact"));
  EXPECT_EQ(s.grasp_candidates, s.grasps_kept + filtered_unit(s, "grasp"));
  EXPECT_EQ(s.placement_candidates, s.placements_kept + filtered_unit(s, "placement"));
  int by_type = 0;
  for (const auto& [t, n] : s.by_type) by_type += n;
  EXPECT_EQ(by_type, static_cast<int>(s.parameters.size()));
  std::vector<int> per_subgoal(s.subgoals.size(), 0);
  for (const SkillParameter& p : s.parameters) {
    ASSERT_GE(p.subgoal_index, 0);
    ASSERT_LT(p.subgoal_index, static_cast<int>(s.subgoals.size()));
    EXPECT_TRUE(p.subgoal.isApprox(s.subgoals[static_cast<size_t>(p.subgoal_index)].pose, 0));
    EXPECT_EQ(p.kind, s.subgoals[static_cast<size_t>(p.subgoal_index)].kind);
    ++per_subgoal[static_cast<size_t>(p.subgoal_index)];
  }
  for (size_t i = 0; i < s.subgoals.size(); ++i)
    EXPECT_EQ(per_subgoal[i], s.subgoals[i].parameters);
}

// A 5 x 7 x 9 cm box in the middle of a shelf without a top wall, where grasps from above
// plan too (under the full shelf's top slab only 2 of its 48 grasps, tilted in from the front,
// do), so the tests that need many parameters of both skills use this one.
SkillContext open_middle_box() {
  Shelf open_top;
  open_top.walls = walls_of_type("no_top");
  return context(Primitive::cuboid(0.05, 0.07, 0.09), yawed(-0.05, 0.0, 0.045), open_top);
}

// A 5 x 10 x 8 cm box with its back face on the back wall, in the middle of the width.
SkillContext box_at_back_wall() {
  const Shelf shelf;
  return context(Primitive::cuboid(0.05, 0.10, 0.08), yawed(shelf.depth() / 2 - 0.025, 0, 0.04));
}

TEST(SkillParameters, BoxAgainstTheBackWallHasNoSubgoalIntoTheWall) {
  const SkillContext c = box_at_back_wall();
  ParameterOptions o;
  o.skills = SkillSelection::kHfvc;
  const ParameterSet s = generate_parameters(c, o);
  ASSERT_EQ(s.status, ParameterStatus::kOk) << s.message;
  EXPECT_EQ(s.hfvc_subgoal_candidates, 16);
  // Into the wall: the three +x translations, the +-y slides turned by 30 deg (their corners
  // swing 2 cm into the wall) and the topple backwards.
  EXPECT_EQ(subgoal_labels(s, SkillKind::kHfvc),
            (std::set<std::string>{"-x", "-x/rot-30", "-x/rot+30", "+y", "-y", "topple-x",
                                   "topple+y", "topple-y"}));
  EXPECT_EQ(filtered(s, FilterReason::kSubgoalIntersectsShelf), 8);
  for (const SubgoalPose& g : s.subgoals) {
    Eigen::Vector3d lo, hi;
    world_bounds(c.primitive, g.pose, &lo, &hi);
    EXPECT_LE(hi.x(), c.shelf.depth() / 2 + 1e-9) << g.label;
  }
  expect_subgoals_free(c, s);
  // The face on the wall and the face on the floor cannot be touched.
  const std::vector<SurfacePoint> grid = contact_grid(c.primitive);
  for (const CheckedContact& k : s.contacts) {
    const std::string& face = grid[static_cast<size_t>(k.index)].face;
    if (face == "x+" || face == "z-") {
      EXPECT_FALSE(k.kept) << face;
      EXPECT_EQ(k.reason, FilterReason::kPrecontactCollides) << face;
    }
  }
  for (const SkillParameter& p : s.parameters) {
    EXPECT_LT(p.normal_world.x(), 0.5) << p.label;   // nothing pushes from behind
    EXPECT_GT(p.normal_world.z(), -0.5) << p.label;  // nor from below
  }
  expect_counts_consistent(s);
}

TEST(SkillParameters, TopContactOnAOneCentimetreBoxIsReachable) {
  const SkillContext c = context(Primitive::cuboid(0.10, 0.10, 0.01), yawed(0, 0, 0.005));
  ParameterOptions o;
  o.skills = SkillSelection::kHfvc;
  o.hfvc.check_synthesis = false;  // reach only: whether the slide synthesises is not the point
  const ParameterSet s = generate_parameters(c, o);
  ASSERT_EQ(s.status, ParameterStatus::kOk) << s.message;
  const std::vector<SurfacePoint> grid = contact_grid(c.primitive);
  int top_kept = 0;
  for (const CheckedContact& k : s.contacts)
    top_kept += grid[static_cast<size_t>(k.index)].face == "z+" && k.kept;
  EXPECT_GE(top_kept, 1);
  bool top_slide = false;
  for (const SkillParameter& p : s.parameters) top_slide |= p.type == ParameterType::kTopSlide;
  EXPECT_TRUE(top_slide);
}

TEST(SkillParameters, CountsPerKindInTheOpenMiddle) {
  const SkillContext c = open_middle_box();
  const ParameterSet s = generate_parameters(c);
  ASSERT_EQ(s.status, ParameterStatus::kOk) << s.message;
  // Free all round: all 16 subgoals stay; the bottom face's 4 points cannot be reached.
  EXPECT_EQ(s.hfvc_subgoal_candidates, 16);
  EXPECT_EQ(s.hfvc_subgoals_kept, 16);
  EXPECT_EQ(s.contact_candidates, kCuboidGridPoints);
  EXPECT_LE(s.contacts_kept, kCuboidGridPoints - 4);
  EXPECT_GE(s.contacts_kept, 8);
  const ParameterOptions defaults;
  EXPECT_GT(s.count(SkillKind::kPickPlace), 0);
  EXPECT_LE(s.count(SkillKind::kPickPlace),
            defaults.pick_place.grasps_per_placement * s.placements_kept);
  EXPECT_GE(s.count(SkillKind::kPickPlace), s.placements_kept);
  // Grid 3 x 5 positions x (3 planar rotations + 4 topples).
  EXPECT_EQ(s.placement_candidates, 3 * 5 * 7);
  expect_counts_consistent(s);
  expect_subgoals_free(c, s);
  for (const SkillParameter& p : s.parameters) {
    if (p.kind != SkillKind::kPickPlace) continue;
    ASSERT_TRUE(p.pick_place.grasp.has_value());
    EXPECT_EQ(p.type, ParameterType::kPickPlace);
    EXPECT_TRUE(p.pick_place.placement.isApprox(p.subgoal, 0));
  }
}

TEST(SkillParameters, UprightCylinderToppleAboutTheWallAxes) {
  const Primitive can = Primitive::cylinder(0.033, 0.10);
  const Pose upright = yawed(0, 0, 0.05, 17);
  const std::vector<PoseCandidate> t = toppled_poses(can, upright);
  ASSERT_EQ(t.size(), 4u);
  std::set<std::string> labels;
  for (const PoseCandidate& c : t) {
    labels.insert(c.label);
    EXPECT_TRUE(c.changes_stable_pose);
    // Lying: axis horizontal and along a shelf axis (x for toppling along x, ...).
    const Eigen::Vector3d axis = c.pose.linear().col(2);
    EXPECT_NEAR(axis.z(), 0, 1e-9);
    EXPECT_NEAR(std::max(std::abs(axis.x()), std::abs(axis.y())), 1, 1e-9);
    EXPECT_NEAR(c.pose.translation().z(), 0.033, 1e-9);
    // Over the rim: the centroid moves by radius + half height.
    EXPECT_NEAR((c.pose.translation() - upright.translation()).head<2>().norm(), 0.033 + 0.05,
                1e-9);
  }
  EXPECT_EQ(labels, (std::set<std::string>{"topple+x", "topple-x", "topple+y", "topple-y"}));
  // Through the generator: 4 slides + 4 topples; the 8 turned slides are the same shape.
  const ParameterSet s = generate_parameters(context(can, upright), {});
  EXPECT_EQ(s.hfvc_subgoal_candidates, 16);
  EXPECT_EQ(filtered(s, FilterReason::kSubgoalSymmetricDuplicate), 8);
  EXPECT_EQ(s.hfvc_subgoals_kept, 8);
  EXPECT_EQ(s.contact_candidates, kCylinderGridPoints);
}

TEST(SkillParameters, LyingCylinderStandsUpOnEitherCap) {
  const Primitive can = Primitive::cylinder(0.033, 0.10);
  Placement lying;
  lying.stable_pose = "side";
  lying.yaw = 30 * M_PI / 180;
  const Pose pose = placement_pose(can, lying);
  const std::vector<PoseCandidate> t = toppled_poses(can, pose);
  ASSERT_EQ(t.size(), 2u);
  const Eigen::Vector3d axis = pose.linear().col(2);
  for (const PoseCandidate& c : t) {
    EXPECT_NEAR(std::abs(c.pose.linear().col(2).z()), 1, 1e-9);  // upright
    EXPECT_NEAR(c.pose.translation().z(), 0.05, 1e-9);
    const Eigen::Vector3d move = c.pose.translation() - pose.translation();
    EXPECT_NEAR(std::abs(move.dot(axis)), 0.05 + 0.033, 1e-9);  // along its own axis
    EXPECT_NEAR(move.head<2>().norm(), 0.05 + 0.033, 1e-9);
  }
  const ParameterSet s = generate_parameters(context(can, pose), {});
  EXPECT_EQ(s.hfvc_subgoal_candidates, 14);  // 12 + 2, no duplicates: turning a lying can moves it
  EXPECT_EQ(filtered(s, FilterReason::kSubgoalSymmetricDuplicate), 0);
}

TEST(SkillParameters, KeptSubgoalsAreCollisionFreeInCornersAndOnOpenShelves) {
  Shelf corner;  // full shelf, box in the back-left corner, turned 20 deg and 2 mm off the walls
  const Primitive box = Primitive::cuboid(0.06, 0.158, 0.21);
  Placement p;
  p.yaw = 20 * M_PI / 180;
  Eigen::Vector3d lo, hi;
  world_bounds(box, placement_pose(box, p), &lo, &hi);
  p.position = {corner.depth() / 2 - hi.x() - 0.002, corner.width() / 2 - hi.y() - 0.002};
  Shelf open;
  open.type = "floor";
  open.walls = ShelfWalls{false, false, false, false};
  const Primitive can = Primitive::cylinder(0.051, 0.139);
  for (const SkillContext& c :
       {context(box, placement_pose(box, p), corner), context(can, yawed(0.1, -0.24, 0.0695), open),
        context(box, yawed(-0.17, 0.0, 0.105), corner)}) {
    const ParameterSet s = generate_parameters(c, {});
    ASSERT_NE(s.status, ParameterStatus::kBadContext) << s.message;
    expect_subgoals_free(c, s);
    expect_counts_consistent(s);
  }
}

TEST(SkillParameters, SubgoalsSlightlyInsideAWallAreMovedOut) {
  // Perception put the box 3 mm into the left wall: sliding along the wall is still offered.
  const Shelf shelf;
  const Primitive box = Primitive::cuboid(0.08, 0.04, 0.10);
  const SkillContext c = context(box, yawed(0.0, shelf.width() / 2 - 0.02 + 0.003, 0.05), shelf);
  ParameterOptions o;
  o.skills = SkillSelection::kHfvc;
  const ParameterSet s = generate_parameters(c, o);
  const std::set<std::string> labels = subgoal_labels(s, SkillKind::kHfvc);
  EXPECT_TRUE(labels.count("+x"));
  EXPECT_TRUE(labels.count("-x"));
  EXPECT_FALSE(labels.count("+y"));
  expect_subgoals_free(c, s);
}

TEST(SkillParameterTypes, HandBuiltCases) {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(contact_side(Z), ContactSide::kTop);
  EXPECT_EQ(contact_side(-X), ContactSide::kFront);  // faces the opening
  EXPECT_EQ(contact_side(X), ContactSide::kSide);    // faces the back wall
  EXPECT_EQ(contact_side(Y), ContactSide::kSide);
  EXPECT_EQ(contact_side(Eigen::Vector3d(-1, 0, 1.2)), ContactSide::kTop);
  EXPECT_EQ(contact_side(Eigen::Vector3d(-1, 0.9, 0)), ContactSide::kFront);
  const Pose start = yawed(0, 0, 0.04);
  const Pose forward = yawed(0.05, 0, 0.04), sideways = yawed(0, -0.05, 0.04);
  EXPECT_EQ(motion_kind(start, forward, Z), MotionKind::kSlide);  // drag from the top
  EXPECT_EQ(motion_kind(start, forward, -X), MotionKind::kPush);  // push from the front
  EXPECT_EQ(motion_kind(start, forward, Y), MotionKind::kSlide);  // side contact, along it
  EXPECT_EQ(motion_kind(start, sideways, Y), MotionKind::kPush);  // side contact, across it
  EXPECT_EQ(motion_kind(start, yawed(0.05, 0, 0.04, 30), -X), MotionKind::kPivot);
  const Primitive box = Primitive::cuboid(0.05, 0.10, 0.08);
  for (const PoseCandidate& t : toppled_poses(box, start))
    EXPECT_EQ(motion_kind(start, t.pose, -X), MotionKind::kTopple) << t.label;
  EXPECT_EQ(hfvc_type(ContactSide::kTop, MotionKind::kSlide), ParameterType::kTopSlide);
  EXPECT_EQ(hfvc_type(ContactSide::kSide, MotionKind::kTopple), ParameterType::kSideTopple);
  for (const ParameterType t : all_parameter_types())
    EXPECT_EQ(parameter_type_from_string(to_string(t)), t);
  // And through the generator: a front face point with a +x subgoal is a front push (types
  // only: the synthesis check is off so that every pair is there).
  ParameterOptions unchecked;
  unchecked.hfvc.check_synthesis = false;
  const ParameterSet s = generate_parameters(context(box, yawed(-0.05, 0, 0.04)), unchecked);
  const std::vector<SurfacePoint> grid = contact_grid(box);
  int checked = 0;
  for (const SkillParameter& p : s.parameters) {
    if (p.kind != SkillKind::kHfvc) continue;
    const std::string& face = grid[static_cast<size_t>(p.contact_index)].face;
    const std::string& sg = s.subgoals[static_cast<size_t>(p.subgoal_index)].label;
    if (face == "x-" && sg == "+x") {
      EXPECT_EQ(p.type, ParameterType::kFrontPush);
      ++checked;
    }
    if (face == "z+" && sg == "-y") {
      EXPECT_EQ(p.type, ParameterType::kTopSlide);
      ++checked;
    }
    if (face == "y+" && sg == "topple+x") {
      EXPECT_EQ(p.type, ParameterType::kSideTopple);
    }
    if (face == "z+" && sg == "+x/rot+30") {
      EXPECT_EQ(p.type, ParameterType::kTopPivot);
    }
  }
  EXPECT_GE(checked, 2);
}

// Toppling a box towards the opening while pushing its front face would carry the hand under
// the object, into the floor: such pairs are dropped, while the same contact's slides stay.
// The hand followed over the whole topple (topple_follow_fraction 1) meets the floor; with the
// default half it does not, and the synthesis check drops the pairs instead (a push cannot
// topple a box towards the hand).
TEST(SkillParameters, CarriedHandMustStayOutOfTheShelf) {
  const Primitive box = Primitive::cuboid(0.04, 0.09, 0.14);
  const SkillContext c = context(box, yawed(0.0, 0.05, 0.07));
  ParameterOptions o;
  o.skills = SkillSelection::kHfvc;
  o.hfvc.check_synthesis = false;  // the carried-hand filter alone
  o.hfvc.skill.topple_follow_fraction = 1;
  const ParameterSet s = generate_parameters(c, o);
  const std::vector<SurfacePoint> grid = contact_grid(box);
  int front_slides = 0;
  for (const SkillParameter& p : s.parameters) {
    const std::string& face = grid[static_cast<size_t>(p.contact_index)].face;
    const std::string& sg = s.subgoals[static_cast<size_t>(p.subgoal_index)].label;
    EXPECT_FALSE(face == "x-" && sg == "topple-x") << p.label;
    front_slides += face == "x-" && (sg == "+y" || sg == "-y");
  }
  EXPECT_GT(front_slides, 0);
  EXPECT_GT(filtered(s, FilterReason::kCarriedHandCollides), 0);
  ParameterOptions defaults;
  defaults.skills = SkillSelection::kHfvc;
  const ParameterSet d = generate_parameters(c, defaults);
  EXPECT_GT(d.parameters.size(), 0u);
  for (const SkillParameter& p : d.parameters) {
    const std::string& face = grid[static_cast<size_t>(p.contact_index)].face;
    EXPECT_FALSE(face == "x-" &&
                 d.subgoals[static_cast<size_t>(p.subgoal_index)].label == "topple-x")
        << p.label;
  }
  o.reach.max_carried_poses = 0;  // off: every pair of kept subgoal and contact
  const ParameterSet all = generate_parameters(c, o);
  EXPECT_EQ(all.count(SkillKind::kHfvc), all.hfvc_subgoals_kept * all.contacts_kept);
  EXPECT_EQ(all.count(SkillKind::kHfvc),
            s.count(SkillKind::kHfvc) + filtered(s, FilterReason::kCarriedHandCollides));
}

TEST(SkillParameters, ExtraSubgoalsAndPlacementsGoThroughTheSameFilters) {
  const SkillContext c = open_middle_box();
  ParameterOptions o;
  const Pose goal = yawed(0.0, 0.05, 0.045, 20);
  const Pose in_wall = yawed(0.0, c.shelf.width() / 2, 0.045);  // half inside the left wall
  o.hfvc.extra_subgoals = {goal, in_wall};
  o.pick_place.extra_placements = {goal};
  const ParameterSet s = generate_parameters(c, o);
  EXPECT_EQ(s.hfvc_subgoal_candidates, 18);
  const std::set<std::string> labels = subgoal_labels(s, SkillKind::kHfvc);
  EXPECT_TRUE(labels.count("extra0"));
  EXPECT_FALSE(labels.count("extra1"));  // 3.5 cm inside the wall: more than wall_snap
  int to_goal = 0, placed_at_goal = 0;
  for (const SkillParameter& p : s.parameters) {
    if (!p.subgoal.translation().isApprox(goal.translation(), 1e-9)) continue;
    to_goal += p.kind == SkillKind::kHfvc;
    placed_at_goal += p.kind == SkillKind::kPickPlace;
    EXPECT_TRUE(p.subgoal.linear().isApprox(goal.linear(), 1e-12));
  }
  EXPECT_GT(to_goal, 0);
  EXPECT_GT(placed_at_goal, 0);
  expect_counts_consistent(s);
}

// The skill carries the object at least carried_object_margin off the walls and lifts it
// lift_height above its placement: a goal touching a wall becomes a placement that far off it
// (within the goal tolerance), and no placement is kept where the lifted object reaches the top.
TEST(SkillParameters, PlacementsKeepTheCarriedObjectOffTheWallsAndTheTop) {
  const SkillContext c = open_middle_box();
  const PickPlaceGenerationOptions defaults;
  const double touching_left = c.shelf.width() / 2 - 0.035 - 0.001;  // 1 mm from the wall
  ParameterOptions o;
  o.skills = SkillSelection::kPickPlace;
  o.pick_place.extra_placements = {yawed(0.0, touching_left, 0.045)};
  const ParameterSet s = generate_parameters(c, o);
  expect_counts_consistent(s);
  bool goal_kept = false;
  for (const SubgoalPose& g : s.subgoals) {
    Eigen::Vector3d lo, hi;
    world_bounds(c.primitive, g.pose, &lo, &hi);
    EXPECT_GE(lo.y(), -c.shelf.width() / 2 + defaults.carried_object_margin - 1e-9) << g.label;
    EXPECT_LE(hi.y(), c.shelf.width() / 2 - defaults.carried_object_margin + 1e-9) << g.label;
    EXPECT_LE(hi.x(), c.shelf.depth() / 2 - defaults.carried_object_margin + 1e-9) << g.label;
    if (g.label != "extra0") continue;
    goal_kept = true;
    EXPECT_NEAR(g.pose.translation().y(),
                touching_left + 0.001 - defaults.carried_object_margin - defaults.wall_gap, 1e-9);
    EXPECT_LT(std::abs(g.pose.translation().y() - touching_left), 0.015);  // goal tolerance
  }
  EXPECT_TRUE(goal_kept);

  // Under the full shelf's 35 cm top: a 31 cm tall box lifted by 4 cm (+ 5 mm clearance) would
  // come within the margin of the top everywhere; a 25 cm one would not (standing placements
  // only: lying down it would fit).
  o.pick_place.extra_placements.clear();
  o.pick_place.neighbouring_stable_poses = false;
  for (const double height : {0.31, 0.25}) {
    const SkillContext tall =
        context(Primitive::cuboid(0.05, 0.07, height), yawed(0.0, 0.0, height / 2));
    const ParameterSet t = generate_parameters(tall, o);
    const int collides = filtered(t, FilterReason::kPlacementCollides);
    if (height > 0.3)
      EXPECT_EQ(collides, t.placement_candidates) << height;
    else
      EXPECT_LT(collides, t.placement_candidates / 2) << height;
  }
}

// With the skill's own approach planner as the last filter, every kept HFVC parameter is one
// execute_hfvc can approach, and the set is the fast filter's minus what the planner rejects.
TEST(SkillParameters, ExactApproachFilterKeepsOnlyPlannableParameters) {
  const SkillContext c = box_at_back_wall();
  ParameterOptions o;
  o.skills = SkillSelection::kHfvc;
  o.hfvc.planar_rotations = {0.0};  // fewer subgoals: each exact plan costs IK along its lines
  const ParameterSet fast = generate_parameters(c, o);
  o.reach.exact_hfvc_approach = true;
  const ParameterSet exact = generate_parameters(c, o);
  EXPECT_EQ(exact.count(SkillKind::kHfvc) + filtered(exact, FilterReason::kApproachInfeasible),
            fast.count(SkillKind::kHfvc));
  expect_counts_consistent(exact);
  ObjectSpec object;
  object.primitive = c.primitive;
  const HfvcApproachPlanner planner(planning_scene(c.robot_base, c.shelf, object, c.object_pose),
                                    SkillOptions{});
  for (size_t i = 0; i < exact.parameters.size(); i += 7)
    EXPECT_TRUE(planner.plan(exact.parameters[i].hfvc).feasible) << exact.parameters[i].label;
}

// With the skill's own gripper checks (stages 1-2 of sim/hfvc_approach.h) every kept HFVC
// parameter has a hand pose the skill's approach planner clears before IK; with the cheaper
// checks alone some kept ones have none (the skill would refuse them: "no collision-free
// pre-contact pose"), next to walls and the floor.
TEST(SkillParameters, SkillGripperCheckKeepsOnlyParametersTheSkillsHandClears) {
  Shelf open_top;
  open_top.walls = walls_of_type("no_top");
  const Shelf full;
  int refused_without = 0, kept = 0;
  for (const SkillContext& c :
       {box_at_back_wall(),
        context(Primitive::cuboid(0.05, 0.07, 0.09), yawed(0.1, 0.025 - full.width() / 2, 0.045)),
        context(Primitive::cuboid(0.05, 0.07, 0.09), yawed(-0.05, 0.0, 0.045), open_top)}) {
    ParameterOptions o;
    o.skills = SkillSelection::kHfvc;
    o.hfvc.planar_rotations = {0.0};  // fewer subgoals: each approach plan costs IK
    o.reach.skill_gripper_check = false;
    const ParameterSet loose = generate_parameters(c, o);
    o.reach.skill_gripper_check = true;
    const ParameterSet exact = generate_parameters(c, o);
    expect_counts_consistent(exact);
    ObjectSpec object;
    object.primitive = c.primitive;
    const HfvcApproachPlanner planner(planning_scene(c.robot_base, c.shelf, object, c.object_pose),
                                      SkillOptions{});
    for (size_t i = 0; i < exact.parameters.size(); i += 5) {
      const HfvcApproach a = planner.plan(exact.parameters[i].hfvc);
      EXPECT_GT(a.candidates_ik, 0) << exact.parameters[i].label << ": " << a.message;
      ++kept;
    }
    for (const SkillParameter& p : loose.parameters) {  // stages 1-2 only: no IK
      const HfvcParameter& h = p.hfvc;
      refused_without += !planner.gripper_clear_when_carried(
          h.contact_point, h.contact_normal,
          planner.gripper_clear_at_contact(h.contact_point, h.contact_normal), h.subgoal);
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(refused_without, 0);
}

// With the pick-and-place skill's own planner checking every grasp's entry, descent and lift,
// each kept parameter's grasp is one execute_pick_place can pick with, and the set is the
// cheap filter's minus exactly the grasps the planner rejects. Deep in the shelf and in a
// corner the straight entry of some grasps is blocked, so the filter does remove some.
TEST(SkillParameters, PickMotionFilterKeepsOnlyGraspsTheSkillCanPick) {
  const Shelf shelf;
  int dropped = 0;
  for (const SkillContext& c :
       {context(Primitive::cuboid(0.06, 0.09, 0.12), yawed(0.0, 0.0, 0.06, 20)),
        context(Primitive::cuboid(0.05, 0.05, 0.10),
                yawed(shelf.depth() / 2 - 0.06, shelf.width() / 2 - 0.06, 0.05, 45)),
        context(Primitive::cylinder(0.035, 0.10), yawed(0.12, -0.2, 0.05))}) {
    ParameterOptions o;
    o.skills = SkillSelection::kPickPlace;
    o.reach.exact_pick_motion = false;
    o.reach.exact_place_motion = false;  // the next test's
    // Uncapped: with the cap, a grasp the exact filter drops makes room at a placement for one
    // ranked below the cap, which the fast set then lacks (the can's tilted grasps do that).
    o.pick_place.grasps_per_placement = 1000;
    const ParameterSet fast = generate_parameters(c, o);
    o.reach.exact_pick_motion = true;
    const ParameterSet exact = generate_parameters(c, o);
    expect_counts_consistent(exact);
    const int rejected = filtered(exact, FilterReason::kGraspMotionInfeasible);
    EXPECT_EQ(exact.grasps_kept + rejected, fast.grasps_kept);
    dropped += rejected;
    ObjectSpec object;
    object.primitive = c.primitive;
    const PickPlaceMotionPlanner planner(
        planning_scene(c.robot_base, c.shelf, object, c.object_pose), SkillOptions{});
    std::set<int> checked;
    for (const SkillParameter& p : exact.parameters) {
      ASSERT_TRUE(p.pick_place.grasp.has_value());
      if (!checked.insert(p.grasp_index).second) continue;
      const PickPlaceMotion m = planner.plan_pick(*p.pick_place.grasp);
      EXPECT_TRUE(m.feasible) << p.label << ": " << m.message;
    }
    std::set<std::string> fast_labels;
    for (const SkillParameter& p : fast.parameters) fast_labels.insert(p.label);
    for (const SkillParameter& p : exact.parameters)
      EXPECT_TRUE(fast_labels.count(p.label)) << p.label;
  }
  EXPECT_GT(dropped, 0);
}

// A can standing against a side wall (suite task_040: 74 mm master chef can, 1 mm from the left
// wall of an open-topped corner shelf): straight-down grasps put link 7 into the wall above it,
// side grasps the hand; grasps tilted 30 or 45 deg away from the wall
// (GraspOptions::cylinder_tilts) fit, and the skill picks and places it along the wall with one.
TEST(SkillParameters, ACanAgainstAWallIsGraspedTiltedAwayFromIt) {
  Shelf shelf;
  shelf.type = "corner_left";
  shelf.walls = walls_of_type("corner_left");
  const Primitive can = Primitive::cylinder(0.037, 0.089);
  const double y = shelf.width() / 2 - 0.037 - 0.001;
  const SkillContext c = context(can, yawed(0.094, y, 0.0445), shelf);
  ParameterOptions o;
  o.skills = SkillSelection::kPickPlace;
  o.pick_place.extra_placements = {yawed(-0.015, y, 0.0445)};  // 11 cm along the wall
  ParameterOptions untilted = o;
  untilted.pick_place.grasps.cylinder_tilts = {};
  EXPECT_EQ(generate_parameters(c, untilted).count(SkillKind::kPickPlace), 0);
  const ParameterSet set = generate_parameters(c, o);
  ASSERT_GT(set.grasps_kept, 0);
  const SkillParameter* along = nullptr;
  for (const SkillParameter& p : set.parameters) {
    ASSERT_TRUE(p.pick_place.grasp.has_value());
    const Eigen::Vector3d a = c.object_pose.linear() * p.pick_place.grasp->approach;
    const double tilt = std::acos(-a.z());  // from straight down: one of cylinder_tilts
    EXPECT_TRUE(std::abs(tilt - M_PI / 6) < 1e-6 || std::abs(tilt - M_PI / 4) < 1e-6) << p.label;
    EXPECT_GT(a.y(), 0.3) << p.label;  // towards the wall: the wrist is away from it
    if (p.label.find(" extra0 ") != std::string::npos) along = &p;
  }
  ASSERT_NE(along, nullptr) << "the placement along the wall has no grasp";

  TaskProblem task;
  task.shelf = shelf;
  task.object.name = "cylinder";
  task.object.primitive = can;
  task.object.mass = 0.3;
  task.start = c.object_pose;
  World world(task_world_spec(task));
  PickPlaceOptions pp;
  pp.grasps.max_width = SkillOptions{}.max_grasp_width;
  const Outcome out = execute_pick_place(world, along->pick_place, SkillOptions{}, pp);
  EXPECT_TRUE(out.preconditions_satisfied) << out.message;
  EXPECT_LT(out.add_to_subgoal, 0.01);
}

// With the skill's planner also checking the rest of the motion per placement (transfer,
// lowering, retreat), every kept pick-and-place is one the skill plans as a whole with its
// grasp; without that check some kept ones are refused by the skill (placements onto another
// face and next to walls), and those placements are counted as placement_motion_infeasible.
TEST(SkillParameters, PlaceMotionFilterKeepsOnlyParametersTheSkillPlansWhole) {
  Shelf shelf;  // open at the top: the full shelf's top wall leaves these objects no grasp
  shelf.walls = walls_of_type("no_top");
  int refused_without = 0, dropped = 0, kept = 0;
  for (const SkillContext& c :
       {context(Primitive::cuboid(0.06, 0.09, 0.12), yawed(0.0, 0.0, 0.06, 20), shelf),
        context(Primitive::cuboid(0.05, 0.05, 0.10),
                yawed(shelf.depth() / 2 - 0.06, shelf.width() / 2 - 0.06, 0.05, 45), shelf),
        context(Primitive::cuboid(0.05, 0.07, 0.09), yawed(0.1, 0.04 - shelf.width() / 2, 0.045),
                shelf)}) {
    ParameterOptions o;
    o.skills = SkillSelection::kPickPlace;
    o.reach.exact_place_motion = false;
    const ParameterSet loose = generate_parameters(c, o);
    o.reach.exact_place_motion = true;
    const ParameterSet exact = generate_parameters(c, o);
    ASSERT_EQ(exact.status, ParameterStatus::kOk) << exact.message;
    expect_counts_consistent(exact);
    EXPECT_EQ(exact.grasps_kept, loose.grasps_kept);  // the pick check is the same
    EXPECT_EQ(exact.placements_kept + filtered(exact, FilterReason::kPlacementMotionInfeasible),
              loose.placements_kept);
    dropped += filtered(exact, FilterReason::kPlacementMotionInfeasible);
    ObjectSpec object;
    object.primitive = c.primitive;
    const PickPlaceMotionPlanner planner(
        planning_scene(c.robot_base, c.shelf, object, c.object_pose), SkillOptions{});
    for (const SkillParameter& p : exact.parameters) {
      const PickPlaceMotion m = planner.plan(p.pick_place);
      EXPECT_TRUE(m.feasible) << p.label << ": " << m.message;
      ++kept;
    }
    for (const SkillParameter& p : loose.parameters)
      refused_without += !planner.plan(p.pick_place).feasible;
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(refused_without, 0);
  EXPECT_GT(dropped, 0);
}

// The synthesis check drops exactly the parameters whose skill would fail its first synthesis
// (the skill's own problem, sim/hfvc_skill_problem.h), and keeps the others unchanged.
TEST(SkillParameters, SynthesisCheckDropsExactlyWhatTheSkillCannotSynthesise) {
  for (const SkillContext& c :
       {box_at_back_wall(), context(Primitive::cuboid(0.05, 0.07, 0.09), yawed(-0.05, 0, 0.045))}) {
    ParameterOptions o;
    o.skills = SkillSelection::kHfvc;
    o.hfvc.check_synthesis = false;
    const ParameterSet all = generate_parameters(c, o);
    o.hfvc.check_synthesis = true;
    const ParameterSet checked = generate_parameters(c, o);
    ASSERT_EQ(checked.status, ParameterStatus::kOk) << checked.message;
    expect_counts_consistent(checked);
    std::vector<std::string> expect_kept;
    int failing = 0;
    for (const SkillParameter& p : all.parameters) {
      const HfvcCommand first = check_hfvc_synthesis(c, p.hfvc);
      if (first.ok()) {
        expect_kept.push_back(p.label);
      } else {
        ++failing;
      }
    }
    std::vector<std::string> kept;
    for (const SkillParameter& p : checked.parameters) kept.push_back(p.label);
    EXPECT_EQ(kept, expect_kept);
    EXPECT_EQ(filtered(checked, FilterReason::kSynthesisInfeasible), failing);
    // Both outcomes occur on these scenes, so the check is neither a no-op nor a wall.
    EXPECT_GT(failing, 0);
    EXPECT_FALSE(kept.empty());
  }
}

// A push into the back wall cannot be synthesised (the wall blocks the motion): dropped.
TEST(SkillParameters, SynthesisCheckRefusesAPushIntoTheWall) {
  const SkillContext c = box_at_back_wall();
  Eigen::Vector3d lo, hi;
  world_bounds(c.primitive, c.object_pose, &lo, &hi);
  HfvcParameter into;
  into.contact_point = c.object_pose.inverse() * Eigen::Vector3d(lo.x(), 0, 0.04);
  into.contact_normal = c.object_pose.linear().transpose() * -Eigen::Vector3d::UnitX();
  into.subgoal = c.object_pose;
  into.subgoal.translation().x() += 0.04;
  const HfvcCommand first = check_hfvc_synthesis(c, into);
  EXPECT_FALSE(first.ok()) << first.message;
}

void expect_same_parameters(const ParameterSet& a, const ParameterSet& b) {
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  for (size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_EQ(a.parameters[i].label, b.parameters[i].label);
    EXPECT_TRUE(a.parameters[i].subgoal.isApprox(b.parameters[i].subgoal, 0));
    EXPECT_EQ(a.parameters[i].q_start, b.parameters[i].q_start);
  }
  EXPECT_EQ(a.filtered, b.filtered);
  EXPECT_EQ(a.by_type, b.by_type);
}

TEST(SkillParameters, Deterministic) {
  const SkillContext c = box_at_back_wall();
  expect_same_parameters(generate_parameters(c, {}), generate_parameters(c, {}));
}

TEST(SkillParameters, MemoizedPlaceChecksChangeNothing) {
  // The same box 3 cm further along y, as a planner's slide subgoal: the orientation and so
  // the placements are the same, the pick and the HFVC checks are not.
  const SkillContext at = open_middle_box();
  SkillContext moved = at;
  moved.object_pose.translation().y() += 0.03;
  ParameterOptions fresh;
  fresh.skills = SkillSelection::kPickPlace;
  fresh.reach.memoize_place = false;
  ParameterOptions memo = fresh;
  memo.reach.memoize_place = true;
  const ParameterSet a0 = generate_parameters(at, fresh), a1 = generate_parameters(moved, fresh);
  const ParameterSet b0 = generate_parameters(at, memo);  // fills the memo
  const ParameterSet b1 = generate_parameters(moved, memo);
  ASSERT_GT(a1.count(SkillKind::kPickPlace), 0);
  expect_same_parameters(a0, b0);
  expect_same_parameters(a1, b1);
  EXPECT_LT(b1.ik_calls, a1.ik_calls);  // the second generation did reuse checks
  // The robot 15 cm further back asks the same place poses and reaches fewer of them: another
  // signature, nothing is reused (with the robot's base left out of it this fails).
  SkillContext far_robot = moved;
  far_robot.robot_base.translation().x() -= 0.15;
  const ParameterSet far_fresh = generate_parameters(far_robot, fresh);
  EXPECT_NE(far_fresh.placements_kept, a1.placements_kept);
  expect_same_parameters(far_fresh, generate_parameters(far_robot, memo));
}

TEST(SkillParameters, BadContextIsAStatus) {
  SkillContext c = box_at_back_wall();
  c.object_pose.translation().x() = 1.0;  // outside the shelf
  EXPECT_EQ(generate_parameters(c, {}).status, ParameterStatus::kBadContext);
  c = box_at_back_wall();
  c.primitive.size.x() = -0.01;
  EXPECT_EQ(generate_parameters(c, {}).status, ParameterStatus::kBadContext);
}

// The file `params --json` writes, read back as `execute` reads it, onto a simulated object
// whose frame is labelled differently (perception's x is the simulator's y) and 2 mm off.
TEST(SkillParameters, ParameterFileRoundTripRebasesOntoTheSimulatedFrame) {
  const SkillContext c = open_middle_box();
  const ParameterSet s = generate_parameters(c, {});
  ASSERT_GT(s.count(SkillKind::kHfvc), 0);
  ASSERT_GT(s.count(SkillKind::kPickPlace), 0);
  const std::string path =
      (std::filesystem::temp_directory_path() / "shelfplan_params_roundtrip.json").string();
  std::ofstream(path) << parameter_file_json(s, c, "t").dump(1);
  ASSERT_TRUE(is_generated_parameter_file(path));
  const Pose actual =
      make_pose(c.object_pose.translation() + Eigen::Vector3d(0.002, 0, 0),
                c.object_pose.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const std::vector<GeneratedParameter> read = load_generated_parameters(path, actual);
  ASSERT_EQ(read.size(), s.parameters.size());
  for (size_t i = 0; i < read.size(); ++i) {
    const SkillParameter& p = s.parameters[i];
    const GeneratedParameter& g = read[i];
    SCOPED_TRACE(p.label);
    EXPECT_EQ(g.label, p.label);
    EXPECT_EQ(g.type, to_string(p.type));
    EXPECT_EQ(g.subgoal_index, p.subgoal_index);
    const SkillParameter r = rebase_parameter(p, c.object_pose, actual);
    if (p.kind == SkillKind::kHfvc) {
      ASSERT_EQ(g.skill, "hfvc");
      EXPECT_TRUE((actual * g.hfvc.contact_point).isApprox(p.contact_world, 1e-9));
      EXPECT_TRUE((actual.linear() * g.hfvc.contact_normal).isApprox(p.normal_world, 1e-9));
      EXPECT_TRUE(g.hfvc.subgoal.isApprox(r.hfvc.subgoal, 1e-9));
      // The world rotation from the state to the subgoal is the planned one.
      EXPECT_TRUE((g.hfvc.subgoal.linear() * actual.linear().transpose())
                      .isApprox(p.subgoal.linear() * c.object_pose.linear().transpose(), 1e-9));
    } else {
      ASSERT_EQ(g.skill, "pick_place");
      ASSERT_TRUE(g.pick_place.grasp.has_value());
      EXPECT_TRUE((actual * g.pick_place.grasp->object_T_tcp)
                      .isApprox(c.object_pose * p.pick_place.grasp->object_T_tcp, 1e-9));
      EXPECT_TRUE(g.pick_place.placement.isApprox(r.pick_place.placement, 1e-9));
      EXPECT_NEAR(g.pick_place.grasp->width, p.pick_place.grasp->width, 1e-12);
    }
  }
  std::filesystem::remove(path);
}

TEST(SkillParameters, ParameterFileErrorsNameFileLineAndField) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "shelfplan_params_bad.json").string();
  const std::string pose = R"({"position": [0, 0, 0.04], "quaternion": [1, 0, 0, 0]})";
  const std::string head = R"({"format": "shelfplan-parameters", "version": 1,
 "perceived": {"pose": )" + pose +
                           R"(},
 "parameters": [
  {"index": 0, "skill": "hfvc", "type": "top_slide", "subgoal": )" +
                           pose;
  struct Case {
    std::string record, field;
  };
  for (const Case& k :
       {Case{R"(, "contact": {"point": [0, 0, 0.04], "normal": [0, 0, 0]}})",
             "parameters[0].contact.normal"},
        Case{R"(, "contact": {"point": [0, 0, 0.04]}})", "parameters[0].contact.normal"},
        Case{R"(, "contact": {"point": [0, 0, 0.04], "normal": [0, 0, 1], "x": 1}})",
             "parameters[0].contact.x"}}) {
    std::ofstream(path) << head << k.record << "]}\n";
    try {
      load_generated_parameters(path, Pose::Identity());
      ADD_FAILURE() << "accepted " << k.record;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path + ":"), std::string::npos) << m;
      EXPECT_NE(m.find(k.field), std::string::npos) << m;
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace shelfplan
