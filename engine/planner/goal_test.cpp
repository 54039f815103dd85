#include "engine/planner/goal_test.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {
namespace {

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

}  // namespace

int GoalTest::stable_pose_changes(const Pose& pose) const {
  // The world's up in the object frame, at the pose and at the goal.
  const Eigen::Vector3d up = pose.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d goal_up = goal.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Symmetries sym = symmetries(primitive);
  double angle = M_PI;
  if (sym.continuous_z) {
    // A cylinder: only the tilt of its axis from the vertical counts (caps are equivalent).
    const double tilt = std::acos(std::min(1.0, std::abs(up.z())));
    const double goal_tilt = std::acos(std::min(1.0, std::abs(goal_up.z())));
    angle = std::abs(tilt - goal_tilt);
  } else {
    // Pose T and T*S look the same: the up direction S^T up of T*S against the goal's.
    for (const Eigen::Matrix3d& S : sym.discrete)
      angle = std::min(angle, angle_between(S.transpose() * up, goal_up));
  }
  return static_cast<int>(std::lround(angle / (M_PI / 2)));
}

}  // namespace shelfplan
