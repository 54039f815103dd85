#pragma once
// The simulated world: the shelf's slabs, one object and the torque-controlled Panda in Bullet
// (double precision), stepped at a fixed rate. Bullet stays behind a pimpl so that including this
// header costs nothing.
//
// Save/restore: save() returns every piece of state that evolves (time, joint positions and
// velocities, object pose and velocity, F/T filter); restore() rebuilds the Bullet world from
// scratch and sets that state. Bullet keeps contact caches (warm-started impulses) that a state
// copy cannot carry, so save() rebuilds too: from the moment of a save, the live world and every
// later restore of that snapshot step bit for bit identically.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/scene.h"
#include "geometry/shelf.h"
#include "sim/robot_model.h"

namespace shelfplan {

struct WorldOptions {
  double dt = 1e-3;  // s, fixed step (1 kHz, the rate of the Franka's torque interface)
  Eigen::Vector3d gravity{0, 0, -9.81};
  // Sequential-impulse iterations per step. 10 (Bullet's default) lets a pushed box jitter and
  // creep; docs/sim.md has the measurement behind this value.
  int solver_iterations = 50;
  // Stop the iterations early once the solver's least-squares residual is below this (0 =
  // always all of them). Off: 1e-12 made bench-sim ~15 % faster but 2 of its 5 front pushes
  // then missed the preconditions that all 5 meet with full iterations (docs/sim.md).
  double solver_residual_threshold = 0;
  double erp = 0.2;                 // contact position correction
  double collision_margin = 0.001;  // m, convex margin of boxes and cylinders
  // Friction coefficients by contact pair (the object-shelf value is ObjectSpec::friction).
  double finger_friction = 1.0;  // finger-object: rubber-coated extensions (Plasti Dip)
  double robot_friction = 0.3;   // any other robot contact
  // Rolling and spinning friction of cylinders (m: resisting torque = coefficient * normal force).
  double cylinder_rolling_friction = 0.0005;
  double cylinder_spinning_friction = 0.002;
  // Torsional friction of a finger pad on the object (m: resisting torque = coefficient · normal
  // force). It must match what HFVC synthesis assumes of the hand, a pad of
  // SkillOptions::hand_patch_radius (5 mm) at the pad friction 1.0, i.e. ~0.005: at 0.002 a top
  // slide pressing off the object's centre turned the object about the finger instead of dragging
  // it (a lying sugar box turned 27° while the hand slid 7 cm; docs/sim.md, 2026-12-21).
  double finger_spinning_friction = 0.005;
  double ft_cutoff_hz = 30;  // first-order low-pass of the force-torque reading
  std::string urdf_path;     // "" = the default Panda (sim/urdf/panda.urdf)
};

// What to build.
struct WorldSpec {
  Shelf shelf;
  ObjectSpec object;
  Pose object_pose = Pose::Identity();
  Pose robot_base = Pose::Identity();  // world pose of the robot's root link
  Eigen::VectorXd q;                   // initial joint positions (empty: the ready posture)
};

// Everything that evolves, for save/restore. Compared bit for bit by tests.
struct WorldState {
  double time = 0;
  uint64_t steps = 0;
  Eigen::VectorXd q, qd;
  Pose object_pose = Pose::Identity();
  Eigen::Vector3d object_linear_velocity = Eigen::Vector3d::Zero();   // world frame
  Eigen::Vector3d object_angular_velocity = Eigen::Vector3d::Zero();  // world frame
  Vector6d ft_filtered = Vector6d::Zero();
  bool operator==(const WorldState& o) const;
};

// Contacts of the last step, summarised (forces = impulses / dt, in newtons).
struct ContactSummary {
  double robot_shelf_force = 0;  // largest normal force between any robot link and the shelf
  double robot_shelf_depth = 0;  // deepest penetration robot-shelf (m, >= 0)
  std::string robot_shelf_link;  // which link (for messages)
  double hand_object_force = 0;  // total normal force between hand/fingers and the object
  // Normal-force-weighted mean of those contacts' points on the object (world; 0 when none).
  Eigen::Vector3d hand_object_point = Eigen::Vector3d::Zero();
  double left_finger_object_force = 0, right_finger_object_force = 0;
  double arm_object_force = 0;    // object touched by a link other than hand/fingers
  double object_shelf_force = 0;  // total normal force object-shelf
  int object_shelf_points = 0;
};

class World {
 public:
  World(const WorldSpec& spec, const WorldOptions& options = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const RobotModel& model() const;
  const WorldSpec& spec() const;
  const WorldOptions& options() const;
  int num_dofs() const;
  int tcp_link() const;  // model index of panda_tcp

  // Joint forces for the next step (size num_dofs); cleared after the step.
  void set_joint_torques(const Eigen::VectorXd& tau);
  void step();

  double time() const;
  uint64_t steps() const;
  const Eigen::VectorXd& q() const;
  const Eigen::VectorXd& qd() const;
  Pose link_pose(int link) const;  // from the model's kinematics at the current q
  Pose tcp_pose() const;
  // Body twist [v; w] of the TCP, in the TCP frame.
  Vector6d tcp_twist() const;
  Pose object_pose() const;
  Eigen::Vector3d object_linear_velocity() const;
  Eigen::Vector3d object_angular_velocity() const;

  // Emulated wrist force-torque sensor: the wrench [f; m] the environment exerts on the hand
  // and fingers, about the TCP and in the TCP frame, summed from the contact impulses of the
  // last step. Raw and low-pass filtered.
  const Vector6d& ft_raw() const;
  const Vector6d& ft_filtered() const;
  const ContactSummary& contacts() const;

  WorldState save();
  void restore(const WorldState& state);

  // Holds the finger joints still unless a load above max_force (N per finger) back-drives them,
  // as the Panda hand's self-locking spindle does; 0 releases them to their joint torques. A
  // setting, like the torques, not part of WorldState: save/restore keep it.
  void set_finger_lock(double max_force);
  double finger_lock() const;

  // Teleports the robot (zero velocity) without stepping, e.g. to start at an IK solution.
  void set_robot_configuration(const Eigen::VectorXd& q);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shelfplan
