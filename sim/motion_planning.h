#pragma once
// Motion planning without a simulation: the static scene a skill plans in (robot model and base,
// shelf, object and its pose, the arm's configuration), straight TCP lines as joint waypoints
// (Ceres IK, each from the previous so a line stays on one IK branch) and the approach through
// the shelf's open front. The skills (sim/hfvc_skill.h, sim/pick_place_skill.h) plan with these
// before they move; parameter filters call the same functions without stepping a World.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/scene.h"
#include "geometry/shelf.h"
#include "sim/collision_checker.h"
#include "sim/robot_model.h"
#include "sim/skill_options.h"

namespace shelfplan {

class World;

// Everything the planners read. `model` must outlive the scene (panda_model() does).
struct PlanningScene {
  const RobotModel* model = nullptr;
  Pose robot_base = Pose::Identity();
  Shelf shelf;
  ObjectSpec object;
  Pose object_pose = Pose::Identity();
  Eigen::VectorXd q;  // the arm's current configuration (the start of every plan)
  int tcp_link() const;
};

// The scene of `world` in its current state.
PlanningScene planning_scene(const World& world);
// The scene a task would start in: panda_model(), the ready posture.
PlanningScene planning_scene(const Pose& robot_base, const Shelf& shelf, const ObjectSpec& object,
                             const Pose& object_pose);

// Rotation whose z axis is `z`, with a deterministic x axis, turned by `roll` about z.
Eigen::Matrix3d frame_from_z(const Eigen::Vector3d& z, double roll);

// A planned way to put the TCP at a pose inside the shelf: a joint move to `entry` (in front of
// the opening, same orientation), then the joint waypoints of a straight TCP line to `goal`.
struct ApproachPlan {
  Eigen::VectorXd entry;
  std::vector<Eigen::VectorXd> line;  // entry .. goal, 1 cm apart (goal last)
  Pose goal_tcp = Pose::Identity();
};

using ConfigurationFilter = std::function<bool(const Eigen::VectorXd&)>;

// Joint waypoints of the straight TCP line T0 -> T1 (position interpolated, rotation slerped),
// at most 1 cm and 0.05 rad apart, starting at q0 (which must be at T0). False (with `why`) when
// a waypoint is not reached, vetoed by `accept`, or jumps by more than `max_jump` rad.
bool ik_line(const PlanningScene& scene, const IkOptions& ik, double max_jump,
             const Eigen::VectorXd& q0, const Pose& T0, const Pose& T1,
             const ConfigurationFilter& accept, std::vector<Eigen::VectorXd>* out,
             std::string* why);

// Joint waypoints of a straight line in joint space from q0 to an IK solution at T1 (seeded
// from q0, at most 4 starts, stalled ones given up; `accept` vetoes solutions), `max_step` rad
// apart on every joint, each vetted by `accept`. Where the TCP line of ik_line leaves the arm's
// reach half-way (a hand turned by 90 degrees while it moves), the joint line between two reachable
// ends often stays clear. The TCP's path may be at most max_detour longer than the straight
// line between the ends (a joint line can swing the hand far out and back). False (with `why`)
// when no accepted IK solution exists at T1, a waypoint is vetoed or the detour is longer.
bool joint_line(const PlanningScene& scene, const IkOptions& ik, double max_step, double max_detour,
                const Eigen::VectorXd& q0, const Pose& T1, const ConfigurationFilter& accept,
                std::vector<Eigen::VectorXd>* out, std::string* why);

// Plans the TCP to the first of `goals` that is reachable and collision-free through the
// shelf's open front: IK at the goal (`accept_goal`, if given, vetoes further), a straight line
// in from SkillOptions::entry_clearance in front of the opening, and a collision-free joint move
// from scene.q to the entry. Where the arm cannot reach that far back on the goal's IK branch,
// the line may start as close as `min_entry_clearance` to the opening (pass entry_clearance
// for the full line only); a goal with the full line is preferred to one without.
// `checker` must hold the scene's object pose. `fingers` is the opening per finger assumed by
// the checks; include_object false ignores the object.
std::optional<ApproachPlan> plan_tcp_approach(const PlanningScene& scene,
                                              const CollisionChecker& checker,
                                              const std::vector<Pose>& goals, bool include_object,
                                              double fingers, const SkillOptions& options,
                                              double min_entry_clearance, std::string* why,
                                              const ConfigurationFilter& accept_goal = {});

}  // namespace shelfplan
