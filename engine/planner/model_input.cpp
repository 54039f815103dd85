#include "engine/planner/model_input.h"

namespace shelfplan {

precondition::StateCloud model_state_cloud(const PlanningState& state) {
  precondition::StateCloud cloud;
  cloud.object_points.reserve(state.object_points.size());
  for (const Eigen::Vector3d& p : state.object_points)
    cloud.object_points.push_back(p.cast<float>());
  cloud.environment_points.reserve(state.environment_points.size());
  for (const Eigen::Vector3d& p : state.environment_points)
    cloud.environment_points.push_back(p.cast<float>());
  cloud.environment_segments = state.environment_labels;
  cloud.object_pose = state.pose;
  return cloud;
}

std::vector<precondition::HfvcParameter> model_hfvc_parameters(const std::vector<Action>& actions,
                                                               std::vector<size_t>* index) {
  std::vector<precondition::HfvcParameter> params;
  index->clear();
  for (size_t i = 0; i < actions.size(); ++i) {
    if (actions[i].kind != SkillKind::kHfvc) continue;
    params.push_back(
        {actions[i].hfvc.subgoal, actions[i].hfvc.contact_point, actions[i].hfvc.contact_normal});
    index->push_back(i);
  }
  return params;
}

}  // namespace shelfplan
