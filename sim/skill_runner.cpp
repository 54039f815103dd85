#include "sim/skill_runner.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "geometry/input_error.h"
#include "sim/panda.h"

namespace shelfplan {

// The options a caller can get wrong from user input; written as !(in range) so NaN fails too.
// Out-of-range values used to surface as NaN poses deep inside synthesis (an internal error) or
// as a modulo by zero (synthesis_period 0).
void SkillRunner::check_options(const SkillOptions& o) {
  if (!(o.pose_noise_position >= 0 && o.pose_noise_position <= kMaxPoseNoisePosition))
    throw InputError("", 0, 0, "pose_noise_position",
                     "must be in [0, " + std::to_string(kMaxPoseNoisePosition) + "] m");
  if (!(o.pose_noise_rotation >= 0 && o.pose_noise_rotation <= kMaxPoseNoiseRotation))
    throw InputError("", 0, 0, "pose_noise_rotation",
                     "must be in [0, " + std::to_string(kMaxPoseNoiseRotation) + "] rad");
  if (o.synthesis_period < 1) throw InputError("", 0, 0, "synthesis_period", "must be >= 1");
  if (!(o.topple_follow_fraction > 0 && o.topple_follow_fraction <= 1))
    throw InputError("", 0, 0, "topple_follow_fraction", "must be in (0, 1]");
  if (!(o.topple_rotation_stiffness >= 0))
    throw InputError("", 0, 0, "topple_rotation_stiffness", "must be >= 0 N m/rad");
  if (!(o.pose_estimator_period >= 0))
    throw InputError("", 0, 0, "pose_estimator_period", "must be >= 0");
  if (!(o.closed_finger_lock_force >= 0 && std::isfinite(o.closed_finger_lock_force)))
    throw InputError("", 0, 0, "closed_finger_lock_force", "must be finite and >= 0 N");
}

SkillRunner::SkillRunner(World& world, const SkillOptions& options, Outcome* outcome,
                         ExecutionLog* log)
    : world_(world),
      options_(options),
      outcome_(outcome),
      log_(log),
      cartesian_(world.model(), world.spec().robot_base, world.tcp_link(), panda::kArmDofs,
                 options.cartesian),
      joint_(world.model(), world.spec().robot_base, panda::kArmDofs, options.joint),
      checker_(world.model(), world.spec().robot_base, world.spec().shelf, world.spec().object,
               world.object_pose()),
      noise_state_(options.noise_seed) {
  check_options(options);
  cartesian_.reset(world.tcp_pose(), world.q());
  fingers_.mode = FingerCommand::Mode::kPosition;
  fingers_.position = world.q()[panda::kFingerDof0];
  if (options.closed_finger_force > 0 && fingers_.position <= options.closed_finger_width) {
    fingers_.mode = FingerCommand::Mode::kForce;
    fingers_.force = options.closed_finger_force;
  }
  cartesian_.set_fingers(fingers_);
  joint_.set_fingers(fingers_);
  update_finger_lock();
}

// Locked only while commanded shut in position mode and actually shut: a closing hand must be
// free to close, a squeeze (a grasp) pushes against the object, not against the lock. Set from
// this skill's options (in the constructor too, so a lock left by an earlier skill on the same
// world does not outlive it); stepped only when the option is on.
void SkillRunner::update_finger_lock() {
  const double lock = options_.closed_finger_lock_force;
  const Eigen::VectorXd& q = world_.q();
  const double w = options_.closed_finger_width;
  const bool shut = lock > 0 && fingers_.mode == FingerCommand::Mode::kPosition &&
                    fingers_.position <= w && q[panda::kFingerDof0] <= w &&
                    q[panda::kFingerDof0 + 1] <= w;
  world_.set_finger_lock(shut ? lock : 0);
}

void SkillRunner::set_fingers(const FingerCommand& f) {
  fingers_ = f;
  cartesian_.set_fingers(f);
  joint_.set_fingers(f);
}

void SkillRunner::fault(Fault f, const std::string& message) {
  if (!record_faults_) return;
  if (!outcome_->has_fault(f)) outcome_->faults.push_back(f);
  if (outcome_->status != ExecutionStatus::kFault) {
    outcome_->status = ExecutionStatus::kFault;
    outcome_->message = phase_ + ": " + message;
  }
}

bool SkillRunner::check_faults(bool saturated) {
  const World& w = world_;
  const ContactSummary& c = w.contacts();
  char buf[160];
  if (c.robot_shelf_force > options_.shelf_force_limit ||
      c.robot_shelf_depth > options_.shelf_depth_limit) {
    std::snprintf(buf, sizeof buf, "%s touches the shelf (%.1f N, %.1f mm)",
                  c.robot_shelf_link.c_str(), c.robot_shelf_force, 1e3 * c.robot_shelf_depth);
    fault(Fault::kRobotShelfCollision, buf);
  }
  const RobotModel& m = w.model();
  for (int d = 0; d < panda::kArmDofs; ++d) {
    const RobotLink& l = m.link(m.dof_link(d));
    if (w.q()[d] < l.lower + options_.joint_limit_margin ||
        w.q()[d] > l.upper - options_.joint_limit_margin) {
      std::snprintf(buf, sizeof buf, "%s at its limit (%.3f rad)", l.joint_name.c_str(), w.q()[d]);
      fault(Fault::kJointLimit, buf);
      break;
    }
  }
  if (saturated) {
    if (saturated_since_ < 0) saturated_since_ = w.time();
    if (w.time() - saturated_since_ >= options_.torque_saturation_time)
      fault(Fault::kTorqueLimit, "joint torques clipped at their limits");
  } else {
    saturated_since_ = -1;
  }
  const Eigen::Vector3d p = w.object_pose().translation();
  const Shelf& s = w.spec().shelf;
  if (p.z() < -0.02 || std::abs(p.x()) > s.depth() / 2 + 0.01 ||
      std::abs(p.y()) > s.width() / 2 + 0.01)
    fault(Fault::kObjectOffShelf, "the object left the shelf floor");
  return !record_faults_ || !faulted();
}

void SkillRunner::log_row(const Eigen::VectorXd& tau, bool cartesian) {
  if (!log_ || options_.log_period <= 0 || world_.steps() % options_.log_period != 0) return;
  LogRow r;
  r.t = world_.time();
  r.phase = phase_;
  r.object = world_.object_pose();
  r.tcp = world_.tcp_pose();
  r.target = cartesian_.target();
  r.ft = world_.ft_filtered();
  r.q = world_.q();
  r.tau = tau;
  r.hand_object_force = world_.contacts().hand_object_force;
  r.robot_shelf_force = world_.contacts().robot_shelf_force;
  r.cartesian = cartesian;
  r.wrench_measured = -world_.ft_filtered();
  if (cartesian) {
    const HandCommand& c = cartesian_.command();
    r.n_f = static_cast<int>(c.T_f.rows());
    r.T.topRows(r.n_f) = c.T_f;
    r.T.bottomRows(6 - r.n_f) = c.T_v;
    r.eta.head(r.n_f) = c.eta_f;
    r.eta.tail(6 - r.n_f) = c.eta_v;
    r.wrench_commanded = info_.wrench;
  }
  log_->rows.push_back(std::move(r));
}

bool SkillRunner::step(const Eigen::VectorXd& tau, bool saturated) {
  return step_impl(tau, saturated, false);
}

bool SkillRunner::step_impl(const Eigen::VectorXd& tau, bool saturated, bool cartesian) {
  if (options_.closed_finger_lock_force > 0) update_finger_lock();
  world_.set_joint_torques(tau);
  world_.step();
  ++outcome_->steps;
  log_row(tau, cartesian);
  if (hook_) hook_();
  return check_faults(saturated);
}

bool SkillRunner::cartesian_step() {
  const Eigen::VectorXd tau =
      cartesian_.torques(world_.q(), world_.qd(), world_.options().dt, &info_);
  return step_impl(tau, info_.saturated, true);
}

bool SkillRunner::hold(double seconds) {
  cartesian_.set_command(HandCommand::hold());
  const long n = std::lround(seconds / world_.options().dt);
  for (long k = 0; k < n; ++k)
    if (!cartesian_step()) return false;
  return true;
}

bool SkillRunner::move_line(const Pose& goal, double speed, double settle) {
  cartesian_.set_command(HandCommand::hold());
  const Pose start = cartesian_.target();
  const double dist = (goal.translation() - start.translation()).norm();
  const double ang = rotation_angle(start.linear().transpose() * goal.linear());
  const double duration = std::max({dist / speed, ang / 0.5, 0.05});
  const long n = std::lround(duration / world_.options().dt);
  const Eigen::Quaterniond q0(start.linear()), q1(goal.linear());
  for (long k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const double smooth = s * s * (3 - 2 * s);
    Pose T = Pose::Identity();
    T.translation() = start.translation() + smooth * (goal.translation() - start.translation());
    T.linear() = q0.slerp(smooth, q1).toRotationMatrix();
    cartesian_.set_target(T);
    if (!cartesian_step()) return false;
  }
  cartesian_.set_target(goal);
  return hold(settle);
}

bool SkillRunner::move_joints(const Eigen::VectorXd& q_goal) {
  const Eigen::VectorXd q0 = world_.q();
  const int na = panda::kArmDofs;
  const double span = (q_goal.head(na) - q0.head(na)).cwiseAbs().maxCoeff();
  // Minimum jerk: peak speed 1.875 span / T.
  const double T = std::max(0.3, 1.875 * span / options_.joint_speed);
  const double dt = world_.options().dt;
  const long n = std::lround(T / dt);
  const int nd = world_.num_dofs();
  for (long k = 1; k <= n + 200; ++k) {
    const double s = std::min(1.0, static_cast<double>(k) / n);
    const double p = s * s * s * (10 - 15 * s + 6 * s * s);
    const double v = k <= n ? (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T : 0;
    const double a = k <= n ? (60 * s - 180 * s * s + 120 * s * s * s) / (T * T) : 0;
    Eigen::VectorXd qd_des = Eigen::VectorXd::Zero(nd), qdd_des = Eigen::VectorXd::Zero(nd);
    Eigen::VectorXd q_des = world_.q();
    q_des.head(na) = q0.head(na) + p * (q_goal.head(na) - q0.head(na));
    qd_des.head(na) = v * (q_goal.head(na) - q0.head(na));
    qdd_des.head(na) = a * (q_goal.head(na) - q0.head(na));
    bool sat = false;
    const Eigen::VectorXd tau =
        joint_.torques(world_.q(), world_.qd(), q_des, qd_des, qdd_des, &sat);
    if (!step(tau, sat)) return false;
  }
  cartesian_.reset(world_.tcp_pose(), q_goal);
  return true;
}

bool SkillRunner::follow_waypoints(const std::vector<Eigen::VectorXd>& wps, double tcp_speed) {
  if (wps.size() < 2) return true;
  const double dt = world_.options().dt;
  const int na = panda::kArmDofs, nd = world_.num_dofs();
  const RobotModel& m = world_.model();
  const Pose& base = world_.spec().robot_base;
  for (size_t i = 0; i + 1 < wps.size(); ++i) {
    const double len = (m.link_pose(base, wps[i + 1], world_.tcp_link()).translation() -
                        m.link_pose(base, wps[i], world_.tcp_link()).translation())
                           .norm();
    const double T = std::max(len / tcp_speed, 0.02);
    const long n = std::max(1L, std::lround(T / dt));
    const Eigen::VectorXd vel = (wps[i + 1] - wps[i]) / T;
    for (long k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      Eigen::VectorXd q_des = world_.q(), qd_des = Eigen::VectorXd::Zero(nd);
      q_des.head(na) = wps[i].head(na) + s * (wps[i + 1].head(na) - wps[i].head(na));
      qd_des.head(na) = vel.head(na);
      bool sat = false;
      const Eigen::VectorXd tau =
          joint_.torques(world_.q(), world_.qd(), q_des, qd_des, Eigen::VectorXd::Zero(nd), &sat);
      if (!step(tau, sat)) return false;
    }
  }
  // Settle on the last waypoint.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nd);
  for (int k = 0; k < 150; ++k) {
    Eigen::VectorXd q_des = world_.q();
    q_des.head(na) = wps.back().head(na);
    bool sat = false;
    const Eigen::VectorXd tau = joint_.torques(world_.q(), world_.qd(), q_des, zero, zero, &sat);
    if (!step(tau, sat)) return false;
  }
  cartesian_.reset(m.link_pose(base, wps.back(), world_.tcp_link()), wps.back());
  return true;
}

bool SkillRunner::transit(const ApproachPlan& plan) {
  if (!options_.teleport_transit) {
    set_phase("move");
    if (!move_joints(plan.entry)) return false;
    set_phase("enter");
    return follow_waypoints(plan.line, options_.cartesian_speed);
  }
  set_phase("transit");
  const Eigen::VectorXd& goal = plan.line.empty() ? plan.entry : plan.line.back();
  Eigen::VectorXd q = world_.q();
  q.head(panda::kArmDofs) = goal.head(panda::kArmDofs);
  world_.set_robot_configuration(q);
  // The one-waypoint line settles on its goal under the joint controller, as the full line's
  // last waypoint does (gravity sag, the fingers' spring).
  return follow_waypoints({goal, goal}, options_.cartesian_speed);
}

std::optional<ApproachPlan> SkillRunner::plan_approach(const std::vector<Pose>& goals,
                                                       bool include_object, double fingers,
                                                       std::string* why) {
  checker_.set_object_pose(world_.object_pose());
  return plan_tcp_approach(planning_scene(world_), checker_, goals, include_object, fingers,
                           options_, options_.entry_clearance, why);
}

Pose SkillRunner::estimate_object_pose() {
  if (options_.pose_estimator) {
    const double t = world_.time();
    if (last_estimate_time_ < 0 || t - last_estimate_time_ >= options_.pose_estimator_period) {
      last_estimate_ = options_.pose_estimator(world_);
      last_estimate_time_ = t;
      ++estimator_calls_;
    }
    return last_estimate_;
  }
  Pose T = world_.object_pose();
  if (options_.pose_noise_position <= 0 && options_.pose_noise_rotation <= 0) return T;
  std::mt19937_64 rng(noise_state_++);
  std::normal_distribution<double> n(0, 1);
  Eigen::Vector3d dp(n(rng), n(rng), n(rng)), dr(n(rng), n(rng), n(rng));
  T.translation() += options_.pose_noise_position * dp;
  dr *= options_.pose_noise_rotation;
  if (dr.norm() > 0)
    T.linear() = Eigen::AngleAxisd(dr.norm(), dr.normalized()).toRotationMatrix() * T.linear();
  return T;
}

void SkillRunner::finish(double retreat_distance) {
  // After a fault the run is labelled already; the retreat and the wait only make the reached
  // pose one where the object rests, so they record nothing more.
  const bool was_faulted = faulted();
  record_faults_ = !was_faulted;
  if (retreat_distance > 0) {
    phase_ = "brake";
    brake_hand();
    phase_ = "retreat";
    Pose back = world_.tcp_pose();
    back.translation() -= retreat_distance * back.linear().col(2);
    cartesian_.reset(world_.tcp_pose(), world_.q());
    move_line(back, options_.cartesian_speed, 0.0);
  }
  phase_ = "settle";
  // Nothing moved yet (e.g. no approach): the world was never stepped, read it as it is.
  if (outcome_->steps > 0) wait_for_rest();
  record_faults_ = true;
}

void SkillRunner::brake_hand() {
  // Hold the pose the hand has now (no force, no commanded velocity) until it is at rest: the
  // impedance stops it within a few mm instead of the retreat's straight line starting from a
  // hand that still moves with the push.
  cartesian_.reset(world_.tcp_pose(), world_.q());
  const double dt = world_.options().dt;
  const long cap = std::lround(options_.brake_time_limit / dt);
  for (long k = 0; k < cap; ++k) {
    if (world_.tcp_twist().head<3>().norm() < options_.brake_speed && k > 0) break;
    if (!cartesian_step() && record_faults_) break;
  }
}

void SkillRunner::wait_for_rest() {
  const double dt = world_.options().dt;
  const double t0 = world_.time();
  const long window = std::max(1L, std::lround(options_.rest_window / dt));
  const long cap = std::lround(options_.rest_time_limit / dt);
  cartesian_.set_command(HandCommand::hold());
  long still = 0, k = 0;
  auto speeds = [&]() {
    outcome_->final_speed = world_.object_linear_velocity().norm();
    outcome_->final_angular_speed = world_.object_angular_velocity().norm();
    return outcome_->final_speed < options_.rest_speed &&
           outcome_->final_angular_speed < options_.rest_angular_speed;
  };
  for (; k < cap; ++k) {
    still = speeds() ? still + 1 : 0;
    if (still >= window) break;
    // A fault while waiting (e.g. the object falls off the shelf) ends the wait for a run
    // without one; after a fault nothing is recorded and the wait goes on.
    if (!cartesian_step() && record_faults_) break;
  }
  outcome_->settle_time_s = world_.time() - t0;
  outcome_->settle_capped = k >= cap && !speeds();
}

}  // namespace shelfplan
