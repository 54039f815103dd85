#include "engine/planner/transition_model.h"

namespace shelfplan {
namespace {

class SubgoalTransition : public TransitionModel {
 public:
  std::string name() const override { return "subgoal"; }
  std::vector<Pose> predict(const PlanningState&,
                            const std::vector<Action>& actions) const override {
    std::vector<Pose> poses;
    poses.reserve(actions.size());
    for (const Action& a : actions) poses.push_back(a.subgoal);
    return poses;
  }
};

struct TransitionEntry {
  std::string name;
  std::unique_ptr<TransitionModel> (*make)(const TransitionConfig&, std::string*);
};

std::unique_ptr<TransitionModel> make_subgoal(const TransitionConfig&, std::string*) {
  return std::make_unique<SubgoalTransition>();
}

// The learned reached-pose head (appendix D.4) is not wired in yet: the model target has no
// dyn scoring API on main. Registered so that the method exists and fails with a reason.
std::unique_ptr<TransitionModel> make_dyn(const TransitionConfig&, std::string* error) {
  *error =
      "transition model dyn: the learned dynamics head (optim/precondition, variant dyn) is not "
      "available in this build";
  return nullptr;
}

const std::vector<TransitionEntry>& registry() {
  static const std::vector<TransitionEntry> entries = {
      {"subgoal", &make_subgoal},
      {"dyn", &make_dyn},
  };
  return entries;
}

}  // namespace

std::unique_ptr<TransitionModel> make_transition_model(const std::string& name,
                                                       const TransitionConfig& config,
                                                       std::string* error) {
  for (const TransitionEntry& e : registry())
    if (e.name == name) return e.make(config, error);
  *error = "unknown transition model '" + name + "'";
  return nullptr;
}

std::vector<std::string> transition_model_names() {
  std::vector<std::string> names;
  for (const TransitionEntry& e : registry()) names.push_back(e.name);
  return names;
}

}  // namespace shelfplan
