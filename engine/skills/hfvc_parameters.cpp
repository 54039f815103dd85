// HFVC parameters: kept subgoals x contact points with a feasible pre-contact (appendix B.1).
#include <algorithm>
#include <cstdio>
#include <memory>

#include "engine/skills/generators.h"
#include "engine/skills/subgoals.h"
#include "sim/hfvc_approach.h"
#include "sim/hfvc_skill_problem.h"
#include "sim/panda.h"

namespace shelfplan {

HfvcSkillScene synthesis_scene(const SkillContext& ctx) {
  HfvcSkillScene s;
  s.primitive = ctx.primitive;
  s.mass = ctx.object_mass > 0 ? ctx.object_mass : kAssumedDensity * ctx.primitive.volume();
  s.shelf = ctx.shelf;
  s.env_friction = ctx.shelf.friction;
  s.finger_friction = ctx.finger_friction;
  return s;
}

HfvcCommand check_hfvc_synthesis(const SkillContext& ctx, const HfvcParameter& p,
                                 const SkillOptions& skill) {
  return hfvc_start_synthesis(synthesis_scene(ctx), p, skill, ctx.object_pose);
}

void add_hfvc_parameters(const SkillContext& ctx, const ParameterOptions& o,
                         const PrimitiveData& data, ReachChecker& reach, ParameterSet* set) {
  // Subgoals.
  int duplicates = 0;
  std::vector<PoseCandidate> candidates =
      hfvc_subgoal_candidates(ctx.primitive, ctx.object_pose, o.hfvc, &duplicates);
  for (size_t k = 0; k < o.hfvc.extra_subgoals.size(); ++k)
    candidates.push_back({o.hfvc.extra_subgoals[k], "extra" + std::to_string(k),
                          changes_stable_pose(ctx.object_pose, o.hfvc.extra_subgoals[k], o.types)});
  set->hfvc_subgoal_candidates += static_cast<int>(candidates.size()) + duplicates;
  if (duplicates) set->filtered[FilterReason::kSubgoalSymmetricDuplicate] += duplicates;
  std::vector<int> kept;  // indices into set->subgoals
  for (const PoseCandidate& c : candidates) {
    Pose pose = c.pose;
    const ShelfFit fit = fit_in_shelf(ctx.shelf, ctx.primitive, o.hfvc.wall_snap, 0.0, &pose);
    if (fit != ShelfFit::kInside) {
      const FilterReason why = fit == ShelfFit::kIntersects ? FilterReason::kSubgoalIntersectsShelf
                                                            : FilterReason::kSubgoalOffFloor;
      ++set->filtered[why];
      set->rejected_poses.push_back({SkillKind::kHfvc, c.pose, c.label, why});
      continue;
    }
    SubgoalPose s;
    s.kind = SkillKind::kHfvc;
    s.pose = pose;
    s.label = c.label;
    s.changes_stable_pose = c.changes_stable_pose;
    kept.push_back(static_cast<int>(set->subgoals.size()));
    set->subgoals.push_back(s);
  }
  set->hfvc_subgoals_kept += static_cast<int>(kept.size());

  // Contact points: the pre-contact hand pose does not depend on the subgoal.
  struct Contact {
    int index;
    Eigen::Vector3d point, normal;
    Eigen::VectorXd q;
    std::vector<Pose> contact_tcp;  // free hand poses moved onto the contact point
    std::vector<int> gripper;       // the skill's candidates clear at the contact (stage 1)
  };
  std::unique_ptr<HfvcApproachPlanner> skill_hand;
  if (o.reach.skill_gripper_check)
    skill_hand = std::make_unique<HfvcApproachPlanner>(skill_planning_scene(ctx), SkillOptions{});
  std::vector<Contact> contacts;
  set->contact_candidates += static_cast<int>(data.grid.size());
  const Pose& T = ctx.object_pose;
  for (size_t i = 0; i < data.grid.size(); ++i) {
    Contact c{
        static_cast<int>(i), T * data.grid[i].point, T.linear() * data.grid[i].normal, {}, {}, {}};
    std::vector<Pose> free;
    const ReachStatus r =
        reach.precontact(c.point, c.normal, &c.q, o.reach.max_carried_poses > 0 ? &free : nullptr);
    for (Pose& P : free) {
      P.translation() -= o.reach.precontact_offset * c.normal;
      c.contact_tcp.push_back(P);
    }
    bool reachable = r == ReachStatus::kOk;
    FilterReason why = r == ReachStatus::kCollides ? FilterReason::kPrecontactCollides
                                                   : FilterReason::kPrecontactUnreachable;
    if (reachable && skill_hand) {
      c.gripper = skill_hand->gripper_clear_at_contact(data.grid[i].point, data.grid[i].normal,
                                                       std::max(1, o.reach.max_carried_poses));
      reachable = !c.gripper.empty();
      why = FilterReason::kPrecontactCollides;
    }
    CheckedContact checked{c.index, c.point, c.normal, reachable, why};
    if (!checked.kept) ++set->filtered[checked.reason];
    set->contacts.push_back(checked);
    if (checked.kept) contacts.push_back(std::move(c));
  }
  set->contacts_kept += static_cast<int>(contacts.size());

  std::unique_ptr<HfvcApproachPlanner> exact;
  if (o.reach.exact_hfvc_approach) {
    exact = std::make_unique<HfvcApproachPlanner>(skill_planning_scene(ctx), SkillOptions{});
  }
  const HfvcSkillScene scene = synthesis_scene(ctx);
  for (const int s : kept) {
    SubgoalPose& sg = set->subgoals[static_cast<size_t>(s)];
    // The hand contact sticks: the hand moves rigidly with the object, as far as the skill
    // follows it (a topple's object falls the rest of the way).
    const Pose carry = hfvc_followed_pose(T, sg.pose, o.hfvc.skill) * T.inverse();
    for (const Contact& c : contacts) {
      const SurfacePoint& sp = data.grid[static_cast<size_t>(c.index)];
      if (skill_hand && o.reach.max_carried_poses > 0) {
        if (!skill_hand->gripper_clear_when_carried(sp.point, sp.normal, c.gripper, sg.pose)) {
          ++set->filtered[FilterReason::kCarriedHandCollides];
          continue;
        }
      } else if (!skill_hand && !c.contact_tcp.empty()) {
        bool clear = false;
        for (const Pose& P : c.contact_tcp)
          if ((clear = reach.hand_clear_of_shelf(carry * P))) break;
        if (!clear) {
          ++set->filtered[FilterReason::kCarriedHandCollides];
          continue;
        }
      }
      SkillParameter p;
      p.kind = SkillKind::kHfvc;
      p.subgoal = sg.pose;
      p.subgoal_index = s;
      p.type =
          hfvc_type(contact_side(c.normal, o.types), motion_kind(T, sg.pose, c.normal, o.types));
      char buf[96];
      std::snprintf(buf, sizeof buf, "hfvc sg%d %s c%d %s", s, sg.label.c_str(), c.index,
                    sp.face.c_str());
      p.label = buf;
      p.hfvc.label = p.label;
      p.hfvc.contact_point = sp.point;
      p.hfvc.contact_normal = sp.normal;
      p.hfvc.subgoal = sg.pose;
      p.contact_index = c.index;
      p.contact_world = c.point;
      p.normal_world = c.normal;
      p.q_start = c.q;
      if (o.hfvc.check_synthesis && !hfvc_start_synthesis(scene, p.hfvc, o.hfvc.skill, T).ok()) {
        ++set->filtered[FilterReason::kSynthesisInfeasible];
        continue;
      }
      if (exact && !exact->plan(p.hfvc).feasible) {
        ++set->filtered[FilterReason::kApproachInfeasible];
        continue;
      }
      ++sg.parameters;
      set->parameters.push_back(std::move(p));
    }
  }
}

}  // namespace shelfplan
