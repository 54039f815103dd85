#include "engine/skills/skill_parameter.h"

#include <chrono>
#include <cmath>

#include "engine/skills/generators.h"
#include "engine/skills/reach_check.h"
#include "geometry/cpu_clock.h"
#include "geometry/scene.h"
#include "sim/skill_parameters.h"

namespace shelfplan {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Why the context cannot be used ("" when it can).
std::string context_problem(const SkillContext& c) {
  if (!c.primitive.size.allFinite() || c.primitive.size.minCoeff() <= 0)
    return "primitive size must be positive";
  if (c.primitive.type == PrimitiveType::kCylinder &&
      std::abs(c.primitive.size.x() - c.primitive.size.y()) > 1e-9)
    return "a cylinder's size must be (diameter, diameter, height)";
  if (!c.object_pose.matrix().allFinite() || !c.robot_base.matrix().allFinite())
    return "object or robot pose is not finite";
  if (std::abs(c.object_pose.linear().determinant() - 1) > 1e-6)
    return "object pose rotation is not a rotation";
  // Perception leaves a few mm; a state farther outside the free space is not one to act from.
  const std::string bad = placement_violation(c.shelf, c.primitive, c.object_pose, 0.02);
  if (!bad.empty()) return "object pose outside the shelf: " + bad;
  return "";
}

}  // namespace

PlanningScene skill_planning_scene(const SkillContext& ctx) {
  ObjectSpec object;
  object.primitive = ctx.primitive;
  PlanningScene scene = planning_scene(ctx.robot_base, ctx.shelf, object, ctx.object_pose);
  if (ctx.robot) scene.model = ctx.robot;
  return scene;
}

const char* to_string(FilterReason r) {
  switch (r) {
    case FilterReason::kSubgoalIntersectsShelf:
      return "subgoal_intersects_shelf";
    case FilterReason::kSubgoalOffFloor:
      return "subgoal_off_floor";
    case FilterReason::kSubgoalSymmetricDuplicate:
      return "subgoal_symmetric_duplicate";
    case FilterReason::kPrecontactCollides:
      return "precontact_collides";
    case FilterReason::kPrecontactUnreachable:
      return "precontact_unreachable";
    case FilterReason::kCarriedHandCollides:
      return "carried_hand_collides";
    case FilterReason::kApproachInfeasible:
      return "approach_infeasible";
    case FilterReason::kSynthesisInfeasible:
      return "synthesis_infeasible";
    case FilterReason::kGraspFromBelowOrBehind:
      return "grasp_from_below_or_behind";
    case FilterReason::kGraspCollides:
      return "grasp_collides";
    case FilterReason::kGraspUnreachable:
      return "grasp_unreachable";
    case FilterReason::kGraspMotionInfeasible:
      return "grasp_motion_infeasible";
    case FilterReason::kPlacementCollides:
      return "placement_collides";
    case FilterReason::kPlacementOffFloor:
      return "placement_off_floor";
    case FilterReason::kPlacementNoGrasp:
      return "placement_no_grasp";
    case FilterReason::kPlacementMotionInfeasible:
      return "placement_motion_infeasible";
  }
  return "?";
}

const char* unit_of(FilterReason r) {
  switch (r) {
    case FilterReason::kSubgoalIntersectsShelf:
    case FilterReason::kSubgoalOffFloor:
    case FilterReason::kSubgoalSymmetricDuplicate:
      return "subgoal";
    case FilterReason::kPrecontactCollides:
    case FilterReason::kPrecontactUnreachable:
      return "contact";
    case FilterReason::kCarriedHandCollides:
    case FilterReason::kApproachInfeasible:
    case FilterReason::kSynthesisInfeasible:
      return "parameter";
    case FilterReason::kGraspFromBelowOrBehind:
    case FilterReason::kGraspCollides:
    case FilterReason::kGraspUnreachable:
    case FilterReason::kGraspMotionInfeasible:
      return "grasp";
    default:
      return "placement";
  }
}

const char* to_string(SkillSelection s) {
  switch (s) {
    case SkillSelection::kHfvc:
      return "hfvc";
    case SkillSelection::kPickPlace:
      return "pick-place";
    case SkillSelection::kAll:
      return "all";
  }
  return "?";
}

const char* to_string(ParameterStatus s) {
  switch (s) {
    case ParameterStatus::kOk:
      return "ok";
    case ParameterStatus::kNoParameters:
      return "no_parameters";
    case ParameterStatus::kBadContext:
      return "bad_context";
  }
  return "?";
}

int ParameterSet::count(SkillKind kind) const {
  int n = 0;
  for (const SkillParameter& p : parameters) n += p.kind == kind;
  return n;
}

const PrimitiveData& primitive_data(const Primitive& primitive, const GraspOptions& grasps) {
  // One entry per thread: the planner and the data generator call with one primitive many
  // times in a row (at hypothetical states, for every sampled scene state).
  thread_local PrimitiveData cache;
  thread_local bool valid = false;
  if (!valid || cache.primitive.type != primitive.type || cache.primitive.size != primitive.size ||
      cache.grasp_options != grasps) {
    cache.primitive = primitive;
    cache.grasp_options = grasps;
    cache.grid = contact_grid(primitive);
    cache.grasps = antipodal_grasps(primitive, grasps);
    valid = true;
  }
  return cache;
}

ParameterSet generate_parameters(const SkillContext& context, const ParameterOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  ParameterSet set;
  const std::string bad = context_problem(context);
  if (!bad.empty()) {
    set.status = ParameterStatus::kBadContext;
    set.message = bad;
    return set;
  }
  const PrimitiveData* data = nullptr;
  try {
    data = &primitive_data(context.primitive, options.pick_place.grasps);
  } catch (const std::exception& e) {  // inconsistent grasp options (sim/grasp.h)
    set.status = ParameterStatus::kBadContext;
    set.message = e.what();
    return set;
  }
  ReachChecker reach(context, options.reach, options.ik);
  if (options.skills != SkillSelection::kPickPlace) {
    const auto t = std::chrono::steady_clock::now();
    add_hfvc_parameters(context, options, *data, reach, &set);
    set.hfvc_time_s = seconds_since(t);
  }
  if (options.skills != SkillSelection::kHfvc) {
    const auto t = std::chrono::steady_clock::now();
    add_pick_place_parameters(context, options, *data, reach, &set);
    set.pick_place_time_s = seconds_since(t);
  }
  for (const SkillParameter& p : set.parameters) ++set.by_type[p.type];
  set.ik_calls = reach.ik_calls();
  if (set.parameters.empty()) {
    set.status = ParameterStatus::kNoParameters;
    set.message = "every candidate was filtered out";
  } else {
    set.message = std::to_string(set.parameters.size()) + " parameters";
  }
  set.time_s = seconds_since(t0);
  set.cpu_time_s = process_cpu_seconds() - cpu0;
  return set;
}

SkillParameter rebase_parameter(const SkillParameter& p, const Pose& perceived,
                                const Pose& actual) {
  SkillParameter out = p;
  if (p.kind == SkillKind::kHfvc) {
    out.hfvc = rebase_hfvc(p.hfvc, perceived, actual);
    out.subgoal = out.hfvc.subgoal;
  } else {
    out.pick_place = rebase_pick_place(p.pick_place, perceived, actual);
    out.subgoal = out.pick_place.placement;
  }
  return out;
}

}  // namespace shelfplan
