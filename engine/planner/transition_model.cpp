#include "engine/planner/transition_model.h"

#include <filesystem>

#include "engine/planner/model_input.h"

namespace shelfplan {
namespace {

class SubgoalTransition : public TransitionModel {
 public:
  std::string name() const override { return "subgoal"; }
  TransitionResult predict(const PlanningState&,
                           const std::vector<Action>& actions) const override {
    TransitionResult r;
    r.poses.reserve(actions.size());
    for (const Action& a : actions) r.poses.push_back(a.subgoal);
    return r;
  }
};

// The dyn variant's reached-pose head (a planar delta applied to the subgoal), one batched
// forward pass per state. Pick-and-place actions keep their placement: the model learns HFVC
// executions only.
class DynTransition : public TransitionModel {
 public:
  explicit DynTransition(precondition::PreconditionModel model) : model_(std::move(model)) {}
  std::string name() const override { return "dyn"; }
  TransitionResult predict(const PlanningState& state,
                           const std::vector<Action>& actions) const override {
    TransitionResult r;
    for (const Action& a : actions) r.poses.push_back(a.subgoal);
    std::vector<size_t> index;
    const std::vector<precondition::HfvcParameter> params = model_hfvc_parameters(actions, &index);
    if (params.empty()) return r;
    const precondition::ScoreResult s = model_.score(model_state_cloud(state), params);
    if (!s.ok() || s.reached.size() != params.size()) {
      r.ok = false;
      r.message = std::string("transition model dyn: ") + precondition::to_string(s.status) + ": " +
                  (s.ok() ? "no reached poses from the model" : s.message);
      return r;
    }
    for (size_t k = 0; k < index.size(); ++k) r.poses[index[k]] = s.reached[k];
    return r;
  }

 private:
  precondition::PreconditionModel model_;
};

struct TransitionEntry {
  std::string name;
  std::unique_ptr<TransitionModel> (*make)(const TransitionConfig&, std::string*);
};

std::unique_ptr<TransitionModel> make_subgoal(const TransitionConfig&, std::string*) {
  return std::make_unique<SubgoalTransition>();
}

std::unique_ptr<TransitionModel> make_dyn(const TransitionConfig& config, std::string* error) {
  const std::string path = config.model_path.empty() ? default_dyn_model_path() : config.model_path;
  precondition::PreconditionModel model;
  const precondition::ModelResult r = model.load(path);
  if (!r.ok()) {
    *error = "transition model dyn: cannot load the dyn model " + path + ": " + r.message +
             " (train one with `shelfplan train --variant dyn --out " + path +
             "`, or pass one with --dyn-model)";
    return nullptr;
  }
  if (model.info().variant != precondition::ModelVariant::kDyn) {
    *error = "transition model dyn: " + path + " is a " +
             precondition::to_string(model.info().variant) +
             " model without the reached-pose head; dyn needs one trained with `shelfplan "
             "train --variant dyn`";
    return nullptr;
  }
  return std::make_unique<DynTransition>(std::move(model));
}

const std::vector<TransitionEntry>& registry() {
  static const std::vector<TransitionEntry> entries = {
      {"subgoal", &make_subgoal},
      {"dyn", &make_dyn},
  };
  return entries;
}

}  // namespace

std::string default_dyn_model_path() {
  return (std::filesystem::path(precondition::default_model_path()).parent_path() / "hfvc_dyn.spm")
      .string();
}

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
