// `always`: every parameter is predicted to succeed (the reference's No-PC ablation).
#include "engine/planner/scorer.h"

namespace shelfplan {
namespace {

class AlwaysScorer : public Scorer {
 public:
  std::string name() const override { return "always"; }
  ScoreResult score(const PlanningState&, const std::vector<Action>& actions) override {
    ScoreResult r;
    r.p.assign(actions.size(), 1.0);
    return r;
  }
};

}  // namespace

std::unique_ptr<Scorer> make_always_scorer(const ScorerConfig&, std::string*) {
  return std::make_unique<AlwaysScorer>();
}

}  // namespace shelfplan
