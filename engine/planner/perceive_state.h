#pragma once
// The planner's view of the scene: the three virtual depth cameras render the shelf and the
// object where the simulator has it (geometry/perception_eval.h), perception segments the
// cloud and fits the primitive, and the result becomes a PlanningState. The robot is left out
// of the rendered views (it has retreated after its last action; its occlusion is not
// modelled).
#include <cstdint>
#include <string>

#include "engine/planner/planning_state.h"
#include "engine/task_problem.h"
#include "geometry/perception_eval.h"

namespace shelfplan {

struct PerceivedState {
  bool ok = false;
  std::string message;
  PlanningState state;
  PerceptionErrors errors;  // against the simulator's ground truth, for reports only
  size_t cloud_points = 0;
  double time_s = 0;  // render + perception
};

struct PerceiveStateOptions {
  size_t max_environment_points = 2000;  // shelf points kept (evenly subsampled)
};

PerceivedState perceive_state(const TaskProblem& task, const Pose& true_pose, uint64_t seed,
                              const PerceiveStateOptions& options = {});

// The virtual cameras' fused cloud of the task's scene with the object at `true_pose`, depth
// noise `sigma` (m; < 0: the task's perception_noise, 0: none).
Observation observe_task(const TaskProblem& task, const Pose& true_pose, uint64_t seed,
                         double sigma = -1);

}  // namespace shelfplan
