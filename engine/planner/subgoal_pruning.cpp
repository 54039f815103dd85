#include "engine/planner/subgoal_pruning.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace shelfplan {

std::vector<size_t> prune_per_subgoal(const std::vector<Action>& actions,
                                      const std::vector<double>& p, double temperature,
                                      std::mt19937_64& rng) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<size_t>> groups;
  for (size_t i = 0; i < actions.size(); ++i) {
    const std::string key = subgoal_key(actions[i].subgoal);
    auto [it, inserted] = groups.try_emplace(key);
    if (inserted) order.push_back(key);
    it->second.push_back(i);
  }
  std::vector<size_t> kept;
  kept.reserve(order.size());
  for (const std::string& key : order) {
    const std::vector<size_t>& g = groups[key];
    std::vector<double> w(g.size(), 1.0);
    if (!p.empty()) {
      double top = 0;
      for (size_t i : g) top = std::max(top, p[i]);
      // Shifted by the largest p so exp never overflows for small temperatures.
      for (size_t k = 0; k < g.size(); ++k) w[k] = std::exp((p[g[k]] - top) / temperature);
    }
    std::discrete_distribution<size_t> pick(w.begin(), w.end());
    kept.push_back(g[pick(rng)]);
  }
  return kept;
}

}  // namespace shelfplan
