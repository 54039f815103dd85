// World physics, compensation, control and save/restore.
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/controller.h"
#include "sim/panda.h"
#include "sim/standard_scenes.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

WorldSpec box_world() { return push_box_world_spec(); }

TEST(World, GravityCompensationHoldsPosture) {
  World w(box_world());
  const RobotModel& m = w.model();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.num_dofs());
  const Pose start = w.tcp_pose();
  for (int k = 0; k < 2000; ++k) {  // 2 s
    w.set_joint_torques(
        m.inverse_dynamics(w.spec().robot_base, w.q(), w.qd(), zero, w.options().gravity));
    w.step();
  }
  EXPECT_LT((w.tcp_pose().translation() - start.translation()).norm(), 1e-3);
  // Without compensation the arm falls: the test can fail.
  World fall(box_world());
  for (int k = 0; k < 200; ++k) fall.step();
  EXPECT_GT((fall.tcp_pose().translation() - start.translation()).norm(), 1e-2);
}

TEST(World, ObjectRestsOnTheFloor) {
  World w(box_world());
  for (int k = 0; k < 500; ++k) w.step();
  EXPECT_NEAR(w.object_pose().translation().z(), 0.04, 2e-3);
  EXPECT_LT(w.object_linear_velocity().norm(), 1e-3);
  EXPECT_NEAR(w.contacts().object_shelf_force, 0.3 * 9.81, 0.05 * 0.3 * 9.81);
}

TEST(World, CartesianControllerTracksAVelocity) {
  World w(box_world());
  CartesianController c(w.model(), w.spec().robot_base, w.tcp_link(), panda::kArmDofs);
  c.reset(w.tcp_pose(), w.q());
  Vector6d v = Vector6d::Zero();
  v[0] = 0.05;  // 5 cm/s along the TCP's x
  c.set_command(HandCommand::velocity(v));
  const Pose start = w.tcp_pose();
  for (int k = 0; k < 1000; ++k) {
    w.set_joint_torques(c.torques(w.q(), w.qd(), w.options().dt));
    w.step();
  }
  const Eigen::Vector3d moved =
      start.linear().transpose() * (w.tcp_pose().translation() - start.translation());
  EXPECT_NEAR(moved.x(), 0.05, 0.006);  // lag D v / S_v = 1.7 mm plus transient
  EXPECT_LT(std::abs(moved.y()) + std::abs(moved.z()), 0.01);
}

TEST(World, RestoreGivesBackTheSameStateBitForBit) {
  World w(box_world());
  CartesianController c(w.model(), w.spec().robot_base, w.tcp_link(), panda::kArmDofs);
  c.reset(w.tcp_pose(), w.q());
  Vector6d v = Vector6d::Zero();
  v[2] = 0.03;
  c.set_command(HandCommand::velocity(v));
  auto run = [&](int n) {
    for (int k = 0; k < n; ++k) {
      w.set_joint_torques(c.torques(w.q(), w.qd(), w.options().dt));
      w.step();
    }
  };
  run(300);
  const Pose target = c.target();
  const WorldState saved = w.save();
  run(700);
  const WorldState a = w.save();
  w.restore(saved);
  EXPECT_TRUE(w.save() == saved);
  c.set_target(target);
  run(700);
  const WorldState b = w.save();
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.object_pose.matrix(), b.object_pose.matrix());
  EXPECT_FALSE(a == saved);  // the run did change the state
}

// Gravity held, plus `open` N pushing each finger open; returns the fingers' largest opening.
double finger_opening_under(World& w, double open, int steps) {
  const RobotModel& m = w.model();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.num_dofs());
  double widest = 0;
  for (int k = 0; k < steps; ++k) {
    Eigen::VectorXd tau =
        m.inverse_dynamics(w.spec().robot_base, w.q(), w.qd(), zero, w.options().gravity);
    tau[panda::kFingerDof0] += open;
    tau[panda::kFingerDof0 + 1] += open;
    w.set_joint_torques(tau);
    w.step();
    widest = std::max({widest, w.q()[panda::kFingerDof0], w.q()[panda::kFingerDof0 + 1]});
  }
  return widest;
}

TEST(World, ALockedFingerGivesWayOnlyAboveItsLockForce) {
  World free_hand(box_world()), locked(box_world()), overloaded(box_world());
  locked.set_finger_lock(30);
  overloaded.set_finger_lock(30);
  EXPECT_GT(finger_opening_under(free_hand, 10, 200), 0.01);  // unlocked: 10 N opens it
  EXPECT_LT(finger_opening_under(locked, 10, 200), 1e-5);
  EXPECT_GT(finger_opening_under(overloaded, 60, 200), 0.01);
  // A setting that save/restore keep, and 0 releases.
  const WorldState s = locked.save();
  locked.restore(s);
  EXPECT_EQ(locked.finger_lock(), 30);
  locked.set_finger_lock(0);
  EXPECT_GT(finger_opening_under(locked, 10, 200), 0.01);
  EXPECT_THROW(locked.set_finger_lock(-1), std::invalid_argument);
}

}  // namespace
}  // namespace shelfplan
