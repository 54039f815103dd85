#pragma once
// The planner's successor function: the skill parameters applicable in a planning state. The
// real one wraps engine/skills' parameter generation (skill_action_generator.h); tests plug in
// synthetic ones.
#include <memory>
#include <vector>

#include "engine/planner/action.h"
#include "engine/planner/planning_state.h"

namespace shelfplan {

// The skills a method may use (e.g. only-pick-place).
struct SkillMask {
  bool hfvc = true, pick_place = true;
  bool allows(SkillKind kind) const { return kind == SkillKind::kHfvc ? hfvc : pick_place; }
};

class ActionGenerator {
 public:
  virtual ~ActionGenerator() = default;
  // Every candidate action from `state` (collision-filtered by the generator). Deterministic,
  // and a function of state.primitive and state.pose only (with `goal` and `skills`): the
  // planner reuses the answer for a pose it already expanded in the same planning call.
  // `goal` lets a generator add goal-directed subgoals (a placement at the goal, a last push
  // onto it); without them a grid of subgoals would almost never land within 1.5 cm of it.
  // `skills`: the skills asked for; a generator should not spend time on the others (the
  // planner drops any that come back anyway).
  virtual std::vector<Action> generate(const PlanningState& state, const Pose& goal,
                                       const SkillMask& skills) const = 0;
};

}  // namespace shelfplan
