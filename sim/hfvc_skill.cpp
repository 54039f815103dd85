#include "sim/hfvc_skill.h"

#include <Eigen/QR>
#include <chrono>

#include "geometry/cpu_clock.h"
#include "sim/hfvc_approach.h"
#include "sim/hfvc_skill_problem.h"
#include "sim/panda.h"
#include "sim/skill_runner.h"

namespace shelfplan {

HandCommand hand_command_from_hfvc(const HfvcCommand& c, const Pose& tcp_pose) {
  // X = tcp_T_H maps twists of H to the TCP frame (adjoint) and wrenches of H to the TCP frame
  // through the transposed inverse adjoint.
  const Pose X = tcp_pose.inverse() * c.hand_frame;
  const Matrix6d Ad = adjoint(X);
  const Matrix6d Ad_inv_T = adjoint(X.inverse()).transpose();
  HandCommand h;
  const Vector6d v_H = c.n_v > 0 ? Vector6d(c.T_v().transpose() * c.eta_v) : Vector6d::Zero();
  const Vector6d v_tcp = Ad * v_H;
  // Velocity directions in the TCP frame, re-orthonormalised; the force directions are their
  // orthogonal complement.
  const Eigen::MatrixXd V = Ad * c.T_v().transpose();  // 6 x n_v
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(V);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(6, 6);
  h.T_v = Q.leftCols(c.n_v).transpose();
  h.T_f = Q.rightCols(6 - c.n_v).transpose();
  h.eta_v = h.T_v * v_tcp;
  if (c.n_f > 0) {
    const Vector6d f_H = c.T_f().transpose() * c.eta_f;
    h.eta_f = h.T_f * (Ad_inv_T * f_H);
  } else {
    h.eta_f.resize(0);
  }
  if (c.n_v > 0 && c.reaction_v.size() == c.n_v)
    h.reaction = Ad_inv_T * (c.T_v().transpose() * c.reaction_v);
  return h;
}

double assumed_hand_friction(double finger_friction, double env_friction, double factor) {
  const double mu = factor * finger_friction;
  // A top slide drags the object by hand friction against floor friction: told no more than the
  // floor's, the force QP has no solution although the pads could do it. Then keep the same
  // fraction of the pads' surplus over the floor instead.
  if (mu <= env_friction && finger_friction > env_friction)
    return env_friction + factor * (finger_friction - env_friction);
  return mu;
}

namespace {

// Whether the command is established without the object having moved (sim/skill_options.h,
// establish_*): the hand presses with the commanded force and pushes as hard as the
// controller lets it along the velocity directions.
bool command_established(const HandCommand& full, const ControlInfo& info, const Vector6d& ft,
                         const CartesianControllerOptions& c, const SkillOptions& o) {
  // Force-controlled directions: the hand presses with (most of) the commanded force.
  if (full.T_f.rows() > 0) {
    const double want = full.eta_f.norm();
    // ft is what the environment exerts on the hand; the hand applies its negative.
    const Eigen::VectorXd have = full.T_f * (-ft);
    if (want > 1e-9 && have.dot(full.eta_f) / want < o.establish_force_fraction * want)
      return false;
  }
  // Velocity-controlled directions: the target leads the hand by most of the controller's
  // bound, so the hand pushes as hard as it will (an object that has not moved by then is
  // stuck, not slow).
  return info.error.head<3>().norm() >= o.establish_lead_fraction * c.max_position_lead ||
         info.error.tail<3>().norm() >= o.establish_lead_fraction * c.max_rotation_lead;
}

}  // namespace

Outcome execute_hfvc(World& world, const HfvcParameter& p, const SkillOptions& o,
                     ExecutionLog* log) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  const double t0 = world.time();
  Outcome out;
  out.start_pose = world.object_pose();
  out.subgoal = p.subgoal;
  SkillRunner run(world, o, &out, log);
  const double dt = world.options().dt;

  auto done = [&]() {
    run.finish(out.contact_time_s >= 0 ? o.retreat_distance : 0.0);
    evaluate_outcome(world.spec().object.primitive, world.object_pose(), o.thresholds, &out);
    out.sim_time_s = world.time() - t0;
    out.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    out.cpu_time_s = process_cpu_seconds() - cpu0;
    return out;
  };

  // 1. Everything that can be decided before moving: the synthesis at the start pose, then the
  // hand's way to the pre-contact pose and through the whole motion (sim/hfvc_approach.h).
  run.set_phase("plan");
  const Pose start_estimate = run.estimate_object_pose();
  const HfvcProblem problem = hfvc_skill_problem(world, p, o, start_estimate);
  if (o.topple_rotation_stiffness > 0 && hfvc_is_topple(start_estimate, p.subgoal))
    run.cartesian().mutable_options().stiffness.tail<3>().setConstant(o.topple_rotation_stiffness);
  HfvcSynthesizer synth(problem, hfvc_skill_synthesis_options(problem, o));
  auto arrived = [&](const Pose& est) {
    return (est.translation() - p.subgoal.translation()).norm() < o.arrived_position &&
           rotation_angle(est.linear().transpose() * p.subgoal.linear()) < o.arrived_rotation;
  };
  {
    const auto s0 = std::chrono::steady_clock::now();
    HfvcCommand first = synth.synthesize(problem.current);
    refuse_press_above_cap(o, &first);
    out.synthesis_time_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    ++out.syntheses;
    if (!first.ok()) {
      ++out.synthesis_failures;
      if (arrived(problem.current)) {
        out.status = ExecutionStatus::kCompleted;
        out.message = "already at the subgoal (synthesis: " + first.message + ")";
      } else if (first.status == HfvcStatus::kUnreachable) {
        // A contact on a face pressed against the shelf: no hand gets there, as for any other
        // contact without an approach (the label data counts it so, not as a fault).
        out.status = ExecutionStatus::kNoApproach;
        out.message = "no approach: " + first.message;
      } else {
        run.fault(Fault::kSynthesisFailed, "HFVC synthesis at the start pose: " + first.message);
      }
      return done();
    }
  }
  const HfvcApproach approach = HfvcApproachPlanner(planning_scene(world), o).plan(p);
  if (!approach.feasible) {
    out.status = ExecutionStatus::kNoApproach;
    out.message = "no collision-free pre-contact pose: " + approach.message;
    return done();
  }
  const ApproachPlan& plan = approach.plan;
  if (!run.transit(plan)) return done();

  // 2. Approach along -normal until the F/T reading shows contact.
  run.set_phase("approach");
  const Pose T_O = world.object_pose();
  const Eigen::Vector3d n_w = T_O.linear() * p.contact_normal.normalized();
  run.cartesian().reset(plan.goal_tcp, plan.line.back());
  Vector6d v = Vector6d::Zero();
  v.head<3>() = plan.goal_tcp.linear().transpose() * (-n_w * o.approach_speed);
  run.cartesian().set_command(HandCommand::velocity(v));
  const long max_steps =
      std::lround((o.precontact_offset + o.approach_overshoot) / o.approach_speed / dt);
  bool touched = false;
  for (long k = 0; k < max_steps; ++k) {
    if (!run.cartesian_step()) return done();
    const Pose& T = world.object_pose();
    if (world.ft_filtered().head<3>().norm() > o.contact_force ||
        (T.translation() - T_O.translation()).norm() >= o.contact_motion ||
        rotation_angle(T_O.linear().transpose() * T.linear()) >= o.contact_rotation) {
      touched = true;
      break;
    }
  }
  out.contact_time_s = world.time() - t0;  // retreat in any case: the hand is near the object
  if (touched && world.contacts().hand_object_force > 0) {
    out.touch_point = world.contacts().hand_object_point;
    out.touch_point_error = (out.touch_point - world.object_pose() * p.contact_point).norm();
  }
  if (!touched) {
    out.status = ExecutionStatus::kNoContact;
    out.message = "approach ended without contact";
    return done();
  }

  // 3. HFVC loop. The stall rule (the reference's: neither position nor rotation error
  // improved for stall_time) counts only once the command is established.
  run.set_phase("hfvc");
  run.cartesian().set_target(world.tcp_pose());
  double best_pos = 1e9, best_rot = 1e9, last_improvement = world.time();
  double failing_since = -1;
  const double t_start = world.time();
  bool established = false;
  std::string last_failure;
  HandCommand hand = HandCommand::hold();  // as synthesised (before the force ramp)
  for (long k = 0;; ++k) {
    const Pose est = run.estimate_object_pose();
    if (k % std::max(1, o.synthesis_period) == 0) {
      const auto s0 = std::chrono::steady_clock::now();
      const HfvcCommand cmd = synth.synthesize(est);
      out.synthesis_time_s +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
      ++out.syntheses;
      if (cmd.ok()) {
        hand = hand_command_from_hfvc(cmd, world.tcp_pose());
        failing_since = -1;
      } else {
        // Next to the subgoal the remaining error is mostly sideways or noise, which the
        // contact mode often cannot produce: that is arrival, not a fault.
        if (arrived(est)) {
          out.status = ExecutionStatus::kCompleted;
          out.message = "HFVC at the subgoal (synthesis: " + cmd.message + ")";
          return done();
        }
        ++out.synthesis_failures;
        hand = HandCommand::hold();
        last_failure = cmd.message;
        if (failing_since < 0) failing_since = world.time();
        // Once the object has been moved, a failing synthesis holds the hand and the stall rule
        // ends the skill where the object got to (the reference's termination); before that it
        // is a fault.
        if (!established && world.time() - failing_since >= o.synthesis_failure_time) {
          run.fault(Fault::kSynthesisFailed, std::string("HFVC synthesis: ") + cmd.message);
          return done();
        }
      }
    }
    HandCommand applied = hand;
    if (o.command_ramp_time > 0) {
      const double ramp = std::min(1.0, (world.time() - t_start) / o.command_ramp_time);
      applied.eta_f *= ramp;
      applied.eta_v *= ramp;
      applied.reaction *= ramp;
    }
    if (applied.eta_f.size() > 0 && applied.eta_f.norm() > o.max_hand_force) {
      const double scale = o.max_hand_force / applied.eta_f.norm();
      applied.eta_f *= scale;
      applied.reaction *= scale;
    }
    run.cartesian().set_command(applied);
    if (!run.cartesian_step()) return done();
    const double pe = (est.translation() - p.subgoal.translation()).norm();
    const double re = rotation_angle(est.linear().transpose() * p.subgoal.linear());
    if (!established) {
      const bool moved =
          (est.translation() - out.start_pose.translation()).norm() >= o.establish_motion ||
          rotation_angle(est.linear().transpose() * out.start_pose.linear()) >=
              o.establish_rotation;
      established = moved || command_established(hand, run.control_info(), world.ft_filtered(),
                                                 run.cartesian().options(), o);
      if (established) {
        out.established_time_s = world.time() - t0;
        last_improvement = world.time();
      } else if (world.time() - t_start > o.establish_time_limit) {
        out.status = ExecutionStatus::kCompleted;
        out.message = "HFVC command never established (object did not move)";
        return done();
      }
    }
    bool improved = false;
    if (pe < best_pos - o.improve_position) {
      best_pos = pe;
      improved = true;
    }
    if (re < best_rot - o.improve_rotation) {
      best_rot = re;
      improved = true;
    }
    if (improved) last_improvement = world.time();
    if (established && world.time() - last_improvement > o.stall_time) break;
    if (world.time() - t_start > o.hfvc_time_limit) {
      run.fault(Fault::kTimeLimit, "HFVC did not stop improving within the time limit");
      return done();
    }
  }
  out.status = ExecutionStatus::kCompleted;
  out.message = failing_since >= 0
                    ? "HFVC stopped improving (synthesis failing: " + last_failure + ")"
                    : "HFVC stopped improving";
  return done();
}

}  // namespace shelfplan
