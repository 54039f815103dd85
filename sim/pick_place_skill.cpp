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

using Accept = ConfigurationFilter;

Eigen::VectorXd with_fingers(Eigen::VectorXd q, double per_finger) {
  q[panda::kFingerDof0] = q[panda::kFingerDof1] = per_finger;
  return q;
}

// SkillOptions::teleport_carry: the arm jumps to the transfer's last waypoint (fingers as they
// are) and the object with it, in the pose relative to the hand it has now, at rest; then the
// arm settles there under the joint controller as at the end of a simulated transfer.
bool teleport_carried(SkillRunner& run, const std::vector<Eigen::VectorXd>& transfer,
                      double tcp_speed) {
  if (transfer.empty()) return true;
  World& world = run.world();
  const Pose tcp_T_object = world.tcp_pose().inverse() * world.object_pose();
  WorldState s = world.save();
  s.q.head(panda::kArmDofs) = transfer.back().head(panda::kArmDofs);
  s.qd.setZero();
  s.object_pose =
      world.model().link_pose(world.spec().robot_base, s.q, world.tcp_link()) * tcp_T_object;
  s.object_linear_velocity.setZero();
  s.object_angular_velocity.setZero();
  world.restore(s);
  return run.follow_waypoints({transfer.back(), transfer.back()}, tcp_speed);
}

}  // namespace

double shelf_approach_cost(const Eigen::Vector3d& a) {
  if (a.z() > 0.5 || a.x() < -0.5) return INFINITY;
  const double down = std::acos(std::clamp(-a.z(), -1.0, 1.0));
  const double front = std::acos(std::clamp(a.x(), -1.0, 1.0));
  return std::min(down, front);
}

std::vector<Grasp> ranked_grasps(const Primitive& primitive, const Pose& object_pose,
                                 const Pose& placement, const GraspOptions& options) {
  std::vector<std::pair<double, Grasp>> scored;
  for (const Grasp& g : antipodal_grasps(primitive, options)) {
    const double c0 = shelf_approach_cost(object_pose.linear() * g.approach);
    const double c1 = shelf_approach_cost(placement.linear() * g.approach);
    const double c = std::max(c0, c1);
    if (std::isfinite(c)) scored.emplace_back(c, g);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first - 1e-9; });
  std::vector<Grasp> out;
  for (auto& s : scored) out.push_back(std::move(s.second));
  return out;
}

struct PickPlaceMotionPlanner::Impl {
  PlanningScene scene;
  SkillOptions o;
  PickPlaceOptions pp;
  CollisionChecker at_start;
  std::vector<Eigen::Vector3d> points;  // the object's model points (carried-object check)
  std::vector<Plane> planes;
  std::vector<double> carry_clearance;  // per plane, what the carried object must keep from it
  // plan_place's checker with the object at the last placement asked for: a generator asks
  // for each ranked grasp of one placement in turn.
  std::unique_ptr<CollisionChecker> last_at_place;
  Pose last_placement = Pose::Identity();
  Impl(const PlanningScene& s, const SkillOptions& so, const PickPlaceOptions& ppo)
      : scene(s),
        o(so),
        pp(ppo),
        at_start(*s.model, s.robot_base, s.shelf, s.object, s.object_pose),
        points(s.object.primitive.model_points()),
        planes(s.shelf.planes()) {
    // The floor only needs to be not penetrated (the object starts and ends on it), and so does
    // a wall the object stands closer to than the margin at the pick (it is lifted along it;
    // the placements keep the margin, engine/skills); other walls keep the margin.
    for (const Plane& p : planes) {
      double start = INFINITY;
      for (const Eigen::Vector3d& x : points)
        start = std::min(start, p.signed_distance(scene.object_pose * x));
      carry_clearance.push_back(
          p.name == "floor" ? -0.002
                            : std::min(pp.carried_object_margin, std::max(start, 0.0) - 0.002));
    }
  }

  // Carrying: the arm must clear the shelf, and the carried object (where the grasp puts it)
  // keep carry_clearance from each shelf plane.
  Accept carry_check(const Grasp& g) const {
    const Pose tcp_T_object = g.object_T_tcp.inverse();
    const double m = o.collision_margin;
    const int tcp = scene.tcp_link();
    return [this, tcp_T_object, m, tcp](const Eigen::VectorXd& q) {
      if (at_start.check(q, m, false).collides) return false;
      const Pose T = scene.model->link_pose(scene.robot_base, q, tcp) * tcp_T_object;
      for (size_t i = 0; i < planes.size(); ++i)
        for (const Eigen::Vector3d& x : points)
          if (planes[i].signed_distance(T * x) < carry_clearance[i]) return false;
      return true;
    };
  }

  // The open fingers straddle the object with little room for wide grasps: give them at most
  // half of that room as clearance.
  Accept open_hand_check(const CollisionChecker& c, const Grasp& g) const {
    const double m = o.collision_margin;
    const double finger_margin = std::min(m, 0.5 * (panda::kFingerMax - 0.5 * g.width));
    return [&c, m, finger_margin](const Eigen::VectorXd& q) {
      return !c.check(q, m, true, false).collides && !c.check(q, finger_margin, true).collides;
    };
  }

  // The hand backed off a grasp pose along its approach axis (pre-grasp, post-place), and
  // lifted above it.
  Pose backed_off(const Pose& G, const Grasp& g) const {
    return shifted(G, -(g.depth + pp.pregrasp_clearance) * G.linear().col(2));
  }
  Pose lifted(const Pose& G) const { return shifted(G, o.lift_height * Eigen::Vector3d::UnitZ()); }

  // Entry to the pre-grasp pose, the descent to the grasp and the lift: everything before the
  // placement matters (the part of the motion a parameter generator can check per grasp).
  bool plan_pick(const Grasp& g, PickPlaceMotion* plan, std::string* why) const {
    const Pose G0 = scene.object_pose * g.object_T_tcp;
    const Pose pre0 = backed_off(G0, g);
    const Pose lift0 = lifted(G0);
    plan->grasp = g;
    std::string w;
    const auto a = plan_tcp_approach(scene, at_start, {pre0}, true, panda::kFingerMax, o,
                                     o.min_entry_clearance, &w);
    if (!a) {
      *why = "pre-grasp: " + w;
      return false;
    }
    plan->approach = *a;
    const double jump = pp.max_joint_jump;
    if (!ik_line(scene, o.ik, jump, a->line.back(), pre0, G0, open_hand_check(at_start, g),
                 &plan->descend, &w)) {
      *why = "descent to the grasp: " + w;
      return false;
    }
    if (!ik_line(scene, o.ik, jump, with_fingers(plan->descend.back(), 0.5 * g.width), G0, lift0,
                 carry_check(g), &plan->lift, &w)) {
      *why = "lift: " + w;
      return false;
    }
    return true;
  }

  bool plan_grasp(const Grasp& g, const Pose& placement, const CollisionChecker& at_place,
                  PickPlaceMotion* plan, std::string* why) const {
    return plan_pick(g, plan, why) && plan_place(g, placement, at_place, plan, why);
  }

  // Transfer, lowering and retreat, from the end of `plan`'s lift (a feasible pick of g).
  bool plan_place(const Grasp& g, const Pose& placement, const CollisionChecker& at_place,
                  PickPlaceMotion* plan, std::string* why) const {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Pose G1 = shifted(placement * g.object_T_tcp, o.place_clearance * up);
    const Pose above1 = lifted(G1);
    const Pose post1 = backed_off(G1, g);
    const double jump = pp.max_joint_jump;
    const Accept carry = carry_check(g);
    std::string w;
    const Pose lift0 = lifted(scene.object_pose * g.object_T_tcp);
    plan->joint_space_transfer = false;
    if (!ik_line(scene, o.ik, jump, plan->lift.back(), lift0, above1, carry, &plan->transfer, &w)) {
      // A placement in another stable pose turns the hand by 90 degrees on the way, and the
      // straight TCP line between two reachable ends often leaves the arm's reach half-way.
      std::string wj;
      const bool turns = rotation_angle(lift0.linear().transpose() * above1.linear()) >=
                         pp.transfer_joint_space_turn;
      if (!pp.joint_space_transfer || !turns ||
          !joint_line(scene, o.ik, pp.transfer_joint_step, pp.transfer_max_detour,
                      plan->lift.back(), above1, carry, &plan->transfer, &wj)) {
        *why =
            "transfer: " + w + (pp.joint_space_transfer && turns ? "; in joint space: " + wj : "");
        return false;
      }
      plan->joint_space_transfer = true;
    }
    if (!ik_line(scene, o.ik, jump, plan->transfer.back(), above1, G1, carry, &plan->lower, &w)) {
      *why = "placing: " + w;
      return false;
    }
    if (!ik_line(scene, o.ik, jump, with_fingers(plan->lower.back(), panda::kFingerMax), G1, post1,
                 open_hand_check(at_place, g), &plan->retreat, &w)) {
      *why = "retreat: " + w;
      return false;
    }
    return true;
  }
};

PickPlaceMotionPlanner::PickPlaceMotionPlanner(const PlanningScene& scene,
                                               const SkillOptions& options,
                                               const PickPlaceOptions& pp)
    : impl_(std::make_unique<Impl>(scene, options, pp)) {}
PickPlaceMotionPlanner::~PickPlaceMotionPlanner() = default;

PickPlaceMotion PickPlaceMotionPlanner::plan(const PickPlaceParameter& p) const {
  const Impl& m = *impl_;
  PickPlaceMotion out;
  GraspOptions gopt = m.pp.grasps;
  gopt.max_width = m.o.max_grasp_width;
  std::vector<Grasp> candidates;
  if (p.grasp)
    candidates.push_back(*p.grasp);
  else
    candidates = ranked_grasps(m.scene.object.primitive, m.scene.object_pose, p.placement, gopt);
  const CollisionChecker at_place(*m.scene.model, m.scene.robot_base, m.scene.shelf, m.scene.object,
                                  p.placement);
  std::string why = candidates.empty() ? "no antipodal grasp fits the hand" : "";
  for (const Grasp& g : candidates) {
    ++out.grasps_tried;
    std::string w;
    PickPlaceMotion plan;
    if (m.plan_grasp(g, p.placement, at_place, &plan, &w)) {
      plan.grasps_tried = out.grasps_tried;
      plan.feasible = true;
      plan.message = "grasp " + g.label;
      return plan;
    }
    why = g.label + ": " + w;
  }
  out.message = "no grasp with a feasible pick-and-place motion (last: " + why + ")";
  return out;
}

PickPlaceMotion PickPlaceMotionPlanner::plan_pick(const Grasp& grasp) const {
  PickPlaceMotion out;
  out.grasps_tried = 1;
  std::string why;
  out.feasible = impl_->plan_pick(grasp, &out, &why);
  out.message = out.feasible ? "grasp " + grasp.label : grasp.label + ": " + why;
  return out;
}

PickPlaceMotion PickPlaceMotionPlanner::plan_place(const PickPlaceMotion& pick,
                                                   const Pose& placement) const {
  PickPlaceMotion out = pick;
  if (!pick.feasible || pick.lift.empty()) {
    out.feasible = false;
    out.message = "no feasible pick to place from (" + pick.message + ")";
    return out;
  }
  Impl& m = *impl_;
  if (!m.last_at_place || m.last_placement.matrix() != placement.matrix()) {
    m.last_at_place = std::make_unique<CollisionChecker>(*m.scene.model, m.scene.robot_base,
                                                         m.scene.shelf, m.scene.object, placement);
    m.last_placement = placement;
  }
  std::string why;
  out.feasible = m.plan_place(pick.grasp, placement, *m.last_at_place, &out, &why);
  out.message = out.feasible ? "grasp " + pick.grasp.label : pick.grasp.label + ": " + why;
  return out;
}

PickPlaceMotion plan_pick_place(const PlanningScene& scene, const PickPlaceParameter& parameter,
                                const SkillOptions& options, const PickPlaceOptions& pp) {
  return PickPlaceMotionPlanner(scene, options, pp).plan(parameter);
}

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

  FingerCommand open_cmd;
  open_cmd.mode = FingerCommand::Mode::kPosition;
  open_cmd.position = panda::kFingerMax;
  auto done = [&]() {
    if (moved && run.faulted()) {
      // Let go (a faulted run may still hold the object) and back off before reading.
      run.set_fingers(open_cmd);
      run.finish(o.retreat_distance);
    } else if (moved) {
      run.finish(0.0);  // retreated already: wait for the object to rest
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
  const PickPlaceMotion motion = plan_pick_place(planning_scene(world), p, o, pp);
  rep.grasps_tried = motion.grasps_tried;
  if (!motion.feasible) {
    out.status = ExecutionStatus::kNoApproach;
    out.message = motion.message;
    return done();
  }
  const PickPlaceMotion* plan = &motion;
  rep.grasp = plan->grasp;
  rep.joint_space_transfer = plan->joint_space_transfer;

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

  FingerCommand squeeze;
  squeeze.mode = FingerCommand::Mode::kForce;
  squeeze.force = o.grasp_force;

  // 2. Entry and descent with the fingers open.
  moved = true;
  run.set_fingers(open_cmd);
  if (!run.transit(plan->approach)) return done();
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
  const bool carried = o.teleport_carry ? teleport_carried(run, plan->transfer, pp.carry_speed)
                                        : run.follow_waypoints(plan->transfer, pp.carry_speed);
  if (!carried) return done();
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
