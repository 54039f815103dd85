// The Cartesian controller's null-space terms (sim/controller.h).
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "sim/controller.h"
#include "sim/panda.h"

namespace shelfplan {
namespace {

// The torque the joint-limit push-back adds at q (at rest, holding the hand where it is).
Eigen::VectorXd push_back_torque(const Eigen::VectorXd& q, const CartesianControllerOptions& o) {
  const RobotModel& m = panda_model();
  const int tcp = m.link_index(panda::kTcpLink);
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
  auto tau = [&](const CartesianControllerOptions& opt) {
    CartesianController c(m, Pose::Identity(), tcp, panda::kArmDofs, opt);
    c.reset(m.link_pose(Pose::Identity(), q, tcp), q);  // posture = q: no posture torque
    return c.torques(q, qd, 1e-3);
  };
  CartesianControllerOptions off = o;
  off.joint_limit_stiffness = 0;
  return tau(o) - tau(off);
}

TEST(CartesianController, PushesAJointNearItsLimitBackInTheNullSpace) {
  const RobotModel& m = panda_model();
  const int tcp = m.link_index(panda::kTcpLink);
  const CartesianControllerOptions o;
  // Joint 3 (index 2, the redundant elbow twist the null space moves most) 0.02 rad from its
  // upper limit, i.e. 0.03 rad inside the 0.05 rad zone.
  const int d = 2;
  Eigen::VectorXd q = panda_ready_posture();
  q[d] = m.link(m.dof_link(d)).upper - 0.02;
  const Eigen::VectorXd extra = push_back_torque(q, o);
  ASSERT_GT(extra.head(panda::kArmDofs).norm(), 0.1);
  // Away from the limit ...
  EXPECT_LT(extra[d], -0.1);
  // ... and without a wrench at the hand: J^+T tau = 0 (the push-back does not disturb the task).
  const Jacobian J = m.body_jacobian(Pose::Identity(), q, tcp);
  const Eigen::MatrixXd Ja = J.leftCols(panda::kArmDofs);
  const Eigen::MatrixXd Jpinv_T = (Ja * Ja.transpose()).inverse() * Ja;  // 6 x 7
  EXPECT_LT((Jpinv_T * extra.head(panda::kArmDofs)).norm(), 1e-3 * extra.norm());
  // Outside the zone, nothing.
  Eigen::VectorXd q_mid = panda_ready_posture();
  q_mid[d] = 0.5 * (m.link(m.dof_link(d)).upper + m.link(m.dof_link(d)).lower);
  EXPECT_LT(push_back_torque(q_mid, o).norm(), 1e-12);
}

TEST(CartesianController, FeedsTheCommandsReactionForward) {
  // At rest on its target, a velocity command's hand wrench is the fed-forward reaction (TCP
  // frame) and nothing else; with the gain at 0 (the reference's eq. 3) it is zero.
  const RobotModel& m = panda_model();
  const int tcp = m.link_index(panda::kTcpLink);
  const Eigen::VectorXd q = panda_ready_posture();
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
  HandCommand cmd = HandCommand::hold();
  cmd.reaction << 12.0, -3.0, 0.5, 0.1, 0.0, -0.2;
  auto wrench = [&](double gain) {
    CartesianControllerOptions o;
    o.reaction_feedforward = gain;
    CartesianController c(m, Pose::Identity(), tcp, panda::kArmDofs, o);
    c.reset(m.link_pose(Pose::Identity(), q, tcp), q);
    c.set_command(cmd);
    ControlInfo info;
    c.torques(q, qd, 1e-3, &info);
    return Vector6d(info.wrench);
  };
  EXPECT_LT((wrench(1.0) - cmd.reaction).norm(), 1e-9);
  EXPECT_LT(wrench(0.0).norm(), 1e-9);
}

}  // namespace
}  // namespace shelfplan
