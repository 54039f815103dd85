#pragma once
// Appendix C's pruning: of the actions that reach the same subgoal pose (different contacts or
// grasps), keep one, sampled with probability softmax(p / temperature) over their predicted
// success probabilities. Seeded through the caller's generator.
#include <random>
#include <vector>

#include "engine/planner/action.h"

namespace shelfplan {

// Indices into `actions` of the kept ones, one per subgoal key, in order of first appearance.
// `p` may be empty (uniform sampling: for scorers that run only on the survivors).
std::vector<size_t> prune_per_subgoal(const std::vector<Action>& actions,
                                      const std::vector<double>& p, double temperature,
                                      std::mt19937_64& rng);

}  // namespace shelfplan
