#include "sim/hfvc_skill_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/hfvc_skill.h"
#include "sim/world.h"

namespace shelfplan {

HfvcSkillScene hfvc_skill_scene(const World& world) {
  HfvcSkillScene s;
  s.primitive = world.spec().object.primitive;
  s.mass = world.spec().object.mass;
  s.shelf = world.spec().shelf;
  s.env_friction = world.spec().object.friction;
  s.finger_friction = world.options().finger_friction;
  return s;
}

HfvcProblem hfvc_skill_problem(const HfvcSkillScene& scene, const HfvcParameter& p,
                               const SkillOptions& o, const Pose& current) {
  HfvcProblem problem;
  problem.name = p.label;
  problem.primitive = scene.primitive;
  problem.mass = scene.mass;
  problem.shelf = scene.shelf;
  problem.current = current;
  problem.subgoal = p.subgoal;
  const Eigen::Vector3d n = p.contact_normal.normalized();
  problem.hand =
      o.hand_patch_points > 1
          ? HandContact::patch_at(p.contact_point, n, o.hand_patch_radius, o.hand_patch_points)
          : HandContact::at(p.contact_point, n);
  problem.env_friction = scene.env_friction;
  problem.hand_friction =
      assumed_hand_friction(scene.finger_friction, scene.env_friction, o.hand_friction_factor);
  return problem;
}

HfvcProblem hfvc_skill_problem(const World& world, const HfvcParameter& p, const SkillOptions& o,
                               const Pose& current) {
  return hfvc_skill_problem(hfvc_skill_scene(world), p, o, current);
}

HfvcOptions hfvc_skill_synthesis_options(const HfvcProblem& problem, const SkillOptions& o) {
  HfvcOptions h = o.hfvc;
  if (!std::isfinite(o.pivot_max_angular_acceleration)) return h;
  const Eigen::Matrix3d R = problem.current.linear().transpose() * problem.subgoal.linear();
  // Same stable pose: the world's up axis stays within 20 degrees in the object's frame.
  const Eigen::Vector3d up_current = problem.current.linear().transpose().col(2);
  const Eigen::Vector3d up_subgoal = problem.subgoal.linear().transpose().col(2);
  const bool same_stable_pose = up_current.dot(up_subgoal) > std::cos(20.0 * M_PI / 180);
  if (same_stable_pose && rotation_angle(R) > o.pivot_turn)
    h.force.max_angular_acceleration =
        std::min(h.force.max_angular_acceleration, o.pivot_max_angular_acceleration);
  return h;
}

void refuse_press_above_cap(const SkillOptions& o, HfvcCommand* cmd) {
  if (!o.refuse_start_press_above_cap || !cmd->ok() || cmd->eta_f.size() == 0) return;
  if (cmd->eta_f.norm() <= o.max_hand_force) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "needs a press of %.1f N, above the hand's %.0f N cap",
                cmd->eta_f.norm(), o.max_hand_force);
  cmd->status = HfvcStatus::kInfeasibleForce;
  cmd->message = buf;
}

HfvcCommand hfvc_start_synthesis(const HfvcSkillScene& scene, const HfvcParameter& p,
                                 const SkillOptions& o, const Pose& current) {
  const HfvcProblem problem = hfvc_skill_problem(scene, p, o, current);
  HfvcSynthesizer synth(problem, hfvc_skill_synthesis_options(problem, o));
  HfvcCommand cmd = synth.synthesize(current);
  refuse_press_above_cap(o, &cmd);
  return cmd;
}

}  // namespace shelfplan
