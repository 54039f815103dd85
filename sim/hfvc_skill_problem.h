#pragma once
// The HFVC synthesis problem the skill solves at an object pose, in one place: the skill builds
// it from its World, and parameter generation (engine/skills) builds the same problem from the
// perceived primitive to drop, before anything moves, the parameters whose controller cannot be
// synthesised at the start (the skill would end with synthesis_failed after 0 simulated steps).
#include <string>

#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"
#include "optim/hfvc/hfvc_synthesis.h"
#include "sim/skill_options.h"

namespace shelfplan {

struct HfvcParameter;
class World;

// What the synthesis needs to know of the scene besides the parameter.
struct HfvcSkillScene {
  Primitive primitive;           // in the frame the parameter's contact point is given in
  double mass = 0.1;             // kg
  Shelf shelf;                   // its planes are the environment contacts
  double env_friction = 0.5;     // object-shelf Coulomb coefficient
  double finger_friction = 1.0;  // the pads' true coefficient (WorldOptions::finger_friction)
};

// The simulated scene as the skill sees it (true primitive, mass and frictions of `world`).
HfvcSkillScene hfvc_skill_scene(const World& world);

// The problem the skill synthesises with `parameter` from the object at the pose estimate
// `current`: the scene's object, mass, shelf and friction, the hand contact as a fingertip patch
// (SkillOptions::hand_patch_*), the hand friction of assumed_hand_friction (sim/hfvc_skill.h).
HfvcProblem hfvc_skill_problem(const HfvcSkillScene& scene, const HfvcParameter& parameter,
                               const SkillOptions& options, const Pose& current);
// The same for the simulated scene of `world` (what execute_hfvc solves).
HfvcProblem hfvc_skill_problem(const World& world, const HfvcParameter& parameter,
                               const SkillOptions& options, const Pose& current);

// The synthesis options for `problem`: SkillOptions::hfvc, with the pivot bound
// (SkillOptions::pivot_max_angular_acceleration) when the problem turns the object in its
// stable pose. The skill and the parameter generator's start check both take them from here.
HfvcOptions hfvc_skill_synthesis_options(const HfvcProblem& problem, const SkillOptions& options);

// With SkillOptions::refuse_start_press_above_cap, an ok start command whose press exceeds
// SkillOptions::max_hand_force becomes infeasible_force: the skill's cap would hold the whole
// motion below what the synthesis needs.
void refuse_press_above_cap(const SkillOptions& options, HfvcCommand* command);

// The skill's first synthesis, before it moves: ok, or why not (HfvcCommand's status/message).
HfvcCommand hfvc_start_synthesis(const HfvcSkillScene& scene, const HfvcParameter& parameter,
                                 const SkillOptions& options, const Pose& current);

}  // namespace shelfplan
