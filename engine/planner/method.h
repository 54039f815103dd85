#pragma once
// The planning methods of the reference's experiments (section 5 and D.5): which scorer, which
// transition model, which skills, and whether to replan after every action. Registry by name:
// a new method is one line in method.cpp.
#include <string>
#include <vector>

namespace shelfplan {

struct Method {
  std::string name;
  std::string description;
  std::string scorer;                   // scorer registry name (engine/planner/scorer.h)
  std::string transition = "subgoal";   // transition model registry name
  bool hfvc = true, pick_place = true;  // skills the planner may use
  bool replan = true;                   // false: execute the whole first plan open loop, then stop
};

const std::vector<Method>& methods();
const Method* find_method(const std::string& name);  // null when unknown
std::vector<std::string> method_names();

}  // namespace shelfplan
