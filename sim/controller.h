#pragma once
// Low-level control of the simulated Panda at the torque interface.
//
// CartesianController implements the reference's equation (3), tau = J^T (S_v e_v + S_f f_e - D v),
// as DESIGN.md reads it: an impedance about a moving target pose x_d that is integrated from the
// commanded velocity v_e = T_v^T eta_v, with stiffness only in the velocity-controlled
// directions (e_v = T_v^T T_v e), a force feed-forward f_e = T_f^T eta_f in the force-controlled
// direction, damping D on the hand twist v, plus gravity and Coriolis compensation and a weak
// null-space posture term (the arm has one redundant joint that nothing else holds). Everything
// is in the TCP (hand) frame: twists and wrenches are [linear; angular] body quantities.
//
// JointController tracks a joint-space trajectory for free motions (moves to pre-contact poses).
#include <Eigen/Core>

#include "geometry/pose.h"
#include "sim/robot_model.h"

namespace shelfplan {

// A hybrid force-velocity command in the TCP frame (optim/hfvc commands are mapped to it by the
// HFVC skill): the rows of [T_f; T_v] form an orthonormal
// basis of twist space. n_f = 0 is pure velocity control.
struct HandCommand {
  Eigen::Matrix<double, Eigen::Dynamic, 6> T_f;  // n_f x 6
  Eigen::Matrix<double, Eigen::Dynamic, 6> T_v;  // n_v x 6
  Eigen::VectorXd eta_f;                         // N (or N m), size n_f
  Eigen::VectorXd eta_v;                         // m/s (or rad/s), size n_v
  // Wrench the velocity-controlled directions are expected to supply (TCP frame, N and N m): the
  // force QP's passive reaction. Fed forward by CartesianControllerOptions::reaction_feedforward.
  Vector6d reaction = Vector6d::Zero();
  // Pure velocity control along a body twist (n_v = 6).
  static HandCommand velocity(const Vector6d& twist);
  // Hold still (zero velocity, n_v = 6).
  static HandCommand hold();
  Vector6d velocity_twist() const;  // T_v^T eta_v
  Vector6d force_wrench() const;    // T_f^T eta_f
};

struct CartesianControllerOptions {
  // Table 4 of the reference, simulation row.
  Vector6d stiffness = Vector6d::Constant(300);                       // S_v: N/m, N m/rad
  Vector6d force_gain = Vector6d::Constant(1);                        // S_f
  Vector6d damping = (Vector6d() << 10, 10, 10, 1, 1, 1).finished();  // D
  // Damp relative to the commanded velocity (D (v_e - v)) instead of D v: removes the steady
  // lag D v_e / S_v of a moving target. Off to match the reference.
  bool velocity_feedforward = false;
  // Gain on HandCommand::reaction, added to the commanded wrench. Not in the reference's eq. (3):
  // there the velocity directions supply their reaction through S_v alone, but at S_v = 300 N/m
  // and max_position_lead 5 cm that is at most 15 N, less than the floor friction under a hand
  // pressing a box with 20-30 N (top slides stalled with the target 5 cm ahead). With the
  // reaction fed forward, S_v only corrects around it. 0 = the reference's controller.
  double reaction_feedforward = 1.0;
  double nullspace_stiffness = 10;  // N m/rad towards the posture, projected out of the task
  double nullspace_damping = 1.0;   // N m s/rad
  // Joint-limit push-back, also in the null space: a joint within joint_limit_zone of a limit
  // gets joint_limit_stiffness × (how far inside the zone) away from it. The posture term alone
  // is too weak to keep the redundant joint off a limit while the hand is carried with a push
  // (joint 5 on a can push, joint 2 on an approach reached their limits: joint_limit faults).
  // Narrow and stiff: the planner keeps 0.02 rad from the limits, the fault is at 0.005 rad, so
  // the push-back acts only in between. A wide zone (0.2 rad at 50 N m/rad) acted on planned
  // paths too and its null-space torque, not dynamically consistent, shook the hand by 1 cm
  // (fingers on the floor); bench-labels, 2026-12-20: 0.2/50 and 0.1/50 left the can push on
  // joint 5's limit, 0.05/200 made it, and no case got worse.
  double joint_limit_zone = 0.05;        // rad
  double joint_limit_stiffness = 200.0;  // N m/rad
  // The target is kept at most this far from the hand, so a blocked hand does not wind up an
  // unbounded force.
  double max_position_lead = 0.05;  // m
  double max_rotation_lead = 0.3;   // rad
  bool compensate_coriolis = true;
};

struct ControlInfo {
  Vector6d error = Vector6d::Zero();   // e in the hand frame (before projection)
  Vector6d wrench = Vector6d::Zero();  // commanded hand wrench
  bool saturated = false;              // some joint torque was clipped to its limit
};

// Finger command: both fingers to a position, or squeezing with a force.
struct FingerCommand {
  enum class Mode { kPosition, kForce };
  Mode mode = Mode::kPosition;
  double position = 0;                  // m per finger (0 closed, 0.04 open)
  double force = 20;                    // N per finger, closing
  double stiffness = 300, damping = 8;  // position mode, per finger (N/m, N s/m)
  // Force mode: the Panda's fingers are coupled mechanically (one motor); two independently
  // force-controlled fingers would let a held object float along the closing axis (measured:
  // 8 mm drift in 5 s of carrying). A stiff spring on their difference couples them without
  // changing the squeeze.
  double coupling_stiffness = 1000, coupling_damping = 10;  // N/m, N s/m on (q_k - mean)
};

class CartesianController {
 public:
  CartesianController(const RobotModel& model, const Pose& base, int tcp_link, int arm_dofs,
                      const CartesianControllerOptions& options = {});
  // Holds `target` with `posture` as the null-space reference.
  void reset(const Pose& target, const Eigen::VectorXd& posture);
  void set_command(const HandCommand& command) { command_ = command; }
  void set_fingers(const FingerCommand& fingers) { fingers_ = fingers; }
  const HandCommand& command() const { return command_; }
  const Pose& target() const { return target_; }
  void set_target(const Pose& target) { target_ = target; }
  const CartesianControllerOptions& options() const { return options_; }
  CartesianControllerOptions& mutable_options() { return options_; }

  // Torques for the state (q, qd) (all dofs, fingers included, limits applied); advances the
  // target by dt along the commanded velocity.
  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double dt,
                          ControlInfo* info = nullptr);

 private:
  const RobotModel& model_;
  Pose base_;
  int tcp_, arm_dofs_;
  CartesianControllerOptions options_;
  Pose target_ = Pose::Identity();
  Eigen::VectorXd posture_;
  HandCommand command_;
  FingerCommand fingers_;
};

// Finger torques (added to a controller's arm torques).
void apply_finger_command(const FingerCommand& f, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd, int first_finger_dof, int num_fingers,
                          Eigen::VectorXd* tau);

// Joint-space tracking for free motion (computed torque): tau = ID(q, qd, qdd_d) +
// M(q) (w^2 (q_d - q) + 2 w (qd_d - qd)), a critically damped error response at w = `bandwidth`
// (rad/s) for every joint, light wrist and heavy shoulder alike, also where joints couple
// strongly (per-joint gains from M's diagonal went unstable with joints 1 and 3 nearly aligned).
struct JointControllerOptions {
  double bandwidth = 30;  // rad/s
};

class JointController {
 public:
  JointController(const RobotModel& model, const Pose& base, int arm_dofs,
                  const JointControllerOptions& options = {});
  void set_fingers(const FingerCommand& fingers) { fingers_ = fingers; }
  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& q_des, const Eigen::VectorXd& qd_des,
                          const Eigen::VectorXd& qdd_des, bool* saturated = nullptr);

 private:
  const RobotModel& model_;
  Pose base_;
  int arm_dofs_;
  JointControllerOptions options_;
  FingerCommand fingers_;
};

// Clips tau to the model's effort limits; returns true when something was clipped.
bool clip_torques(const RobotModel& model, Eigen::VectorXd* tau);

}  // namespace shelfplan
