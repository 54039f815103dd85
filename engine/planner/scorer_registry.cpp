#include "engine/planner/scorer.h"

namespace shelfplan {

// Factories, each defined in its own file (always_scorer.cpp, ...).
std::unique_ptr<Scorer> make_always_scorer(const ScorerConfig&, std::string*);
std::unique_ptr<Scorer> make_est_primitive_scorer(const ScorerConfig&, std::string*);

std::unique_ptr<Scorer> make_learned_scorer(const ScorerConfig&, std::string*);

const std::vector<ScorerEntry>& scorer_registry() {
  static const std::vector<ScorerEntry> entries = {
      {"always", "p = 1 for every parameter (the No-PC baseline)", &make_always_scorer},
      {"est-primitive",
       "simulates each parameter in a Bullet world rebuilt from the perceived primitive",
       &make_est_primitive_scorer},
      {"learned", "the learned precondition model (optim/precondition)", &make_learned_scorer},
  };
  return entries;
}

std::unique_ptr<Scorer> make_scorer(const std::string& name, const ScorerConfig& config,
                                    std::string* error) {
  for (const ScorerEntry& e : scorer_registry())
    if (e.name == name) return e.make(config, error);
  std::string known;
  for (const std::string& n : scorer_names()) known += (known.empty() ? "" : ", ") + n;
  *error = "unknown scorer '" + name + "' (known: " + known + ")";
  return nullptr;
}

std::vector<std::string> scorer_names() {
  std::vector<std::string> names;
  for (const ScorerEntry& e : scorer_registry()) names.push_back(e.name);
  return names;
}

}  // namespace shelfplan
