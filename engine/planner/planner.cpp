#include "engine/planner/planner.h"

namespace shelfplan {

std::unique_ptr<Planner> make_rta_star_planner();  // rta_star_planner.cpp

namespace {
struct PlannerEntry {
  std::string name;
  std::unique_ptr<Planner> (*make)();
};
const std::vector<PlannerEntry>& registry() {
  static const std::vector<PlannerEntry> entries = {
      {"rta-star", &make_rta_star_planner},
  };
  return entries;
}
}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kNoPlan:
      return "no_plan";
    case PlanStatus::kBudgetExhausted:
      return "budget_exhausted";
    case PlanStatus::kDepthLimited:
      return "depth_limited";
    case PlanStatus::kError:
      return "error";
  }
  return "?";
}

const char* to_string(FailureCost c) {
  switch (c) {
    case FailureCost::kReference:
      return "reference";
    case FailureCost::kStayPut:
      return "stay-put";
    case FailureCost::kStayFloor:
      return "stay-floor";
  }
  return "?";
}

bool parse_failure_cost(const std::string& s, FailureCost* out) {
  for (const FailureCost c : kFailureCosts)
    if (s == to_string(c)) {
      *out = c;
      return true;
    }
  return false;
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  for (const PlannerEntry& e : registry())
    if (e.name == name) return e.make();
  return nullptr;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const PlannerEntry& e : registry()) names.push_back(e.name);
  return names;
}

}  // namespace shelfplan
