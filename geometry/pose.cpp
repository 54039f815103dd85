#include "geometry/pose.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

namespace {
// Left Jacobian of SO(3), V in exp([v; w]) = [R, V v]. Series near zero avoids 0/0.
Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& w) {
  const double t = w.norm();
  const Eigen::Matrix3d W = skew(w);
  if (t < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  return Eigen::Matrix3d::Identity() + (1 - std::cos(t)) / (t * t) * W +
         (t - std::sin(t)) / (t * t * t) * W * W;
}

Eigen::Matrix3d so3_left_jacobian_inverse(const Eigen::Vector3d& w) {
  const double t = w.norm();
  const Eigen::Matrix3d W = skew(w);
  if (t < 1e-6) return Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 12.0;
  const double c = (1.0 / (t * t)) * (1 - t * std::sin(t) / (2 * (1 - std::cos(t))));
  return Eigen::Matrix3d::Identity() - 0.5 * W + c * W * W;
}
}  // namespace

Pose se3_exp(const Vector6d& xi) {
  const Eigen::Vector3d v = xi.head<3>(), w = xi.tail<3>();
  Pose T = Pose::Identity();
  const double t = w.norm();
  T.linear() = t < 1e-12 ? Eigen::Matrix3d::Identity()
                         : Eigen::AngleAxisd(t, w / t).toRotationMatrix();
  T.translation() = so3_left_jacobian(w) * v;
  return T;
}

Vector6d se3_log(const Pose& T) {
  Eigen::AngleAxisd aa(T.linear());
  Eigen::Vector3d w = aa.angle() * aa.axis();
  Vector6d xi;
  xi.head<3>() = so3_left_jacobian_inverse(w) * T.translation();
  xi.tail<3>() = w;
  return xi;
}

double rotation_angle(const Eigen::Matrix3d& R) {
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

double pose_distance(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() +
         0.5 * rotation_angle(a.linear().transpose() * b.linear());
}

double add_distance(const Pose& a, const Pose& b, const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return (a.translation() - b.translation()).norm();
  double sum = 0;
  for (const auto& p : points) sum += (a * p - b * p).norm();
  return sum / static_cast<double>(points.size());
}

Matrix6d adjoint(const Pose& T) {
  Matrix6d A = Matrix6d::Zero();
  A.topLeftCorner<3, 3>() = T.linear();
  A.topRightCorner<3, 3>() = skew(T.translation()) * T.linear();
  A.bottomRightCorner<3, 3>() = T.linear();
  return A;
}

Pose make_pose(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  Pose T = Pose::Identity();
  T.linear() = rotation;
  T.translation() = position;
  return T;
}

}  // namespace shelfplan
