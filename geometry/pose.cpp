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
// Below this angle the closed forms lose digits to cancellation (1 - cos t, t - sin t); the
// series truncated after t^4 are then exact to double precision.
constexpr double kSeriesAngle = 1e-2;

// Left Jacobian of SO(3), V in exp([v; w]) = [R, V v]: I + a W + b W^2.
Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& w) {
  const double t = w.norm(), t2 = t * t;
  const Eigen::Matrix3d W = skew(w);
  const double a = t < kSeriesAngle ? 0.5 - t2 / 24 + t2 * t2 / 720 : (1 - std::cos(t)) / t2;
  const double b =
      t < kSeriesAngle ? 1.0 / 6 - t2 / 120 + t2 * t2 / 5040 : (t - std::sin(t)) / (t2 * t);
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

// Its inverse: I - W/2 + c W^2 with c = (1 - (t/2) cot(t/2)) / t^2.
Eigen::Matrix3d so3_left_jacobian_inverse(const Eigen::Vector3d& w) {
  const double t = w.norm(), t2 = t * t;
  const Eigen::Matrix3d W = skew(w);
  const double c = t < kSeriesAngle ? 1.0 / 12 + t2 / 720 + t2 * t2 / 30240
                                    : (1 - 0.5 * t / std::tan(0.5 * t)) / t2;
  return Eigen::Matrix3d::Identity() - 0.5 * W + c * W * W;
}
}  // namespace

Pose se3_exp(const Vector6d& xi) {
  const Eigen::Vector3d v = xi.head<3>(), w = xi.tail<3>();
  Pose T = Pose::Identity();
  const double t = w.norm();
  T.linear() =
      t < 1e-12 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(t, w / t).toRotationMatrix();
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

bool poses_within(const Pose& a, const Pose& b, double position, double rotation) {
  return (a.translation() - b.translation()).norm() <= position &&
         rotation_angle(a.linear().transpose() * b.linear()) <= rotation;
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
