#pragma once
// Where the planner believes an action leaves the object. `subgoal`: exactly at the action's
// subgoal pose (the reference's transition model). Registry by name like the scorers.
#include <memory>
#include <string>
#include <vector>

#include "engine/planner/action.h"
#include "engine/planner/planning_state.h"

namespace shelfplan {

class TransitionModel {
 public:
  virtual ~TransitionModel() = default;
  virtual std::string name() const = 0;
  // Predicted object poses after each action from `state` (batched like the scorers).
  virtual std::vector<Pose> predict(const PlanningState& state,
                                    const std::vector<Action>& actions) const = 0;
};

struct TransitionConfig {
  std::string model_path;  // dyn: the learned model
};

// Null and *error set for an unknown name or a model that cannot be loaded.
std::unique_ptr<TransitionModel> make_transition_model(const std::string& name,
                                                       const TransitionConfig& config,
                                                       std::string* error);
std::vector<std::string> transition_model_names();

}  // namespace shelfplan
