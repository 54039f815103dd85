#include "sim/outcome.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {

const char* to_string(ExecutionStatus s) {
  switch (s) {
    case ExecutionStatus::kCompleted:
      return "completed";
    case ExecutionStatus::kNoApproach:
      return "no_approach";
    case ExecutionStatus::kNoContact:
      return "no_contact";
    case ExecutionStatus::kFault:
      return "fault";
  }
  return "?";
}

const char* to_string(Fault f) {
  switch (f) {
    case Fault::kRobotShelfCollision:
      return "robot_shelf_collision";
    case Fault::kJointLimit:
      return "joint_limit";
    case Fault::kTorqueLimit:
      return "torque_limit";
    case Fault::kObjectLost:
      return "object_lost";
    case Fault::kObjectOffShelf:
      return "object_off_shelf";
    case Fault::kTimeLimit:
      return "time_limit";
    case Fault::kSynthesisFailed:
      return "synthesis_failed";
  }
  return "?";
}

bool Outcome::has_fault(Fault f) const {
  return std::find(faults.begin(), faults.end(), f) != faults.end();
}

void evaluate_outcome(const Primitive& primitive, const Pose& reached,
                      const PreconditionThresholds& th, Outcome* o) {
  o->reached_pose = reached;
  const std::vector<Eigen::Vector3d> pts = primitive.model_points();
  o->add_to_subgoal = add_distance(reached, o->subgoal, pts);
  o->add_start_to_subgoal = add_distance(o->start_pose, o->subgoal, pts);
  o->position_error = (reached.translation() - o->subgoal.translation()).norm();
  o->rotation_error = rotation_angle(reached.linear().transpose() * o->subgoal.linear());
  // The object-frame direction that is up at the subgoal, seen at the reached pose.
  const Eigen::Vector3d up_in_object = o->subgoal.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double c = std::clamp((reached.linear() * up_in_object).z(), -1.0, 1.0);
  o->up_axis_angle = std::acos(c);
  o->preconditions_satisfied = o->status == ExecutionStatus::kCompleted && o->faults.empty() &&
                               o->up_axis_angle <= th.max_up_axis_angle &&
                               o->add_start_to_subgoal > 0 && o->add_to_subgoal <= th.max_add &&
                               o->add_to_subgoal <= (1 - th.min_progress) * o->add_start_to_subgoal;
}

}  // namespace shelfplan
