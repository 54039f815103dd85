// `learned`: the precondition model of optim/precondition (the reference's method). HFVC
// parameters are scored in one batched forward pass per state; pick-and-place parameters are
// not modelled (the reference learns HFVC preconditions only; their grasps and placements are
// already filtered by collision checks and IK in engine/skills) and get `pick_place_p`.
#include "engine/planner/model_input.h"
#include "engine/planner/scorer.h"

namespace shelfplan {

namespace {

constexpr double kPickPlaceP = 1.0;

class LearnedScorer : public Scorer {
 public:
  LearnedScorer(precondition::PreconditionModel model, ProbabilityCalibration calibration)
      : model_(std::move(model)), calibration_(calibration) {}
  std::string name() const override { return "learned"; }

  ScoreResult score(const PlanningState& state, const std::vector<Action>& actions) override {
    ScoreResult r;
    r.p.assign(actions.size(), kPickPlaceP);
    std::vector<size_t> index;
    const std::vector<precondition::HfvcParameter> params = model_hfvc_parameters(actions, &index);
    if (params.empty()) return r;
    const precondition::ScoreResult s = model_.score(model_state_cloud(state), params);
    if (!s.ok()) {
      r.ok = false;
      r.message =
          std::string("learned scorer: ") + precondition::to_string(s.status) + ": " + s.message;
      return r;
    }
    for (size_t k = 0; k < index.size(); ++k) r.p[index[k]] = calibration_(s.p[k]);
    return r;
  }

 private:
  precondition::PreconditionModel model_;
  ProbabilityCalibration calibration_;
};

}  // namespace

std::unique_ptr<Scorer> make_learned_scorer(const ScorerConfig& config, std::string* error) {
  const std::string path =
      config.model_path.empty() ? precondition::default_model_path() : config.model_path;
  precondition::PreconditionModel model;
  const precondition::ModelResult r = model.load(path);
  if (!r.ok()) {
    *error = "learned scorer: cannot load the precondition model " + path + ": " + r.message +
             " (train one with `shelfplan train`, pass it with --model, or pick a method that "
             "needs none: no-pc, est-primitive)";
    return nullptr;
  }
  return std::make_unique<LearnedScorer>(std::move(model), config.calibration);
}

}  // namespace shelfplan
