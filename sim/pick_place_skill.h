#pragma once
// Execution of one pick-and-place parameter (issue 6, item 6): an antipodal grasp of the object
// (sim/grasp.h) and a placement pose. The whole motion is planned before the arm moves — Ceres
// IK (bounded, several seeds) and collision checks for every 1 cm waypoint of: entry through
// the shelf's open front to a pre-grasp pose off the grasp along its approach axis, the straight
// descent to the grasp, the lift, the transfer to above the placement, the descent to it and
// the retreat — so a parameter that cannot be executed is reported as no_approach without
// touching anything. Then: joint-space tracking of those waypoints, the fingers closed slowly
// in position mode until both pads touch and then squeezed under force control
// (SkillOptions::grasp_force per finger), lift, move, lower to SkillOptions::place_clearance
// above the placement, open, retreat, settle, read the outcome (sim/outcome.h).
//
// The object is held only by friction between the finger pads and the object (Bullet contacts,
// finger friction WorldOptions::finger_friction): there is no weld or fixed constraint. A slip
// is detected as object_lost: the object's pose relative to the hand drifts, the fingers close
// past the grasp width, or a pad loses contact.
#include <memory>
#include <optional>
#include <string>

#include "geometry/pose.h"
#include "sim/grasp.h"
#include "sim/motion_planning.h"
#include "sim/outcome.h"
#include "sim/skill_options.h"
#include "sim/world.h"

namespace shelfplan {

// One parameter = grasp + placement (the parameter file format is in docs/sim.md).
struct PickPlaceParameter {
  std::string label;
  // Object-frame grasp; empty = try antipodal_grasps() in order of preference (from above, then
  // from the front) and take the first one whose whole motion plans.
  std::optional<Grasp> grasp;
  Pose placement = Pose::Identity();  // world pose of the object once placed (a stable pose)
};

struct PickPlaceOptions {
  // Pre-grasp: the fingertips this far before the surface they will pass, on the approach
  // axis. Kept small because the long fingers put top grasps near the arm's reach (measured:
  // hand straight down at the shelf's centre reaches TCP heights up to ~0.15 m).
  double pregrasp_clearance = 0.015;  // m
  double carry_speed = 0.05;          // m/s of the TCP on the descent, lift, transfer, retreat
  double close_speed = 0.05;          // m/s per finger while closing in position mode
  double close_timeout = 1.5;         // s to get both pads on the object
  double contact_force = 0.5;         // N on a pad = that pad touches
  double squeeze_time = 0.25;         // s under force control before lifting (force build-up)
  double release_time = 0.3;          // s with the fingers opening before the retreat
  // Object lost: its pose relative to the TCP drifts from the grasped one by more than this,
  // or the fingers close this much past the grasp width, or a pad loses contact for longer
  // than lost_contact_time.
  double lost_position = 0.02;           // m
  double lost_rotation = 0.35;           // rad
  double lost_closing = 0.01;            // m
  double lost_contact_time = 0.05;       // s
  double carried_object_margin = 0.005;  // m, carried object to the shelf walls (planning)
  double max_joint_jump = 0.2;           // rad between neighbouring 1 cm waypoints (IK continuity)
  // When the straight TCP line of the transfer fails (IK lost half-way: typically a placement in
  // another stable pose, where the hand turns by 90 degrees), carry along a straight line in
  // joint space to an IK solution above the placement instead, every waypoint collision-checked
  // with the object in the hand. Only for transfers that turn the hand by at least
  // transfer_joint_space_turn: tried on every refused transfer, its IK and checks doubled the
  // generator's time (suite100 task_054: 200 -> 460 ms per state) for few new parameters.
  // Waypoints at most transfer_joint_step apart on every joint (follow_waypoints gives each at
  // least 0.02 s: joints turn at most 0.5 rad/s); the hand may travel at most
  // transfer_max_detour further than the straight line (a joint line that swings the hand out
  // and back swings the object too: it was flung off the shelf).
  bool joint_space_transfer = true;
  double transfer_joint_space_turn = 60.0 * M_PI / 180;  // rad
  double transfer_joint_step = 0.01;                     // rad
  double transfer_max_detour = 0.15;                     // m
  double time_limit = 30;                                // s of simulated time for the whole skill
  GraspOptions grasps;  // max_width is taken from SkillOptions::max_grasp_width
};

// The whole pick-and-place motion, planned without moving (what execute_pick_place runs).
struct PickPlaceMotion {
  bool feasible = false;
  std::string message;  // the chosen grasp, or why none works (the last candidate's reason)
  Grasp grasp;
  int grasps_tried = 0;
  ApproachPlan approach;                                                 // to the pre-grasp pose
  std::vector<Eigen::VectorXd> descend, lift, transfer, lower, retreat;  // joint waypoints
  bool joint_space_transfer = false;  // the transfer is a joint-space line, not a TCP line
};

// Plans for one scene and many parameters (the collision checker at the start pose is built
// once; one at the placement per call). Grasp candidates: the parameter's, or ranked_grasps().
class PickPlaceMotionPlanner {
 public:
  PickPlaceMotionPlanner(const PlanningScene& scene, const SkillOptions& options,
                         const PickPlaceOptions& pp = {});
  ~PickPlaceMotionPlanner();
  PickPlaceMotionPlanner(const PickPlaceMotionPlanner&) = delete;
  PickPlaceMotionPlanner& operator=(const PickPlaceMotionPlanner&) = delete;
  PickPlaceMotion plan(const PickPlaceParameter& parameter) const;
  // Only the part before the placement (entry, descent, lift) with this grasp: what plan()
  // checks first for every placement, so a grasp it rejects fails every parameter using it.
  // The result has approach, descend and lift filled when feasible.
  PickPlaceMotion plan_pick(const Grasp& grasp) const;
  // The rest (transfer, lowering, retreat) to `placement`, continuing a feasible plan_pick()
  // result: plan() with that grasp is plan_pick() then plan_place(), so a parameter generator
  // can check each placement without planning the pick again. Keeps the collision checker of
  // the last placement for the next call, so one planner is not for concurrent use.
  PickPlaceMotion plan_place(const PickPlaceMotion& pick, const Pose& placement) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

PickPlaceMotion plan_pick_place(const PlanningScene& scene, const PickPlaceParameter& parameter,
                                const SkillOptions& options, const PickPlaceOptions& pp = {});

// What the skill chose, for reports.
struct PickPlaceReport {
  std::optional<Grasp> grasp;         // the grasp that was executed (planned)
  int grasps_tried = 0;               // candidates planned until one worked
  double grip_width = 0;              // m, finger opening measured after the squeeze
  bool joint_space_transfer = false;  // carried along a joint-space line (PickPlaceMotion)
};

// Runs in `world` from its current state. `log` and `report` may be null.
Outcome execute_pick_place(World& world, const PickPlaceParameter& parameter,
                           const SkillOptions& options, const PickPlaceOptions& pp = {},
                           ExecutionLog* log = nullptr, PickPlaceReport* report = nullptr);

// Candidate grasps for the object at `object_pose` placed at `placement`, most preferred first:
// hand axis from above (world -z) or from the open front (+x) at both poses; grasps that would
// come from below or from behind the back wall at either pose are dropped.
// How far a world hand axis is from the two ways into a shelf (down from above, in through the
// open front), in radians; +inf for directions that come from below or from behind. Ranks grasps
// here and in engine/skills' pick-and-place parameters.
double shelf_approach_cost(const Eigen::Vector3d& axis);

std::vector<Grasp> ranked_grasps(const Primitive& primitive, const Pose& object_pose,
                                 const Pose& placement, const GraspOptions& options);

}  // namespace shelfplan
