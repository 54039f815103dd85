#pragma once
// The outcome of one skill execution: what the labels of the precondition data are made of.
//
// preconditions_satisfied (the label) is defined here, once:
//   the execution completed (status kCompleted) with no fault, AND
//   the reached object pose is in the subgoal's stable pose: the object-frame axis that points
//   up at the subgoal points within 20 deg of world up at the reached pose, AND
//   ADD(reached, subgoal) <= min(5 cm, 1/2 ADD(start, subgoal)) (ADD: mean model-point distance,
//   geometry/pose.h add_distance over Primitive::model_points()).
// The second half of the ADD rule means the object made at least half-way progress, so a run
// that did not move the object is never satisfied (a subgoal equal to the start never is).
// The reached pose is read after the hand has let go and retreated and the object has come to
// rest (SkillOptions::rest_*: below 5 mm/s and 5 deg/s for a while, or a 2 s cap, reported in
// settle_capped) — for faulted runs too — so it is where the object rests, not where the hand
// held it or where it was while still toppling.
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"

namespace shelfplan {

enum class ExecutionStatus {
  kCompleted,   // the skill ran to its end (HFVC: stopped improving)
  kNoApproach,  // no collision-free reachable pre-contact / grasp / place configuration
  kNoContact,   // the approach ended without touching the object
  kFault,       // stopped by a fault (see faults)
};
const char* to_string(ExecutionStatus s);  // "completed", "no_approach", "no_contact", "fault"

enum class Fault {
  kRobotShelfCollision,  // a robot link pressed on the shelf (force / depth thresholds)
  kJointLimit,           // an arm joint reached its limit
  kTorqueLimit,          // the commanded torque stayed clipped at a limit
  kObjectLost,           // pick-and-place: the grasp slipped / the object fell from the hand
  kObjectOffShelf,       // the object left the shelf's floor
  kTimeLimit,            // the skill's time limit elapsed
  kSynthesisFailed,      // HFVC synthesis kept failing (infeasible / solver failure)
};
const char* to_string(Fault f);  // "robot_shelf_collision", ...

struct PreconditionThresholds {
  double max_add = 0.05;      // m
  double min_progress = 0.5;  // ADD(reached, subgoal) <= (1 - min_progress) * ADD(start, subgoal)
  double max_up_axis_angle = 20.0 * M_PI / 180;  // rad
};

struct Outcome {
  ExecutionStatus status = ExecutionStatus::kCompleted;
  std::string message;
  std::vector<Fault> faults;
  Pose start_pose = Pose::Identity();  // object at the start
  Pose subgoal = Pose::Identity();
  Pose reached_pose = Pose::Identity();  // object after settling
  double add_to_subgoal = 0;             // m
  double add_start_to_subgoal = 0;       // m, what the skill was asked to move
  double up_axis_angle = 0;              // rad, see above
  double position_error = 0;             // m, centroid to subgoal
  double rotation_error = 0;             // rad
  bool preconditions_satisfied = false;
  double sim_time_s = 0, wall_time_s = 0, cpu_time_s = 0;
  long steps = 0;
  long syntheses = 0;           // HFVC syntheses run
  long synthesis_failures = 0;  // of which not ok
  double synthesis_time_s = 0;  // wall time inside the synthesiser
  double contact_time_s = -1;   // sim time of the detected contact (-1: none)
  // HFVC: where the fingertips touched the object when contact was detected (Bullet's contact
  // points, world) and its distance to the parameter's contact point (-1: no contact).
  Eigen::Vector3d touch_point = Eigen::Vector3d::Zero();
  double touch_point_error = -1;  // m
  // HFVC: sim time (from the start) when the commanded force was established or the object
  // moved, after which the stall rule counted (-1: never).
  double established_time_s = -1;
  // Reading the outcome: seconds waited after the retreat for the object to come to rest, and
  // whether the cap ran out first (then the object was still moving when read).
  double settle_time_s = 0;
  bool settle_capped = false;
  double final_speed = 0, final_angular_speed = 0;  // m/s, rad/s of the object when read

  bool has_fault(Fault f) const;
};

// Fills reached_pose, the errors and preconditions_satisfied from the final object pose.
void evaluate_outcome(const Primitive& primitive, const Pose& reached,
                      const PreconditionThresholds& thresholds, Outcome* outcome);

}  // namespace shelfplan
