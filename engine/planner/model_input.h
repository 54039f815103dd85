#pragma once
// What optim/precondition's model reads from a planning state and its actions, shared by the
// `learned` scorer and the `dyn` transition model.
#include <vector>

#include "engine/planner/action.h"
#include "engine/planner/planning_state.h"
#include "optim/precondition/precondition_model.h"

namespace shelfplan {

precondition::StateCloud model_state_cloud(const PlanningState& state);

// The HFVC actions of `actions` as model parameters; `index` receives their positions.
std::vector<precondition::HfvcParameter> model_hfvc_parameters(const std::vector<Action>& actions,
                                                               std::vector<size_t>* index);

}  // namespace shelfplan
