#include "engine/planner/planning_state.h"

namespace shelfplan {

PlanningState moved_state(const PlanningState& state, const Pose& pose) {
  PlanningState out = state;
  const Pose motion = pose * state.pose.inverse();
  for (Eigen::Vector3d& p : out.object_points) p = motion * p;
  out.pose = pose;
  return out;
}

}  // namespace shelfplan
