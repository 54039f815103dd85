#include "sim/pick_place_skill.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "geometry/cpu_clock.h"
#include "sim/collision_checker.h"
#include "sim/controller.h"
#include "sim/ik.h"
#include "sim/panda.h"
#include "sim/skill_runner.h"

namespace shelfplan {
namespace {

Pose shifted(const Pose& T, const Eigen::Vector3d& d) {
  Pose out = T;
  out.translation() += d;
  return out;
}

// How far a world hand axis is from the two ways into a shelf (down from above, in through the
// open front), in radians; +inf for directions that come from below or from behind.
double approach_cost(const Eigen::Vector3d& a) {
  if (a.z() > 0.5 || a.x() < -0.5) return INFINITY;
  const double down = std::acos(std::clamp(-a.z(), -1.0, 1.0));
  const double front = std::acos(std::clamp(a.x(), -1.0, 1.0));
  return std::min(down, front);
}

using Accept = std::function<bool(const Eigen::VectorXd&)>;

// Joint waypoints of a straight TCP line T0 -> T1 (position interpolated, rotation slerped),
// at most 1 cm and 0.05 rad apart, starting at q0 (which must be at T0). Each waypoint is
// solved from the previous one so the line stays on one IK branch; `accept` vetoes waypoints.
bool ik_line(const World& world, const SkillOptions& o, double max_jump, const Eigen::VectorXd& q0,
             const Pose& T0, const Pose& T1, const Accept& accept,
             std::vector<Eigen::VectorXd>* out, std::string* why) {
  const double len = (T1.translation() - T0.translation()).norm();
  const double ang = rotation_angle(T0.linear().transpose() * T1.linear());
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(len / 0.01, ang / 0.05))));
  const Eigen::Quaterniond r0(T0.linear()), r1(T1.linear());
  IkOptions local = o.ik;
  local.seeds = 2;
  out->assign(1, q0);
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const Pose T = make_pose(T0.translation() + s * (T1.translation() - T0.translation()),
                             r0.slerp(s, r1).toRotationMatrix());
    const IkResult r = solve_ik(world.model(), world.spec().robot_base, world.tcp_link(), T,
                                out->back(), out->back(), local, accept);
    if (!r.ok()) {
      *why =
          std::string("waypoint ") + std::to_string(k) + "/" + std::to_string(n) + ": " + r.message;
      return false;
    }
    if ((r.q - out->back()).cwiseAbs().maxCoeff() > max_jump) {
      *why = "IK branch jumps at waypoint " + std::to_string(k) + "/" + std::to_string(n);
      return false;
    }
    out->push_back(r.q);
  }
  return true;
}

Eigen::VectorXd with_fingers(Eigen::VectorXd q, double per_finger) {
  q[panda::kFingerDof0] = q[panda::kFingerDof1] = per_finger;
  return q;
}

struct Plan {
  Grasp grasp;
  ApproachPlan approach;  // to the pre-grasp pose
  std::vector<Eigen::VectorXd> descend, lift, transfer, lower, retreat;
};

}  // namespace

std::vector<Grasp> ranked_grasps(const Primitive& primitive, const Pose& object_pose,
                                 const Pose& placement, const GraspOptions& options) {
  std::vector<std::pair<double, Grasp>> scored;
  for (const Grasp& g : antipodal_grasps(primitive, options)) {
    const double c0 = approach_cost(object_pose.linear() * g.approach);
    const double c1 = approach_cost(placement.linear() * g.approach);
    const double c = std::max(c0, c1);
    if (std::isfinite(c)) scored.emplace_back(c, g);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first - 1e-9; });
  std::vector<Grasp> out;
  for (auto& s : scored) out.push_back(std::move(s.second));
  return out;
}

namespace {

class PickPlacePlanner {
 public:
  PickPlacePlanner(SkillRunner& run, const SkillOptions& o, const PickPlaceOptions& pp,
                   const Pose& placement)
      : run_(run),
        world_(run.world()),
        o_(o),
        pp_(pp),
        placement_(placement),
        at_start_(world_.model(), world_.spec().robot_base, world_.spec().shelf,
                  world_.spec().object, world_.object_pose()),
        at_place_(world_.model(), world_.spec().robot_base, world_.spec().shelf,
                  world_.spec().object, placement) {}

  std::optional<Plan> plan(const Grasp& g, std::string* why) {
    const Pose T_O = world_.object_pose();
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Pose G0 = T_O * g.object_T_tcp;
    const double back = g.depth + pp_.pregrasp_clearance;
    const Pose pre0 = shifted(G0, -back * G0.linear().col(2));
    const Pose lift0 = shifted(G0, o_.lift_height * up);
    const Pose G1 = shifted(placement_ * g.object_T_tcp, o_.place_clearance * up);
    const Pose above1 = shifted(G1, o_.lift_height * up);
    const Pose post1 = shifted(G1, -back * G1.linear().col(2));
    const double open = panda::kFingerMax, held = 0.5 * g.width;
    // The open fingers straddle the object with little room for wide grasps: give them at most
    // half of that room as clearance.
    const double finger_margin = std::min(o_.collision_margin, 0.5 * (open - held));
    const double m = o_.collision_margin;
    auto free_open = [&](const CollisionChecker& c) {
      return [&c, m, finger_margin](const Eigen::VectorXd& q) {
        return !c.check(q, m, true, false).collides && !c.check(q, finger_margin, true).collides;
      };
    };
    // Carrying: the arm must clear the shelf, and the carried object (where the grasp puts it)
    // the walls; the floor only needs to be not penetrated (the object starts and ends on it).
    const Pose tcp_T_object = g.object_T_tcp.inverse();
    const std::vector<Eigen::Vector3d> pts = world_.spec().object.primitive.model_points();
    const std::vector<Plane> planes = world_.spec().shelf.planes();
    const Accept carry = [&](const Eigen::VectorXd& q) {
      if (at_start_.check(q, m, false).collides) return false;
      const Pose T =
          world_.model().link_pose(world_.spec().robot_base, q, world_.tcp_link()) * tcp_T_object;
      for (const Plane& p : planes) {
        const double need = p.name == "floor" ? -0.002 : pp_.carried_object_margin;
        for (const Eigen::Vector3d& x : pts)
          if (p.signed_distance(T * x) < need) return false;
      }
      return true;
    };

    Plan plan;
    plan.grasp = g;
    std::string w;
    const auto a = run_.plan_approach({pre0}, true, open, &w);
    if (!a) {
      *why = "pre-grasp: " + w;
      return std::nullopt;
    }
    plan.approach = *a;
    if (!ik_line(world_, o_, pp_.max_joint_jump, a->line.back(), pre0, G0, free_open(at_start_),
                 &plan.descend, &w)) {
      *why = "descent to the grasp: " + w;
      return std::nullopt;
    }
    if (!ik_line(world_, o_, pp_.max_joint_jump, with_fingers(plan.descend.back(), held), G0, lift0,
                 carry, &plan.lift, &w)) {
      *why = "lift: " + w;
      return std::nullopt;
    }
    if (!ik_line(world_, o_, pp_.max_joint_jump, plan.lift.back(), lift0, above1, carry,
                 &plan.transfer, &w)) {
      *why = "transfer: " + w;
      return std::nullopt;
    }
    if (!ik_line(world_, o_, pp_.max_joint_jump, plan.transfer.back(), above1, G1, carry,
                 &plan.lower, &w)) {
      *why = "placing: " + w;
      return std::nullopt;
    }
    if (!ik_line(world_, o_, pp_.max_joint_jump, with_fingers(plan.lower.back(), open), G1, post1,
                 free_open(at_place_), &plan.retreat, &w)) {
      *why = "retreat: " + w;
      return std::nullopt;
    }
    return plan;
  }

 private:
  SkillRunner& run_;
  World& world_;
  const SkillOptions& o_;
  const PickPlaceOptions& pp_;
  Pose placement_;
  CollisionChecker at_start_, at_place_;
};

}  // namespace

Outcome execute_pick_place(World& world, const PickPlaceParameter& p, const SkillOptions& o,
                           const PickPlaceOptions& pp, ExecutionLog* log, PickPlaceReport* report) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  const double t0 = world.time();
  const double dt = world.options().dt;
  Outcome out;
  out.start_pose = world.object_pose();
  out.subgoal = p.placement;
  PickPlaceReport rep;
  SkillRunner run(world, o, &out, log);
  JointController joints(world.model(), world.spec().robot_base, panda::kArmDofs, o.joint);
  bool moved = false;

  auto done = [&]() {
    if (moved && !run.faulted()) {
      run.set_phase("settle");
      run.hold(o.settle_time);
    }
    evaluate_outcome(world.spec().object.primitive, world.object_pose(), o.thresholds, &out);
    out.sim_time_s = world.time() - t0;
    out.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    out.cpu_time_s = process_cpu_seconds() - cpu0;
    if (report) *report = rep;
    return out;
  };

  // 1. Plan everything first.
  run.set_phase("plan");
  GraspOptions gopt = pp.grasps;
  gopt.max_width = o.max_grasp_width;
  std::vector<Grasp> candidates;
  if (p.grasp)
    candidates.push_back(*p.grasp);
  else
    candidates = ranked_grasps(world.spec().object.primitive, out.start_pose, p.placement, gopt);
  PickPlacePlanner planner(run, o, pp, p.placement);
  std::optional<Plan> plan;
  std::string why = candidates.empty() ? "no antipodal grasp fits the hand" : "";
  for (const Grasp& g : candidates) {
    ++rep.grasps_tried;
    std::string w;
    plan = planner.plan(g, &w);
    if (plan) break;
    why = g.label + ": " + w;
  }
  if (!plan) {
    out.status = ExecutionStatus::kNoApproach;
    out.message = "no grasp with a feasible pick-and-place motion (last: " + why + ")";
    return done();
  }
  rep.grasp = plan->grasp;

  // Monitoring after every step: the time limit, and the grasp while the object is carried.
  bool holding = false;
  Pose tcp_T_object = Pose::Identity();
  double contact_lost_since = -1;
  run.set_step_hook([&]() {
    if (world.time() - t0 > pp.time_limit) run.fault(Fault::kTimeLimit, "skill time limit");
    if (!holding) return;
    const Pose rel = world.tcp_pose().inverse() * world.object_pose();
    const double dp = (rel.translation() - tcp_T_object.translation()).norm();
    const double dr = rotation_angle(rel.linear().transpose() * tcp_T_object.linear());
    const double opening = world.q()[panda::kFingerDof0] + world.q()[panda::kFingerDof1];
    const ContactSummary& c = world.contacts();
    const bool both = c.left_finger_object_force > 0 && c.right_finger_object_force > 0;
    if (both)
      contact_lost_since = -1;
    else if (contact_lost_since < 0)
      contact_lost_since = world.time();
    char buf[160];
    if (dp > pp.lost_position || dr > pp.lost_rotation) {
      std::snprintf(buf, sizeof buf, "the object slipped in the hand (%.1f mm, %.1f deg)", 1e3 * dp,
                    dr * 180 / M_PI);
      run.fault(Fault::kObjectLost, buf);
    } else if (opening < plan->grasp.width - pp.lost_closing) {
      run.fault(Fault::kObjectLost, "the fingers closed past the object");
    } else if (contact_lost_since >= 0 &&
               world.time() - contact_lost_since > pp.lost_contact_time) {
      run.fault(Fault::kObjectLost, "a finger pad lost contact with the object");
    }
  });

  // Joint-space hold at q_hold while `fingers` (called every step) drives the fingers; stops
  // when `until` says so. False on a fault.
  auto hold_joints = [&](const Eigen::VectorXd& q_hold, double seconds,
                         const std::function<FingerCommand(double)>& fingers,
                         const std::function<bool()>& until) {
    const long n = std::lround(seconds / dt);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(world.num_dofs());
    const double start = world.time();
    for (long k = 0; k < n; ++k) {
      const FingerCommand f = fingers(world.time() - start);
      joints.set_fingers(f);
      run.set_fingers(f);
      Eigen::VectorXd q_des = world.q();
      q_des.head(panda::kArmDofs) = q_hold.head(panda::kArmDofs);
      bool sat = false;
      const Eigen::VectorXd tau = joints.torques(world.q(), world.qd(), q_des, zero, zero, &sat);
      if (!run.step(tau, sat)) return false;
      if (until && until()) return true;
    }
    return true;
  };

  FingerCommand open_cmd;
  open_cmd.mode = FingerCommand::Mode::kPosition;
  open_cmd.position = panda::kFingerMax;
  FingerCommand squeeze;
  squeeze.mode = FingerCommand::Mode::kForce;
  squeeze.force = o.grasp_force;

  // 2. Entry and descent with the fingers open.
  moved = true;
  run.set_fingers(open_cmd);
  run.set_phase("move");
  if (!run.move_joints(plan->approach.entry)) return done();
  run.set_phase("enter");
  if (!run.follow_waypoints(plan->approach.line, o.cartesian_speed)) return done();
  run.set_phase("descend");
  if (!run.follow_waypoints(plan->descend, pp.carry_speed)) return done();

  // 3. Close: position mode at close_speed (so the pads do not slam into the object) until
  // both pads touch, then force control.
  run.set_phase("close");
  const Eigen::VectorXd q_grasp = plan->descend.back();
  const double from = world.q()[panda::kFingerDof0];
  bool touching = false;
  auto closing = [&](double t) {
    if (touching) return squeeze;
    FingerCommand f = open_cmd;
    f.position = std::max(0.0, from - pp.close_speed * t);
    return f;
  };
  auto both_touch = [&]() {
    const ContactSummary& c = world.contacts();
    touching = touching || (c.left_finger_object_force > pp.contact_force &&
                            c.right_finger_object_force > pp.contact_force);
    return touching;
  };
  if (!hold_joints(q_grasp, pp.close_timeout, closing, both_touch)) return done();
  if (!touching) {
    run.fault(Fault::kObjectLost, "the fingers did not close on the object");
    return done();
  }
  if (!hold_joints(q_grasp, pp.squeeze_time, [&](double) { return squeeze; }, {})) return done();
  rep.grip_width = world.q()[panda::kFingerDof0] + world.q()[panda::kFingerDof1];
  if (rep.grip_width < plan->grasp.width - pp.lost_closing) {
    run.fault(Fault::kObjectLost, "the fingers closed past the object");
    return done();
  }

  // 4. Carry: lift, transfer, lower, with the grasp monitored.
  tcp_T_object = world.tcp_pose().inverse() * world.object_pose();
  holding = true;
  run.set_fingers(squeeze);
  run.set_phase("lift");
  if (!run.follow_waypoints(plan->lift, pp.carry_speed)) return done();
  run.set_phase("transfer");
  if (!run.follow_waypoints(plan->transfer, pp.carry_speed)) return done();
  run.set_phase("lower");
  if (!run.follow_waypoints(plan->lower, pp.carry_speed)) return done();

  // 5. Release and retreat.
  holding = false;
  run.set_phase("release");
  if (!hold_joints(plan->lower.back(), pp.release_time, [&](double) { return open_cmd; }, {}))
    return done();
  run.set_phase("retreat");
  if (!run.follow_waypoints(plan->retreat, pp.carry_speed)) return done();
  out.status = ExecutionStatus::kCompleted;
  out.message = "placed with grasp " + plan->grasp.label;
  return done();
}

}  // namespace shelfplan
