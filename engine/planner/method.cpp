#include "engine/planner/method.h"

namespace shelfplan {

const std::vector<Method>& methods() {
  static const std::vector<Method> all = {
      {"ours", "learned preconditions, subgoal transitions, both skills, replanning", "learned"},
      {"no-pc", "no preconditions (p = 1), both skills, replanning", "always"},
      {"only-pick-place", "learned preconditions, pick-and-place only", "learned", "subgoal", false,
       true},
      {"no-replan", "learned preconditions, the first plan executed open loop", "learned",
       "subgoal", true, true, false},
      {"est-primitive", "preconditions simulated on the perceived primitive", "est-primitive"},
      {"dyn", "learned preconditions and learned transitions (reached pose)", "learned", "dyn"},
  };
  return all;
}

const Method* find_method(const std::string& name) {
  for (const Method& m : methods())
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const Method& m : methods()) names.push_back(m.name);
  return names;
}

}  // namespace shelfplan
