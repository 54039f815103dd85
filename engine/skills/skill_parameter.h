#pragma once
// Skill parameters from what the robot knows (the reference's appendix B.1, C, D.1-D.2): the
// perceived primitive and pose, the shelf, the robot. They are the planner's actions and the
// data generator's samples.
//
//  - HFVC: subgoals in the same stable pose (4 translations along the shelf's x and y, each as
//    long as the object's world bounding box along it, x planar rotations -30, 0, +30 deg) and in
//    the neighbouring stable poses (90 deg toppled over a bottom edge about the object's
//    horizontal principal axes; cylinders: upright -> the 2 axes aligned with the shelf walls,
//    lying -> the 1 axis across its own), at most 16, minus those that leave the shelf's free
//    space; x the contact points of geometry's contact_grid (24 / 46), minus those whose
//    pre-contact hand pose is unreachable or collides. Every kept subgoal x every kept contact.
//  - Pick-and-place: placements on a grid on the shelf floor (with planar rotations and the
//    neighbouring stable poses), each with the best few antipodal grasps (sim/grasp.h) whose
//    pick and place configurations are reachable and collision-free.
//
// Details, counts and measured times: docs/skills.md. Deterministic: the same context and
// options give the same parameters in the same order.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "engine/skills/parameter_type.h"
#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"
#include "sim/grasp.h"
#include "sim/hfvc_skill.h"
#include "sim/ik.h"
#include "sim/pick_place_skill.h"
#include "sim/robot_model.h"
#include "sim/skill_options.h"

namespace shelfplan {

// What the robot knows at a (perceived or hypothetical) state. Never the ground truth.
struct SkillContext {
  Primitive primitive;                  // perceived primitive (object frame: perception's)
  Pose object_pose = Pose::Identity();  // its perceived (or hypothetical) world pose
  Shelf shelf;                          // the task's shelf
  Pose robot_base = Pose::Identity();   // world pose of the robot's root link
  const RobotModel* robot = nullptr;    // null: the default Panda (sim/panda.h)
  // What the HFVC synthesis check needs besides geometry: known from the task (the catalogue
  // object's mass, the shelf's friction) and the robot (its pads). A mass <= 0 is estimated from
  // the perceived primitive's volume at kAssumedDensity.
  double object_mass = 0;                                   // kg
  double finger_friction = WorldOptions{}.finger_friction;  // the pads' coefficient
};
// kg/m^3: the YCB catalogue's objects span ~150 (foam brick) to ~1000 (soup can).
inline constexpr double kAssumedDensity = 600;

struct SkillParameter {
  SkillKind kind = SkillKind::kHfvc;
  // The executable parameter, in the frame of the context's primitive (the perceived object
  // frame): exactly one of these is meaningful, by `kind`. See rebase_parameter() to execute
  // it in a simulator whose object frame is another one.
  HfvcParameter hfvc;
  PickPlaceParameter pick_place;
  Pose subgoal = Pose::Identity();  // world pose the object is aimed at (subgoal / placement)
  // Parameters aiming at the same subgoal pose share this index (into ParameterSet::subgoals).
  int subgoal_index = -1;
  ParameterType type = ParameterType::kFrontPush;
  std::string label;  // e.g. "hfvc sg3 +x/rot+30 c7 x+" or "pp sg20 (0.05,-0.10) z-/yaw+0 g4"
  // HFVC: index into contact_grid(primitive), the contact in world at the context's pose.
  int contact_index = -1;
  Eigen::Vector3d contact_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_world = Eigen::Vector3d::Zero();
  // Pick-and-place: index into antipodal_grasps(primitive, PickPlaceGenerationOptions::grasps).
  int grasp_index = -1;
  // The collision-free IK solution found for the pre-contact (HFVC) or grasp (pick-and-place)
  // TCP pose, 9 joints: evidence of the feasibility check, a seed for execution.
  Eigen::VectorXd q_start;
};

// One subgoal / placement pose; parameters point at it by index.
struct SubgoalPose {
  SkillKind kind = SkillKind::kHfvc;
  Pose pose = Pose::Identity();
  std::string label;                 // "+x", "-y/rot+30", "topple+y", "(0.05,-0.10) x-/yaw+30"
  bool changes_stable_pose = false;  // toppled into a neighbouring stable pose
  int parameters = 0;                // how many parameters of the set aim at it
};

// Why candidates were dropped. Subgoal reasons count subgoals, contact reasons count contact
// points (each removes one parameter per kept subgoal), grasp reasons count grasps at the
// pick, placement reasons count placements, kCarriedHandCollides counts (subgoal, contact)
// pairs (docs/skills.md).
enum class FilterReason {
  kSubgoalIntersectsShelf,     // subgoal: deeper than wall_snap inside the floor or a wall
  kSubgoalOffFloor,            // subgoal: partly beyond a floor edge without a wall
  kSubgoalSymmetricDuplicate,  // subgoal: a planar rotation of an upright cylinder (no change)
  kPrecontactCollides,         // contact: every pre-contact hand pose hits the shelf/object
  kPrecontactUnreachable,      // contact: free hand poses exist, none reachable by the arm
  kCarriedHandCollides,        // parameter: the hand, carried with the object to the subgoal,
                               // would end inside the shelf (every free hand pose)
  kApproachInfeasible,         // parameter: the skill's own approach planner (sim/hfvc_approach.h)
                               // finds no approach (only with ReachOptions::exact_hfvc_approach)
  kSynthesisInfeasible,        // parameter: the skill's HFVC synthesis fails at the perceived
                               // start (sim/hfvc_skill_problem.h): no controller to execute
  kGraspFromBelowOrBehind,     // grasp: the hand would come from below or through the back
  kGraspCollides,              // grasp: the hand at the pre-grasp or grasp hits shelf/object
  kGraspUnreachable,           // grasp: no collision-free arm configuration at the grasp
  kGraspMotionInfeasible,      // grasp: the skill's own planner finds no entry, descent and lift
                               // (only with ReachOptions::exact_pick_motion)
  kPlacementCollides,          // placement: the object there intersects the shelf
  kPlacementOffFloor,          // placement: beyond a floor edge without a wall
  kPlacementNoGrasp,           // placement: no picked grasp is collision-free and reachable there
  kPlacementMotionInfeasible,  // placement: grasps reach it, but the skill's own planner finds no
                               // transfer, lowering and retreat for any of them (only with
                               // ReachOptions::exact_place_motion)
};
constexpr int kFilterReasonCount = 16;
const char* to_string(FilterReason reason);  // "subgoal_intersects_shelf", ...
const char* unit_of(FilterReason reason);    // "subgoal", "contact", "grasp", "placement"

enum class SkillSelection { kHfvc, kPickPlace, kAll };
const char* to_string(SkillSelection s);  // "hfvc", "pick-place", "all"

// How pre-contact / grasp hand poses are checked (engine/skills/reach_check.h).
struct ReachOptions {
  double collision_margin = 0.005;  // m, arm and hand to the shelf and object (as SkillOptions)
  double precontact_offset = 0.03;  // m off the contact point along its normal (SkillOptions)
  double max_approach_tilt = 60.0 * M_PI / 180;  // rad (SkillOptions::max_approach_tilt)
  double entry_clearance = 0.10;  // m in front of the opening where the straight entry starts
  double entry_step = 0.02;       // m between hand collision checks along the entry line
  // IK per hand pose: Ceres, few seeds (a reachable pose is found by the seed or the posture
  // almost always; unreachable ones cost every seed).
  int ik_seeds = 3;
  // Give up IK starts stuck away from the target (IkOptions::abandon_stalled_starts): a third
  // of the starts here never reach and otherwise crawl to Ceres' iteration limit, most of the
  // planner's time (docs/planning.md, plan time). Not the skills' own IK, which keeps every
  // start.
  bool abandon_stalled_ik_starts = true;
  // Hand poses (axis tilts x rolls) tried by IK per contact, roll 0 of every axis first
  // (reach_check.cpp, ik_order). 4 instead of 10 since 2026-12-21: docs/planning.md.
  int max_ik_poses = 4;
  // Remember place checks across generations with the same shelf, robot and options: the
  // planner asks the same placement and grasp at every expanded node that keeps the object's
  // orientation (61 % of place checks repeated in one stable-pose task, docs/planning.md). Exact.
  bool memoize_place = true;
  // The hand carried with the object to the subgoal must stay out of the shelf for at least one
  // of this many collision-free pre-contact hand poses (the IK-solved one first); 0 = no check.
  int max_carried_poses = 8;
  // Check the gripper as the HFVC skill does before any IK (sim/hfvc_approach.h, stages 1-2:
  // the skill's hand poses, the fingertip's touching point on the contact, its 5 mm margin at
  // the pre-contact pose and 8 mm palm margin along 4 samples of the carried motion) instead of
  // the cheaper checks above, which put the TCP on the contact point, check penetration only
  // and the carried hand at the subgoal only. Without it the skill refused 2.3 HFVC actions
  // per task of no-pc with "no collision-free pre-contact pose" (docs/planning.md, 2026-12-23).
  // A contact keeps its first max_carried_poses clear candidates; a parameter needs one of them
  // clear when carried. Off by default: on the 100-task suite it cut no-pc's HFVC refusals from
  // 226 to 148 but solved 25 instead of 28 tasks (ours 23 instead of 24): the check judges the
  // perceived pose, the skill the true one a few mm away, and some contacts it drops near walls
  // worked (docs/planning.md, 2026-12-23).
  bool skill_gripper_check = false;
  // Also run the HFVC skill's own approach planner (sim/hfvc_approach.h: the fingertip's
  // touching point on the contact, roll and IK branch for the whole carried motion, entry line)
  // on every parameter that passed, and drop those it rejects. Exact (what execute_hfvc will
  // find) but it costs IK along every line per parameter: off by default.
  bool exact_hfvc_approach = false;
  // Plan every reachable grasp's entry through the opening, descent and lift with the
  // pick-and-place skill's own planner (sim/pick_place_skill.h, plan_pick) and drop the grasps
  // it rejects. Without it most pick-and-place actions the planner chose ended no_approach
  // ("pre-grasp: straight entry blocked or discontinuous": the grasp pose alone is reachable,
  // the 1 cm line into the shelf is not). Once per grasp and state, not per placement.
  bool exact_pick_motion = true;
  // And, for each placement, plan the rest of the motion (transfer above the shelf, lowering,
  // retreat; plan_place) for the ranked grasps until grasps_per_placement pass. Without it the
  // skill refused about one chosen pick-and-place per task at the transfer or the lowering
  // (110 of 10 actions x 100 suite tasks, 2026-12-23): the grasp is reachable at both ends,
  // the straight Cartesian line between them is not. Only with exact_pick_motion.
  bool exact_place_motion = true;
  // Before IK, poses that put joint 7 farther from joint 2 than the sum of the link offsets
  // between them (computed from the model) are unreachable without asking IK.
};

struct HfvcGenerationOptions {
  std::vector<double> planar_rotations{-M_PI / 6, 0.0, M_PI / 6};  // rad, about world z
  bool neighbouring_stable_poses = true;
  // Perception leaves a box that touches a wall a few mm off or inside it: a subgoal inside a
  // wall or the floor by at most this is moved out onto its surface instead of being dropped.
  double wall_snap = 0.005;  // m
  // Planar rotations of an upright cylinder change nothing the robot can see: dropped.
  bool drop_symmetric_duplicates = true;
  // Extra subgoals (world poses) the caller wants, e.g. the task goal when it is one step away:
  // fitted into the shelf and combined with the kept contacts like the generated ones, labelled
  // "extra0", "extra1", ...
  std::vector<Pose> extra_subgoals;
  // Drop a parameter whose HFVC command cannot be synthesised at the perceived start pose (the
  // same problem the skill solves first, sim/hfvc_skill_problem.h, with `skill`'s options and the
  // context's mass and frictions). Such a parameter ends synthesis_failed before anything moves:
  // it is no action, and in the training data it drowned the informative labels (85 % of the
  // HFVC executions of the first training shards).
  bool check_synthesis = true;
  SkillOptions skill;
};

struct PickPlaceGenerationOptions {
  // Placement grid over the floor: grid_x positions in depth x grid_y across, spread over the
  // floor inset by grid_inset; a placement that overlaps a wall is moved off it (or dropped).
  int grid_x = 3, grid_y = 5;
  double grid_inset = 0.04;      // m
  double wall_gap = 0.002;       // m beyond carried_object_margin when moved off a wall
  double placement_snap = 0.10;  // m: grid placements are moved off walls by up to this
  std::vector<double> planar_rotations{-M_PI / 6, 0.0, M_PI / 6};  // rad, about the current yaw
  bool neighbouring_stable_poses = true;
  int grasps_per_placement = 2;  // the best-ranked feasible grasps kept per placement
  // Extra placements (world poses resting on the floor) the caller wants, e.g. the task goal.
  std::vector<Pose> extra_placements;
  double pregrasp_clearance = 0.015;  // m, as PickPlaceOptions
  double place_clearance = 0.005;     // m, as SkillOptions
  // The skill carries the object at least this far from the walls and lifts it this high above
  // the placement before lowering it: placements (the goal among them) are moved that far off
  // the walls, and dropped where the lifted object would touch the top.
  double carried_object_margin = 0.005;  // m, as PickPlaceOptions
  double lift_height = 0.04;             // m, as SkillOptions
  GraspOptions grasps;                   // max_width: the hand's (SkillOptions::max_grasp_width)
};

struct ParameterOptions {
  SkillSelection skills = SkillSelection::kAll;
  HfvcGenerationOptions hfvc;
  PickPlaceGenerationOptions pick_place;
  ReachOptions reach;
  TypeOptions types;
  IkOptions ik;  // seeds and random_seed are overridden by reach.ik_seeds and a fixed seed
};

enum class ParameterStatus { kOk, kNoParameters, kBadContext };
const char* to_string(ParameterStatus s);  // "ok", "no_parameters", "bad_context"

// A candidate that was checked: kept, or dropped for `reason` (for pictures and reports).
struct CheckedContact {
  int index = -1;  // into contact_grid(primitive)
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();  // world
  bool kept = false;
  FilterReason reason = FilterReason::kPrecontactCollides;  // when !kept
};
struct RejectedPose {
  SkillKind kind = SkillKind::kHfvc;
  Pose pose = Pose::Identity();
  std::string label;
  FilterReason reason = FilterReason::kSubgoalIntersectsShelf;
};

struct ParameterSet {
  ParameterStatus status = ParameterStatus::kOk;
  std::string message;
  std::vector<SkillParameter> parameters;  // HFVC first (by subgoal, then contact), then P&P
  std::vector<SubgoalPose> subgoals;       // indexed by SkillParameter::subgoal_index
  std::map<ParameterType, int> by_type;
  std::map<FilterReason, int> filtered;
  std::vector<CheckedContact> contacts;      // every HFVC grid point, in grid order
  std::vector<RejectedPose> rejected_poses;  // subgoals and placements that were dropped
  // Candidates before filtering and kept, per stage.
  int hfvc_subgoal_candidates = 0, hfvc_subgoals_kept = 0;
  int contact_candidates = 0, contacts_kept = 0;
  int grasp_candidates = 0, grasps_kept = 0;
  int placement_candidates = 0, placements_kept = 0;
  int ik_calls = 0;        // IK problems solved (the cost driver)
  double hfvc_time_s = 0;  // wall time of the HFVC part
  double pick_place_time_s = 0;
  double time_s = 0;      // wall time of the whole call
  double cpu_time_s = 0;  // process CPU time of the call (the honest cost on a loaded machine)

  int count(SkillKind kind) const;
};

// Never throws on a bad state: an object pose outside the shelf, a degenerate primitive or a
// missing robot model is status kBadContext with a message.
ParameterSet generate_parameters(const SkillContext& context, const ParameterOptions& options = {});

// The skill's first HFVC synthesis for `parameter` from the context's (perceived) pose, as
// HfvcGenerationOptions::check_synthesis runs it: ok, or the synthesis' status and reason.
HfvcCommand check_hfvc_synthesis(const SkillContext& context, const HfvcParameter& parameter,
                                 const SkillOptions& skill = {});

// The same parameter expressed for a simulator whose object frame at the state is
// `actual_pose` while the parameter was generated at `perceived_pose` (perception labels the
// box's axes its own way, and is a few mm off): the world contact point and normal, the world
// grasp TCP, the subgoal's position and the world rotation from the state to the subgoal are
// kept. Use it to execute a perceived parameter in sim (data generation, plan execution).
SkillParameter rebase_parameter(const SkillParameter& parameter, const Pose& perceived_pose,
                                const Pose& actual_pose);

}  // namespace shelfplan
