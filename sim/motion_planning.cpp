#include "sim/motion_planning.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/ik.h"
#include "sim/panda.h"
#include "sim/world.h"

namespace shelfplan {

int PlanningScene::tcp_link() const { return model->link_index(panda::kTcpLink); }

PlanningScene planning_scene(const World& world) {
  PlanningScene s;
  s.model = &world.model();
  s.robot_base = world.spec().robot_base;
  s.shelf = world.spec().shelf;
  s.object = world.spec().object;
  s.object_pose = world.object_pose();
  s.q = world.q();
  return s;
}

PlanningScene planning_scene(const Pose& robot_base, const Shelf& shelf, const ObjectSpec& object,
                             const Pose& object_pose) {
  PlanningScene s;
  s.model = &panda_model();
  s.robot_base = robot_base;
  s.shelf = shelf;
  s.object = object;
  s.object_pose = object_pose;
  s.q = panda_ready_posture();
  return s;
}

Eigen::Matrix3d frame_from_z(const Eigen::Vector3d& z_in, double roll) {
  const Eigen::Vector3d z = z_in.normalized();
  const Eigen::Vector3d ref =
      std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = ref.cross(z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

bool ik_line(const PlanningScene& scene, const IkOptions& ik, double max_jump,
             const Eigen::VectorXd& q0, const Pose& T0, const Pose& T1,
             const ConfigurationFilter& accept, std::vector<Eigen::VectorXd>* out,
             std::string* why) {
  const double len = (T1.translation() - T0.translation()).norm();
  const double ang = rotation_angle(T0.linear().transpose() * T1.linear());
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(len / 0.01, ang / 0.05))));
  const Eigen::Quaterniond r0(T0.linear()), r1(T1.linear());
  IkOptions local = ik;
  local.seeds = 2;
  local.local_first = true;
  const int tcp = scene.tcp_link();
  out->assign(1, q0);
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const Pose T = make_pose(T0.translation() + s * (T1.translation() - T0.translation()),
                             r0.slerp(s, r1).toRotationMatrix());
    const IkResult r =
        solve_ik(*scene.model, scene.robot_base, tcp, T, out->back(), out->back(), local, accept);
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

bool joint_line(const PlanningScene& scene, const IkOptions& ik, double max_step, double max_detour,
                const Eigen::VectorXd& q0, const Pose& T1, const ConfigurationFilter& accept,
                std::vector<Eigen::VectorXd>* out, std::string* why) {
  const int tcp = scene.tcp_link();
  // Generators call this for every refused transfer: give up early on unreachable ends.
  IkOptions few = ik;
  few.seeds = std::min(ik.seeds, 4);
  few.abandon_stalled_starts = true;
  const IkResult r = solve_ik(*scene.model, scene.robot_base, tcp, T1, q0, q0, few, accept);
  if (!r.ok()) {
    *why = "the end: " + r.message;
    return false;
  }
  const int na = ik.num_dofs;
  const double span = (r.q.head(na) - q0.head(na)).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(span / max_step)));
  const Eigen::Vector3d p0 = scene.model->link_pose(scene.robot_base, q0, tcp).translation();
  const double straight = (T1.translation() - p0).norm();
  double path = 0;
  Eigen::Vector3d last = p0;
  out->assign(1, q0);
  for (int k = 1; k <= n; ++k) {
    Eigen::VectorXd q = q0;
    q.head(na) += (static_cast<double>(k) / n) * (r.q.head(na) - q0.head(na));
    if (accept && !accept(q)) {
      *why = "waypoint " + std::to_string(k) + "/" + std::to_string(n) + " collides";
      return false;
    }
    const Eigen::Vector3d p = scene.model->link_pose(scene.robot_base, q, tcp).translation();
    path += (p - last).norm();
    last = p;
    if (path > straight + max_detour) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "the hand would travel over %.2f m for %.2f m", path,
                    straight);
      *why = buf;
      return false;
    }
    out->push_back(q);
  }
  return true;
}

std::optional<ApproachPlan> plan_tcp_approach(const PlanningScene& scene,
                                              const CollisionChecker& checker,
                                              const std::vector<Pose>& goals, bool include_object,
                                              double fingers, const SkillOptions& o,
                                              double min_entry_clearance, std::string* why,
                                              const ConfigurationFilter& accept_goal) {
  const RobotModel& m = *scene.model;
  const int tcp = scene.tcp_link();
  const double margin = o.collision_margin;
  auto free = [&](const Eigen::VectorXd& q) {
    return !checker.check(q, margin, include_object).collides;
  };
  auto goal_ok = [&](const Eigen::VectorXd& q) {
    return free(q) && (!accept_goal || accept_goal(q));
  };
  Eigen::VectorXd posture = panda_ready_posture();
  posture[panda::kFingerDof0] = posture[panda::kFingerDof1] = fingers;
  const double front = -scene.shelf.depth() / 2;
  std::string last = "no candidate pose";
  // A goal whose line only starts short of entry_clearance is kept in case no goal has the
  // full line: where the full line plans, the plan is the one it always was.
  std::optional<ApproachPlan> short_entry;
  for (const Pose& goal : goals) {
    Eigen::VectorXd seed = scene.q;
    seed[panda::kFingerDof0] = seed[panda::kFingerDof1] = fingers;
    const IkResult g = solve_ik(m, scene.robot_base, tcp, goal, seed, posture, o.ik, goal_ok);
    if (!g.ok()) {
      last = std::string("goal pose: ") + g.message;
      continue;
    }
    // Entry: the same orientation in front of the opening; then a straight line in, solved
    // backwards from the goal so the line stays on the goal's IK branch.
    Pose entry = goal;
    entry.translation().x() = std::min(goal.translation().x(), front - o.entry_clearance);
    const double len = (goal.translation() - entry.translation()).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.01)));
    std::vector<Eigen::VectorXd> line{g.q};
    IkOptions local = o.ik;
    local.seeds = 2;
    local.local_first = true;
    bool ok = true, shortened = false;
    const double short_entry_x = front - min_entry_clearance;
    for (int k = steps - 1; k >= 0 && ok; --k) {
      Pose T = goal;
      T.translation() =
          entry.translation() + (goal.translation() - entry.translation()) * k / steps;
      const IkResult r =
          solve_ik(m, scene.robot_base, tcp, T, line.back(), line.back(), local, free);
      if (!r.ok() || (r.q - line.back()).cwiseAbs().maxCoeff() > 0.3) {
        last = std::string("straight entry ") + (r.ok() ? "jumps IK branch" : "blocked") + " " +
               std::to_string(steps - k) + " cm back from the goal" +
               (r.ok() ? "" : " (" + r.message + ")");
        // Outside the opening already: the line may start at the last reached waypoint.
        shortened =
            line.size() > 1 &&
            m.link_pose(scene.robot_base, line.back(), tcp).translation().x() <= short_entry_x;
        ok = shortened;
        break;
      }
      line.push_back(r.q);
    }
    if (!ok || (shortened && short_entry)) continue;
    std::reverse(line.begin(), line.end());
    const CollisionReport seg = checker.check_segment(scene.q, line.front(), margin, true);
    if (seg.collides) {
      last = "joint move to the entry pose collides (" + seg.robot_link + ")";
      continue;
    }
    ApproachPlan plan;
    plan.entry = line.front();
    plan.line = std::move(line);
    plan.goal_tcp = goal;
    if (!shortened) return plan;
    short_entry = std::move(plan);
  }
  if (short_entry) return short_entry;
  if (why) *why = last;
  return std::nullopt;
}

}  // namespace shelfplan
