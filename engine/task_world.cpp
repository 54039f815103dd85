#include "engine/task_world.h"

namespace shelfplan {

Pose robot_base_pose(const RobotSettings& robot) {
  return make_pose(robot.base_position,
                   Eigen::AngleAxisd(robot.base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}

WorldSpec task_world_spec(const TaskProblem& task) {
  WorldSpec spec;
  spec.shelf = task.shelf;
  spec.object = task.object;
  spec.object_pose = task.start;
  spec.robot_base = robot_base_pose(task.robot);
  return spec;
}

}  // namespace shelfplan
