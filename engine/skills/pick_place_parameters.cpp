// Pick-and-place parameters (appendix D.1): placements on a floor grid, with planar rotations
// and the neighbouring stable poses, each with the best-ranked grasps that are collision-free
// and reachable both where the object is and where it is placed, and (ReachOptions) whose
// whole motion the skill's own planner finds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/skills/generators.h"
#include "engine/skills/subgoals.h"
#include "sim/panda.h"
#include "sim/pick_place_skill.h"

namespace shelfplan {
namespace {

Pose shifted(const Pose& T, const Eigen::Vector3d& d) {
  Pose out = T;
  out.translation() += d;
  return out;
}

struct Orientation {
  Eigen::Matrix3d rotation;
  std::string label;
  bool toppled = false;
};

std::vector<Orientation> placement_orientations(const SkillContext& ctx,
                                                const PickPlaceGenerationOptions& o) {
  std::vector<Orientation> out;
  const bool symmetric = is_upright_cylinder(ctx.primitive, ctx.object_pose);
  for (const double rot : o.planar_rotations) {
    if (symmetric && std::abs(rot) > 1e-9) continue;  // the same shape
    char buf[32];
    std::snprintf(buf, sizeof buf, "yaw%+.0f", rot * 180 / M_PI);
    out.push_back({Eigen::AngleAxisd(rot, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                       ctx.object_pose.linear(),
                   buf, false});
  }
  if (o.neighbouring_stable_poses)
    for (const PoseCandidate& c : toppled_poses(ctx.primitive, ctx.object_pose))
      out.push_back({c.pose.linear(), c.label, true});
  return out;
}

// The skill's planner as execute_pick_place builds it (SkillOptions defaults, the arm at the
// ready posture), with this generator's pre-grasp clearance.
std::unique_ptr<PickPlaceMotionPlanner> exact_pick_planner(const SkillContext& ctx,
                                                           const PickPlaceGenerationOptions& o) {
  PickPlaceOptions pp;
  pp.pregrasp_clearance = o.pregrasp_clearance;
  return std::make_unique<PickPlaceMotionPlanner>(skill_planning_scene(ctx), SkillOptions{}, pp);
}

double world_top(const Primitive& p, const Pose& T) {
  Eigen::Vector3d lo, hi;
  world_bounds(p, T, &lo, &hi);
  return hi.z();
}

struct PickCheck {
  bool done = false;
  ReachStatus status = ReachStatus::kUnreachable;
  Eigen::VectorXd q;
  PickPlaceMotion motion;  // the skill planner's pick (with ReachOptions::exact_pick_motion)
};

}  // namespace

void add_pick_place_parameters(const SkillContext& ctx, const ParameterOptions& opt,
                               const PrimitiveData& data, ReachChecker& reach, ParameterSet* set) {
  const PickPlaceGenerationOptions& o = opt.pick_place;
  const Pose& T_O = ctx.object_pose;

  // Grasps at the pick: every grasp is checked once (the counts stay complete).
  const size_t ng = data.grasps.size();
  set->grasp_candidates += static_cast<int>(ng);
  std::vector<PickCheck> pick(ng);
  std::vector<double> pick_cost(ng);
  std::unique_ptr<PickPlaceMotionPlanner> motion;
  if (opt.reach.exact_pick_motion) motion = exact_pick_planner(ctx, o);
  for (size_t g = 0; g < ng; ++g) {
    const Grasp& grasp = data.grasps[g];
    pick_cost[g] = shelf_approach_cost(T_O.linear() * grasp.approach);
    if (!std::isfinite(pick_cost[g])) {
      ++set->filtered[FilterReason::kGraspFromBelowOrBehind];
      continue;
    }
    const Pose G0 = T_O * grasp.object_T_tcp;
    const double back = grasp.depth + o.pregrasp_clearance;
    const Pose pre0 = shifted(G0, -back * G0.linear().col(2));
    const double finger_margin =
        std::min(opt.reach.collision_margin, 0.5 * (panda::kFingerMax - 0.5 * grasp.width));
    pick[g].status = reach.grasp(pre0, G0, finger_margin, &pick[g].q);
    pick[g].done = true;
    if (pick[g].status == ReachStatus::kOk && motion) {
      pick[g].motion = motion->plan_pick(grasp);
      if (!pick[g].motion.feasible) {
        pick[g].status = ReachStatus::kUnreachable;
        ++set->filtered[FilterReason::kGraspMotionInfeasible];
        continue;
      }
    }
    if (pick[g].status == ReachStatus::kOk) {
      ++set->grasps_kept;
    } else {
      ++set->filtered[pick[g].status == ReachStatus::kCollides ? FilterReason::kGraspCollides
                                                               : FilterReason::kGraspUnreachable];
    }
  }

  // Placements: grid x orientations, then the caller's extra poses.
  struct Candidate {
    Pose pose;
    std::string label;
    bool toppled;
  };
  std::vector<Candidate> placements;
  const std::vector<Orientation> orientations = placement_orientations(ctx, o);
  const double x0 = -ctx.shelf.depth() / 2 + o.grid_inset,
               x1 = ctx.shelf.depth() / 2 - o.grid_inset;
  const double y0 = -ctx.shelf.width() / 2 + o.grid_inset,
               y1 = ctx.shelf.width() / 2 - o.grid_inset;
  for (int i = 0; i < o.grid_x; ++i) {
    const double x = o.grid_x == 1 ? 0.5 * (x0 + x1) : x0 + (x1 - x0) * i / (o.grid_x - 1);
    for (int j = 0; j < o.grid_y; ++j) {
      const double y = o.grid_y == 1 ? 0.5 * (y0 + y1) : y0 + (y1 - y0) * j / (o.grid_y - 1);
      for (const Orientation& r : orientations) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "(%.2f,%.2f) %s", x, y, r.label.c_str());
        placements.push_back({make_pose(Eigen::Vector3d(x, y, 0), r.rotation), buf, r.toppled});
      }
    }
  }
  for (size_t k = 0; k < o.extra_placements.size(); ++k)
    placements.push_back({o.extra_placements[k], "extra" + std::to_string(k), false});
  set->placement_candidates += static_cast<int>(placements.size());

  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (Candidate& c : placements) {
    const double lifted = o.lift_height + o.place_clearance;
    ShelfFit fit = fit_in_shelf(ctx.shelf, ctx.primitive, o.placement_snap, o.wall_gap, &c.pose,
                                o.carried_object_margin);
    if (fit == ShelfFit::kInside && ctx.shelf.walls.top &&
        world_top(ctx.primitive, c.pose) + lifted > ctx.shelf.height() - o.carried_object_margin)
      fit = ShelfFit::kIntersects;
    if (fit != ShelfFit::kInside) {
      const FilterReason why = fit == ShelfFit::kIntersects ? FilterReason::kPlacementCollides
                                                            : FilterReason::kPlacementOffFloor;
      ++set->filtered[why];
      set->rejected_poses.push_back({SkillKind::kPickPlace, c.pose, c.label, why});
      continue;
    }
    // Grasps ranked as the skill ranks them (sim/pick_place_skill.cpp ranked_grasps): the
    // worse of the two approach directions, stable on ties.
    std::vector<std::pair<double, size_t>> ranked;
    for (size_t g = 0; g < ng; ++g) {
      if (!pick[g].done || pick[g].status != ReachStatus::kOk) continue;
      const double c1 = shelf_approach_cost(c.pose.linear() * data.grasps[g].approach);
      if (std::isfinite(c1)) ranked.emplace_back(std::max(pick_cost[g], c1), g);
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first - 1e-9; });
    int found = 0, motion_refused = 0;
    const int sg = static_cast<int>(set->subgoals.size());
    for (const auto& [cost, g] : ranked) {
      if (found >= o.grasps_per_placement) break;
      const Grasp& grasp = data.grasps[g];
      const Pose G1 = shifted(c.pose * grasp.object_T_tcp, o.place_clearance * up);
      const Pose post1 = shifted(G1, -(grasp.depth + o.pregrasp_clearance) * G1.linear().col(2));
      if (reach.place(G1, post1, nullptr) != ReachStatus::kOk) continue;
      if (motion && opt.reach.exact_place_motion &&
          !motion->plan_place(pick[g].motion, c.pose).feasible) {
        ++motion_refused;
        continue;
      }
      ++found;
      SkillParameter p;
      p.kind = SkillKind::kPickPlace;
      p.subgoal = c.pose;
      p.subgoal_index = sg;
      p.type = ParameterType::kPickPlace;
      char buf[128];
      std::snprintf(buf, sizeof buf, "pp sg%d %s g%zu", sg, c.label.c_str(), g);
      p.label = buf;
      p.pick_place.label = p.label;
      p.pick_place.grasp = grasp;
      p.pick_place.placement = c.pose;
      p.grasp_index = static_cast<int>(g);
      p.q_start = pick[g].q;
      set->parameters.push_back(std::move(p));
    }
    if (found == 0) {
      const FilterReason why = motion_refused > 0 ? FilterReason::kPlacementMotionInfeasible
                                                  : FilterReason::kPlacementNoGrasp;
      ++set->filtered[why];
      set->rejected_poses.push_back({SkillKind::kPickPlace, c.pose, c.label, why});
      continue;
    }
    SubgoalPose s;
    s.kind = SkillKind::kPickPlace;
    s.pose = c.pose;
    s.label = c.label;
    s.changes_stable_pose = c.toppled;
    s.parameters = found;
    set->subgoals.push_back(s);
    ++set->placements_kept;
  }
}

}  // namespace shelfplan
