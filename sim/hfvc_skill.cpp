#include "sim/hfvc_skill.h"

#include <Eigen/QR>
#include <chrono>

#include "geometry/cpu_clock.h"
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
  return h;
}

namespace {

// Hand axes to try for a contact with outward normal n (world): straight along -n, then tilted
// towards the inside of the shelf (+x) and downwards, then sideways (either way, so the wrist
// can lean away from a side wall the object stands next to), up to max_tilt; four rolls each.
std::vector<Pose> precontact_candidates(const Eigen::Vector3d& point, const Eigen::Vector3d& n,
                                        double offset, double max_tilt) {
  const Eigen::Vector3d a = -n.normalized();
  std::vector<Eigen::Vector3d> dirs{a};
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  // Sideways tilts only after all the others: they put the arm across the shelf, which a
  // pose in the open middle does not need.
  for (const std::vector<Eigen::Vector3d>& group :
       {std::vector<Eigen::Vector3d>{-z, x}, std::vector<Eigen::Vector3d>{y, -y}}) {
    for (const double deg : {20.0, 40.0, 60.0}) {
      const double t = deg * M_PI / 180;  // exact: 60° must pass a 60° max_tilt
      if (t > max_tilt + 1e-9) break;
      for (const Eigen::Vector3d& u : group) {
        Eigen::Vector3d w = u - u.dot(a) * a;
        if (w.norm() < 1e-6) continue;
        w.normalize();
        dirs.push_back(std::cos(t) * a + std::sin(t) * w);
      }
    }
  }
  std::vector<Pose> out;
  for (const Eigen::Vector3d& d : dirs) {
    if (d.z() > 0.5 || d.x() < -0.5) continue;  // from below or from behind the shelf's back
    for (int roll = 0; roll < 4; ++roll) {
      Pose T = Pose::Identity();
      T.linear() = frame_from_z(d, roll * M_PI / 2);
      // Off the point along its normal whatever the tilt (the pre-contact pose): the
      // approach then moves the tips straight onto the surface, and a tilted hand keeps its
      // tips as far from a neighbouring wall as the contact point is.
      T.translation() = point - offset * a;
      out.push_back(T);
    }
  }
  return out;
}

}  // namespace

double assumed_hand_friction(double finger_friction, double env_friction, double factor) {
  const double mu = factor * finger_friction;
  // A top slide drags the object by hand friction against floor friction: told no more than the
  // floor's, the force QP has no solution although the pads could do it. Then keep the same
  // fraction of the pads' surplus over the floor instead.
  if (mu <= env_friction && finger_friction > env_friction)
    return env_friction + factor * (finger_friction - env_friction);
  return mu;
}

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

  // 1. Pre-contact pose and a collision-free way there.
  run.set_phase("plan");
  const Pose T_O = world.object_pose();
  const Eigen::Vector3d c_w = T_O * p.contact_point;
  const Eigen::Vector3d n_w = T_O.linear() * p.contact_normal.normalized();
  std::string why;
  const auto plan = run.plan_approach(
      precontact_candidates(c_w, n_w, o.precontact_offset, o.max_approach_tilt), true, 0.0, &why);
  if (!plan) {
    out.status = ExecutionStatus::kNoApproach;
    out.message = "no collision-free pre-contact pose: " + why;
    return done();
  }
  run.set_phase("move");
  if (!run.move_joints(plan->entry)) return done();
  run.set_phase("enter");
  if (!run.follow_waypoints(plan->line, o.cartesian_speed)) return done();

  // 2. Approach along -normal until the F/T reading shows contact.
  run.set_phase("approach");
  run.cartesian().reset(plan->goal_tcp, plan->line.back());
  Vector6d v = Vector6d::Zero();
  v.head<3>() = plan->goal_tcp.linear().transpose() * (-n_w * o.approach_speed);
  run.cartesian().set_command(HandCommand::velocity(v));
  const long max_steps =
      std::lround((o.precontact_offset + o.approach_overshoot) / o.approach_speed / dt);
  bool touched = false;
  for (long k = 0; k < max_steps; ++k) {
    if (!run.cartesian_step()) return done();
    if (world.ft_filtered().head<3>().norm() > o.contact_force) {
      touched = true;
      break;
    }
  }
  if (!touched) {
    out.status = ExecutionStatus::kNoContact;
    out.message = "approach ended without contact";
    out.contact_time_s = world.time() - t0;  // retreat anyway: the hand is near the object
    return done();
  }
  out.contact_time_s = world.time() - t0;

  // 3. HFVC loop.
  run.set_phase("hfvc");
  HfvcProblem problem;
  problem.name = p.label;
  problem.primitive = world.spec().object.primitive;
  problem.mass = world.spec().object.mass;
  problem.shelf = world.spec().shelf;
  problem.current = run.estimate_object_pose();
  problem.subgoal = p.subgoal;
  problem.hand = HandContact::at(p.contact_point, p.contact_normal.normalized());
  problem.env_friction = world.spec().object.friction;
  problem.hand_friction = assumed_hand_friction(world.options().finger_friction,
                                                problem.env_friction, o.hand_friction_factor);
  HfvcSynthesizer synth(problem, o.hfvc);
  run.cartesian().set_target(world.tcp_pose());
  double best_pos = 1e9, best_rot = 1e9, last_improvement = world.time();
  double failing_since = -1;
  const double t_start = world.time();
  HandCommand hand = HandCommand::hold();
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
        if ((est.translation() - p.subgoal.translation()).norm() < o.arrived_position &&
            rotation_angle(est.linear().transpose() * p.subgoal.linear()) < o.arrived_rotation) {
          out.status = ExecutionStatus::kCompleted;
          out.message = "HFVC at the subgoal (synthesis: " + cmd.message + ")";
          return done();
        }
        ++out.synthesis_failures;
        hand = HandCommand::hold();
        if (failing_since < 0) failing_since = world.time();
        if (world.time() - failing_since >= o.synthesis_failure_time) {
          run.fault(Fault::kSynthesisFailed, std::string("HFVC synthesis: ") + cmd.message);
          return done();
        }
      }
      run.cartesian().set_command(hand);
    }
    if (!run.cartesian_step()) return done();
    const double pe = (est.translation() - p.subgoal.translation()).norm();
    const double re = rotation_angle(est.linear().transpose() * p.subgoal.linear());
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
    if (world.time() - t_start > o.stall_grace && world.time() - last_improvement > o.stall_time)
      break;
    if (world.time() - t_start > o.hfvc_time_limit) {
      run.fault(Fault::kTimeLimit, "HFVC did not stop improving within the time limit");
      return done();
    }
  }
  out.status = ExecutionStatus::kCompleted;
  out.message = "HFVC stopped improving";
  return done();
}

}  // namespace shelfplan
