#include "sim/controller.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>

namespace shelfplan {

HandCommand HandCommand::velocity(const Vector6d& twist) {
  HandCommand c;
  c.T_f.resize(0, 6);
  c.eta_f.resize(0);
  c.T_v = Eigen::Matrix<double, 6, 6>::Identity();
  c.eta_v = twist;
  return c;
}

HandCommand HandCommand::hold() { return velocity(Vector6d::Zero()); }

Vector6d HandCommand::velocity_twist() const {
  if (T_v.rows() == 0) return Vector6d::Zero();
  return T_v.transpose() * eta_v;
}
Vector6d HandCommand::force_wrench() const {
  if (T_f.rows() == 0) return Vector6d::Zero();
  return T_f.transpose() * eta_f;
}

bool clip_torques(const RobotModel& model, Eigen::VectorXd* tau) {
  bool clipped = false;
  for (int d = 0; d < model.num_dofs(); ++d) {
    const double lim = model.link(model.dof_link(d)).effort;
    if (lim <= 0) continue;
    if (std::abs((*tau)[d]) > lim) {
      (*tau)[d] = std::clamp((*tau)[d], -lim, lim);
      clipped = true;
    }
  }
  return clipped;
}

void apply_finger_command(const FingerCommand& f, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd, int first, int count, Eigen::VectorXd* tau) {
  const int end = std::min<int>(first + count, static_cast<int>(q.size()));
  double mean = 0, mean_d = 0;
  for (int k = first; k < end; ++k) {
    mean += q[k] / (end - first);
    mean_d += qd[k] / (end - first);
  }
  for (int k = first; k < end; ++k) {
    if (f.mode == FingerCommand::Mode::kPosition)
      (*tau)[k] += f.stiffness * (f.position - q[k]) - f.damping * qd[k];
    else  // q grows when opening: close = negative
      (*tau)[k] += -f.force - f.damping * qd[k] - f.coupling_stiffness * (q[k] - mean) -
                   f.coupling_damping * (qd[k] - mean_d);
  }
}

namespace {
// Body-frame error from the current pose to the target: [R^T (p_d - p); rotvec(R^T R_d)].
Vector6d pose_error(const Pose& T, const Pose& target) {
  Vector6d e;
  e.head<3>() = T.linear().transpose() * (target.translation() - T.translation());
  const Eigen::AngleAxisd aa(T.linear().transpose() * target.linear());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}
// Inverse of pose_error: the target that has error e from T.
Pose apply_error(const Pose& T, const Vector6d& e) {
  Pose out = T;
  out.translation() = T.translation() + T.linear() * e.head<3>();
  const double a = e.tail<3>().norm();
  if (a > 0) out.linear() = T.linear() * Eigen::AngleAxisd(a, e.tail<3>() / a).toRotationMatrix();
  return out;
}
}  // namespace

CartesianController::CartesianController(const RobotModel& model, const Pose& base, int tcp_link,
                                         int arm_dofs, const CartesianControllerOptions& options)
    : model_(model), base_(base), tcp_(tcp_link), arm_dofs_(arm_dofs), options_(options) {
  command_ = HandCommand::hold();
}

void CartesianController::reset(const Pose& target, const Eigen::VectorXd& posture) {
  target_ = target;
  posture_ = posture;
  command_ = HandCommand::hold();
}

Eigen::VectorXd CartesianController::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             double dt, ControlInfo* info) {
  const int n = model_.num_dofs();
  const Eigen::Vector3d gravity(0, 0, -9.81);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Pose T = model_.link_pose(base_, q, tcp_);
  const Jacobian Jb = model_.body_jacobian(base_, q, tcp_);
  const Vector6d v = Jb * qd;

  // Projector on the velocity-controlled directions.
  Matrix6d Pv = Matrix6d::Zero();
  if (command_.T_v.rows() > 0) Pv = command_.T_v.transpose() * command_.T_v;
  const Vector6d v_e = command_.velocity_twist();
  const Vector6d f_e = command_.force_wrench() + options_.reaction_feedforward * command_.reaction;

  // Target: drop its offset in the force directions (no stiffness there), bound its lead.
  Vector6d e = pose_error(T, target_);
  e = Pv * e;
  if (e.head<3>().norm() > options_.max_position_lead)
    e.head<3>() *= options_.max_position_lead / e.head<3>().norm();
  if (e.tail<3>().norm() > options_.max_rotation_lead)
    e.tail<3>() *= options_.max_rotation_lead / e.tail<3>().norm();
  target_ = apply_error(T, e);

  Vector6d wrench = options_.stiffness.cwiseProduct(e) + options_.force_gain.cwiseProduct(f_e);
  const Vector6d v_ref = options_.velocity_feedforward ? Vector6d(Pv * v_e) : Vector6d::Zero();
  wrench -= options_.damping.cwiseProduct(v - v_ref);

  Eigen::VectorXd tau = Jb.transpose() * wrench;
  // Null-space posture: joint torques that do not act on the hand (J^T J^+T projector).
  if (posture_.size() == n) {
    const Eigen::MatrixXd Ja = Jb.leftCols(arm_dofs_);
    const Eigen::MatrixXd JJt = Ja * Ja.transpose() + 1e-6 * Eigen::MatrixXd::Identity(6, 6);
    const Eigen::MatrixXd Jpinv = Ja.transpose() * JJt.inverse();  // arm x 6
    const Eigen::MatrixXd N =
        Eigen::MatrixXd::Identity(arm_dofs_, arm_dofs_) - Ja.transpose() * Jpinv.transpose();
    Eigen::VectorXd t0 =
        options_.nullspace_stiffness * (posture_.head(arm_dofs_) - q.head(arm_dofs_)) -
        options_.nullspace_damping * qd.head(arm_dofs_);
    for (int d = 0; d < arm_dofs_; ++d) {
      const RobotLink& l = model_.link(model_.dof_link(d));
      const double zone = options_.joint_limit_zone, k = options_.joint_limit_stiffness;
      if (q[d] < l.lower + zone) t0[d] += k * (l.lower + zone - q[d]);
      if (q[d] > l.upper - zone) t0[d] -= k * (q[d] - l.upper + zone);
    }
    tau.head(arm_dofs_) += N * t0;
  }
  tau += model_.inverse_dynamics(base_, q, options_.compensate_coriolis ? qd : zero, zero, gravity);
  apply_finger_command(fingers_, q, qd, arm_dofs_, n - arm_dofs_, &tau);
  const bool sat = clip_torques(model_, &tau);

  // Advance the target along the commanded velocity for the next step.
  if (v_e.squaredNorm() > 0) target_ = target_ * se3_exp(dt * v_e);
  if (info) {
    info->error = e;
    info->wrench = wrench;
    info->saturated = sat;
  }
  return tau;
}

JointController::JointController(const RobotModel& model, const Pose& base, int arm_dofs,
                                 const JointControllerOptions& options)
    : model_(model), base_(base), arm_dofs_(arm_dofs), options_(options) {}

Eigen::VectorXd JointController::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         const Eigen::VectorXd& q_des,
                                         const Eigen::VectorXd& qd_des,
                                         const Eigen::VectorXd& qdd_des, bool* saturated) {
  const int n = model_.num_dofs();
  const double w = options_.bandwidth;
  // Feedback through the full arm inertia (computed torque): per-joint gains from the diagonal
  // alone go unstable where joints 1 and 3 nearly align (small q2), which top grasps reach.
  // ID is linear in qdd, so ID(q, qd, qdd_d + w^2 e + 2 w e') = ID(q, qd, qdd_d) + M (...): one
  // Newton-Euler pass instead of building M column by column (14 % of bench-sim's CPU).
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(n);
  qdd.head(arm_dofs_) = qdd_des.head(arm_dofs_) +
                        w * w * (q_des.head(arm_dofs_) - q.head(arm_dofs_)) +
                        2.0 * w * (qd_des.head(arm_dofs_) - qd.head(arm_dofs_));
  Eigen::VectorXd tau = model_.inverse_dynamics(base_, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81));
  apply_finger_command(fingers_, q, qd, arm_dofs_, n - arm_dofs_, &tau);
  const bool sat = clip_torques(model_, &tau);
  if (saturated) *saturated = sat;
  return tau;
}

}  // namespace shelfplan
