#pragma once
// Poses, SE(3) exponential and logarithm, and the pose distances used by costs and errors.
// Twists are body twists [v; w] (linear first).
#include <Eigen/Geometry>
#include <vector>

namespace shelfplan {

using Pose = Eigen::Isometry3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d skew(const Eigen::Vector3d& w);

// exp: se(3) -> SE(3), the pose reached by following body twist xi for unit time.
Pose se3_exp(const Vector6d& xi);
// log: SE(3) -> se(3), inverse of se3_exp for rotation angles below pi.
Vector6d se3_log(const Pose& T);

// Rotation angle of R in [0, pi].
double rotation_angle(const Eigen::Matrix3d& R);

// D(A, B) = |p_A - p_B| + 0.5 * angle(R_A^T R_B): metres plus half radians, the planner's cost.
double pose_distance(const Pose& a, const Pose& b);
// Whether b is within `position` (m) and `rotation` (rad) of a, both bounds inclusive.
bool poses_within(const Pose& a, const Pose& b, double position, double rotation);

// Average distance between corresponding model points (ADD), in metres.
double add_distance(const Pose& a, const Pose& b, const std::vector<Eigen::Vector3d>& points);

// Adjoint of T: maps body twists of frame b to frame a when T = T_ab.
Matrix6d adjoint(const Pose& T);

// Pose from a position and a rotation (identity: a pure translation).
Pose make_pose(const Eigen::Vector3d& position,
               const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());

}  // namespace shelfplan
