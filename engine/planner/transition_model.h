#pragma once
// Where the planner believes an action leaves the object. `subgoal`: exactly at the action's
// subgoal pose (the reference's transition model). `dyn`: the reached pose predicted by the
// learned model's dyn variant (appendix D.4; the reference's Dyn ablation) for HFVC actions,
// the placement for pick-and-place (not modelled). Registry by name like the scorers.
#include <memory>
#include <string>
#include <vector>

#include "engine/planner/action.h"
#include "engine/planner/planning_state.h"

namespace shelfplan {

struct TransitionResult {
  bool ok = true;
  std::string message;      // why not ok
  std::vector<Pose> poses;  // one per action, in order
};

class TransitionModel {
 public:
  virtual ~TransitionModel() = default;
  virtual std::string name() const = 0;
  // Predicted object poses after each action from `state` (batched like the scorers).
  virtual TransitionResult predict(const PlanningState& state,
                                   const std::vector<Action>& actions) const = 0;
};

struct TransitionConfig {
  std::string model_path;  // dyn: the model file (empty: default_dyn_model_path())
};

// Where `dyn` looks for its model without one given: models/hfvc_dyn.spm in the source tree,
// next to the shipped precondition model (`shelfplan train --variant dyn --out` that file).
std::string default_dyn_model_path();

// Null and *error set for an unknown name or a model that cannot be loaded (dyn: a missing,
// corrupt or non-dyn model file, named in the message).
std::unique_ptr<TransitionModel> make_transition_model(const std::string& name,
                                                       const TransitionConfig& config,
                                                       std::string* error);
std::vector<std::string> transition_model_names();

}  // namespace shelfplan
