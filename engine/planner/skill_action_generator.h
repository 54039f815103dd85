#pragma once
// The real successor function: engine/skills' parameter generation (HFVC subgoals x contact
// points, pick-and-place grasps x placements, collision-filtered) from the perceived primitive
// of a planning state, as planner actions.
#include <memory>

#include "engine/planner/action_generator.h"
#include "engine/task_problem.h"

namespace shelfplan {

std::unique_ptr<ActionGenerator> make_skill_action_generator(const TaskProblem& task);

}  // namespace shelfplan
