#pragma once
// The planner's successor function: the skill parameters applicable in a planning state. The
// real one wraps engine/skills' parameter generation (skill_action_generator.h); tests plug in
// synthetic ones.
#include <memory>
#include <vector>

#include "engine/planner/action.h"
#include "engine/planner/planning_state.h"

namespace shelfplan {

class ActionGenerator {
 public:
  virtual ~ActionGenerator() = default;
  // Every candidate action from `state` (collision-filtered by the generator). Deterministic.
  // `goal` lets a generator add goal-directed subgoals (a placement at the goal, a last push
  // onto it); without them a grid of subgoals would almost never land within 1.5 cm of it.
  virtual std::vector<Action> generate(const PlanningState& state, const Pose& goal) const = 0;
};

}  // namespace shelfplan
