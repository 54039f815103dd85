// The Eigen kinematics/dynamics of sim/robot_model.h against finite differences and against
// the Bullet multibody built from the same URDF.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "sim/panda.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

Eigen::VectorXd random_q(std::mt19937_64& rng) {
  const RobotModel& m = panda_model();
  Eigen::VectorXd q(m.num_dofs());
  for (int d = 0; d < m.num_dofs(); ++d) {
    std::uniform_real_distribution<double> u(m.link(m.dof_link(d)).lower,
                                             m.link(m.dof_link(d)).upper);
    q[d] = u(rng);
  }
  return q;
}

TEST(RobotModel, ParsesThePanda) {
  const RobotModel& m = panda_model();
  EXPECT_EQ(m.num_dofs(), panda::kDofs);
  EXPECT_GE(m.link_index(panda::kTcpLink), 0);
  EXPECT_NEAR(m.upper_limits()[3], -0.0698, 1e-12);
  EXPECT_NEAR(m.effort_limits()[6], 12, 1e-12);
  // Total mass of the moving links: the identified arm masses plus hand and fingers.
  double mass = 0;
  for (int i = 1; i < m.num_links(); ++i) mass += m.link(i).mass;
  EXPECT_NEAR(mass, 4.971 + 0.647 + 3.229 + 3.588 + 1.226 + 1.667 + 0.736 + 0.73 + 0.1, 1e-9);
}

TEST(RobotModel, ZeroPostureMatchesTheDhTable) {
  // At q = 0 the flange is at x = a4 - a5 + a7 = 0.088, z = d1 + d3 + d5 - d_flange.
  const RobotModel& m = panda_model();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dofs());
  const Pose hand = m.link_pose(Pose::Identity(), q, m.link_index(panda::kHandLink));
  EXPECT_NEAR(hand.translation().x(), 0.088, 1e-12);
  EXPECT_NEAR(hand.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(hand.translation().z(), 0.333 + 0.316 + 0.384 - 0.107, 1e-12);
  EXPECT_NEAR(hand.linear()(2, 2), -1.0, 1e-12);  // hand points down
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  const RobotModel& m = panda_model();
  std::mt19937_64 rng(3);
  const int tcp = m.link_index(panda::kTcpLink);
  Pose base = Pose::Identity();
  base.translation() << -0.65, 0.1, -0.25;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_q(rng);
    const Jacobian J = m.jacobian(base, q, tcp);
    const Jacobian Jb = m.body_jacobian(base, q, tcp);
    const Pose T0 = m.link_pose(base, q, tcp);
    const double h = 1e-6;
    for (int d = 0; d < m.num_dofs(); ++d) {
      Eigen::VectorXd qp = q, qm = q;
      qp[d] += h;
      qm[d] -= h;
      const Pose Tp = m.link_pose(base, qp, tcp), Tm = m.link_pose(base, qm, tcp);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      // World angular velocity from R' R^T.
      const Eigen::Matrix3d W = (Tp.linear() - Tm.linear()) / (2 * h) * T0.linear().transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((J.col(d).head<3>() - v).norm(), 1e-7) << "dof " << d;
      EXPECT_LT((J.col(d).tail<3>() - w).norm(), 1e-7) << "dof " << d;
      // Body Jacobian: the same velocities in the TCP frame.
      const Eigen::Matrix3d Rt = T0.linear().transpose();
      EXPECT_LT((Jb.col(d).head<3>() - Rt * v).norm(), 1e-7) << "dof " << d;
      EXPECT_LT((Jb.col(d).tail<3>() - Rt * w).norm(), 1e-7) << "dof " << d;
    }
  }
}

TEST(RobotModel, MassMatrixIsSymmetricPositiveDefinite) {
  const RobotModel& m = panda_model();
  std::mt19937_64 rng(5);
  const Eigen::MatrixXd M = m.mass_matrix(Pose::Identity(), random_q(rng));
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0);
}

// Bullet's forward dynamics of the multibody equals M^-1 (tau - C qd - g) from our model:
// the two descriptions of the arm are the same arm.
TEST(RobotModel, BulletDynamicsMatchNewtonEuler) {
  const RobotModel& m = panda_model();
  WorldSpec spec;
  spec.robot_base.translation() << -0.65, 0, -0.25;
  spec.shelf.walls = ShelfWalls{false, false, false, false};  // nothing for the arm to touch
  spec.object_pose.translation() << 0, 0, 0.5;                // falls freely, far from the arm
  std::mt19937_64 rng(11);
  Eigen::VectorXd q = panda_ready_posture();
  for (int d = 0; d < panda::kArmDofs; ++d)
    q[d] += std::uniform_real_distribution<>(-0.2, 0.2)(rng);
  q = q.cwiseMax(m.lower_limits() + Eigen::VectorXd::Constant(q.size(), 0.05))
          .cwiseMin(m.upper_limits() - Eigen::VectorXd::Constant(q.size(), 0.05));
  q[panda::kFingerDof0] = q[panda::kFingerDof1] = 0.02;
  spec.q = q;
  World world(spec);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.num_dofs());
  Eigen::VectorXd tau(m.num_dofs());
  for (int d = 0; d < m.num_dofs(); ++d) tau[d] = std::uniform_real_distribution<>(-2, 2)(rng);
  world.set_joint_torques(tau);
  world.step();
  const double dt = world.options().dt;
  const Eigen::VectorXd qdd_bullet = world.qd() / dt;
  const Eigen::VectorXd g =
      m.inverse_dynamics(spec.robot_base, q, zero, zero, world.options().gravity);
  const Eigen::VectorXd qdd_model = m.mass_matrix(spec.robot_base, q).ldlt().solve(tau - g);
  EXPECT_LT((qdd_bullet - qdd_model).norm(), 1e-6 * (1 + qdd_model.norm()))
      << "bullet " << qdd_bullet.transpose() << "\nmodel  " << qdd_model.transpose();
  // And the TCP from our kinematics sits where Bullet put the hand: checked through the F/T
  // frame elsewhere; here the state advanced by semi-implicit Euler.
  EXPECT_LT((world.q() - (q + world.qd() * dt)).norm(), 1e-12);
}

}  // namespace
}  // namespace shelfplan
