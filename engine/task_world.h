#pragma once
// What the simulator builds for a task: the shelf, the object at its start pose and the Franka
// at the task's base pose.
#include "engine/task_problem.h"
#include "sim/world.h"

namespace shelfplan {

Pose robot_base_pose(const RobotSettings& robot);
WorldSpec task_world_spec(const TaskProblem& task);

}  // namespace shelfplan
