#include <Eigen/Geometry>

#include "optim/precondition/dataset.h"

namespace shelfplan {

void pose_to_row(const Pose& pose, double row[7]) {
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one of the two signs, so rows compare
  const Eigen::Vector3d p = pose.translation();
  row[0] = p.x();
  row[1] = p.y();
  row[2] = p.z();
  row[3] = q.w();
  row[4] = q.x();
  row[5] = q.y();
  row[6] = q.z();
}

Pose pose_from_row(const double row[7]) {
  Eigen::Quaterniond q(row[3], row[4], row[5], row[6]);
  if (q.norm() < 1e-12) q = Eigen::Quaterniond::Identity();
  q.normalize();
  return make_pose(Eigen::Vector3d(row[0], row[1], row[2]), q.toRotationMatrix());
}

}  // namespace shelfplan
