#pragma once
// Internal to engine/skills: the two parameter generators behind generate_parameters() and the
// per-primitive cache they share.
#include <vector>

#include "engine/skills/reach_check.h"
#include "engine/skills/skill_parameter.h"
#include "geometry/contact_grid.h"
#include "sim/hfvc_skill_problem.h"
#include "sim/motion_planning.h"

namespace shelfplan {

// What depends only on the primitive (and the grasp options): computed once per primitive.
struct PrimitiveData {
  Primitive primitive;
  GraspOptions grasp_options;
  std::vector<SurfacePoint> grid;  // contact_grid(primitive)
  std::vector<Grasp> grasps;       // antipodal_grasps(primitive, grasp_options)
};

// The cached data for this primitive (per thread; recomputed when the primitive changes).
const PrimitiveData& primitive_data(const Primitive& primitive, const GraspOptions& grasps);

// The synthesis check's view of the scene (sim/hfvc_skill_problem.h) from the context.
HfvcSkillScene synthesis_scene(const SkillContext& context);

void add_hfvc_parameters(const SkillContext& context, const ParameterOptions& options,
                         const PrimitiveData& data, ReachChecker& reach, ParameterSet* set);
// The scene the skills' own planners (sim/hfvc_approach.h, sim/pick_place_skill.h) see from a
// context: the perceived primitive at its pose, the arm at the ready posture.
PlanningScene skill_planning_scene(const SkillContext& context);

void add_pick_place_parameters(const SkillContext& context, const ParameterOptions& options,
                               const PrimitiveData& data, ReachChecker& reach, ParameterSet* set);

}  // namespace shelfplan
