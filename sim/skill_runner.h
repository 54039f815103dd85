#pragma once
// The machinery every skill execution shares: stepping the world under a controller while
// watching for faults, logging, joint and straight-line moves, and planning collision-free
// approach configurations (IK + collision checks, entering the shelf through its open front).
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/collision_checker.h"
#include "sim/controller.h"
#include "sim/motion_planning.h"
#include "sim/skill_options.h"
#include "sim/world.h"

namespace shelfplan {

class SkillRunner {
 public:
  // Throws InputError (check_options) for options no execution can run with.
  SkillRunner(World& world, const SkillOptions& options, Outcome* outcome, ExecutionLog* log);
  // Pose noise NaN, negative or above kMaxPoseNoise*, synthesis_period < 1: InputError naming
  // the field.
  static void check_options(const SkillOptions& options);

  World& world() { return world_; }
  const SkillOptions& options() const { return options_; }
  CartesianController& cartesian() { return cartesian_; }
  const CollisionChecker& checker() const { return checker_; }
  void set_phase(const std::string& phase) { phase_ = phase; }
  void set_fingers(const FingerCommand& f);
  const FingerCommand& fingers() const { return fingers_; }

  // One control step under the Cartesian controller. False when a fault stopped the skill.
  bool cartesian_step();
  // Steps with explicit torques (already limited). False on a fault.
  bool step(const Eigen::VectorXd& tau, bool saturated);
  // Cartesian hold / straight move of the target to `goal` at the Cartesian speed, then `settle`
  // seconds of holding. False on a fault.
  bool hold(double seconds);
  bool move_line(const Pose& goal, double speed, double settle);
  // Joint-space moves (joint controller): minimum-jerk to q, or through waypoints at `speed`
  // (TCP m/s between 1 cm waypoints). Leaves the Cartesian controller holding the final pose.
  bool move_joints(const Eigen::VectorXd& q);
  bool follow_waypoints(const std::vector<Eigen::VectorXd>& waypoints, double tcp_speed);
  // From wherever the arm is to the end of `plan`'s straight entry line: the joint move to the
  // entry and the line at the Cartesian speed ("move", "enter"), or with
  // SkillOptions::teleport_transit the arm set there at rest, then held briefly ("transit").
  bool transit(const ApproachPlan& plan);

  // Plans the TCP to `goal` (world) through the shelf's open front; candidates turn the hand
  // about its axis (rolls) — the first collision-free, reachable one wins. `include_object`
  // false ignores the object (grasps, whose fingers straddle it).
  // `fingers` is the finger opening (per finger) assumed for the collision checks.
  std::optional<ApproachPlan> plan_approach(const std::vector<Pose>& goals, bool include_object,
                                            double fingers, std::string* why);
  // Called after every step (e.g. grasp monitoring); may call fault().
  void set_step_hook(std::function<void()> hook) { hook_ = std::move(hook); }

  // The object pose estimate given to the synthesiser: the caller's estimator when one is
  // set (SkillOptions::pose_estimator), else truth plus the configured noise.
  Pose estimate_object_pose();
  int estimator_calls() const { return estimator_calls_; }

  void fault(Fault f, const std::string& message);
  bool faulted() const { return outcome_->status == ExecutionStatus::kFault; }
  // Ends a skill: retreats `retreat_distance` along -z_tcp (also after a fault: then no further
  // faults are recorded) and waits until the object is at rest (SkillOptions::rest_*), filling
  // the outcome's settle fields. The caller then reads the object pose.
  void finish(double retreat_distance);
  // The last Cartesian step's control information (commanded wrench, error).
  const ControlInfo& control_info() const { return info_; }

 private:
  bool check_faults(bool saturated);
  void log_row(const Eigen::VectorXd& tau, bool cartesian);
  bool step_impl(const Eigen::VectorXd& tau, bool saturated, bool cartesian);
  void brake_hand();  // SkillOptions::brake_*
  void wait_for_rest();

  void update_finger_lock();

  World& world_;
  SkillOptions options_;
  Outcome* outcome_;
  ExecutionLog* log_;
  CartesianController cartesian_;
  JointController joint_;
  CollisionChecker checker_;
  FingerCommand fingers_;
  std::string phase_ = "start";
  double saturated_since_ = -1;
  uint64_t noise_state_ = 0;
  Pose last_estimate_ = Pose::Identity();
  double last_estimate_time_ = -1;  // s; < 0: none yet
  int estimator_calls_ = 0;
  std::function<void()> hook_;
  ControlInfo info_;
  bool record_faults_ = true;
};

}  // namespace shelfplan
