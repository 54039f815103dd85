#include "optim/solver_json.h"

#include <cmath>
#include <vector>

namespace shelfplan {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json vector(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v(i)));
  return a;
}

}  // namespace

nlohmann::json capabilities_to_json(const SolverCapabilities& c) {
  return {{"linear_constraints", c.linear_constraints},
          {"equality_constraints", c.equality_constraints},
          {"bounds", c.bounds},
          {"equalities_with_bounds", c.equalities_with_bounds},
          {"cones", c.cones},
          {"exact_arithmetic", c.exact_arithmetic},
          {"warm_start", c.warm_start},
          {"duals", c.duals},
          {"detects_infeasibility", c.detects_infeasibility},
          {"detects_unboundedness", c.detects_unboundedness},
          {"accuracy", c.accuracy}};
}

std::string capabilities_summary(const SolverCapabilities& c) {
  std::vector<std::string> parts;
  if (c.linear_constraints) parts.push_back("linear");
  if (c.equality_constraints) parts.push_back("equality");
  if (c.bounds) parts.push_back("bounds");
  if (c.cones) parts.push_back("cones");
  if (c.exact_arithmetic) parts.push_back("exact");
  if (c.warm_start) parts.push_back("warm-start");
  if (c.duals) parts.push_back("duals");
  std::string s;
  for (const std::string& p : parts) s += (s.empty() ? "" : ", ") + p;
  return s;
}

nlohmann::json solver_to_json(const Solver& s) {
  return {{"name", s.name()},
          {"version", s.version()},
          {"available", s.available()},
          {"capabilities", capabilities_to_json(s.capabilities())}};
}

nlohmann::json result_to_json(const SolverResult& r) {
  nlohmann::json j = {{"solver", r.solver},
                      {"status", to_string(r.status)},
                      {"message", r.message},
                      {"objective", number(r.objective)},
                      {"primal_residual", number(r.residuals.primal)},
                      {"dual_residual", number(r.residuals.dual)},
                      {"duality_gap", number(r.residuals.gap)},
                      {"iterations", r.iterations},
                      {"solve_time_s", r.solve_time_s},
                      {"x", vector(r.x)}};
  if (r.has_duals) {
    j["y"] = vector(r.y);
    j["z"] = vector(r.z);
  }
  return j;
}

}  // namespace shelfplan
