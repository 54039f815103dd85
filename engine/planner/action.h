#pragma once
// A planner action is one skill parameter of engine/skills (HFVC subgoal + contact, or
// pick-and-place grasp + placement), generated from the perceived primitive of a state. Its
// `subgoal` is the object pose it aims at: the subgoal transition model's prediction.
#include <string>

#include "engine/skills/skill_parameter.h"

namespace shelfplan {

using Action = SkillParameter;

// Key of an action's subgoal pose: actions with equal keys reach the same subgoal (through
// different contacts or grasps) and compete in the per-subgoal pruning. Poses within 1 mm and
// ~0.6 deg share a key.
std::string subgoal_key(const Pose& subgoal);

}  // namespace shelfplan
