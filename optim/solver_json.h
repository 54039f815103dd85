#pragma once
// JSON forms of solver descriptions and results, shared by the `solvers`, `qp` and
// `bench-solvers` commands (non-finite numbers become null).
#include <nlohmann/json.hpp>

#include "optim/solver.h"

namespace shelfplan {

nlohmann::json capabilities_to_json(const SolverCapabilities& caps);
// Comma-separated names of the declared capabilities ("linear, equality, bounds, cones, ...").
std::string capabilities_summary(const SolverCapabilities& caps);
// {name, version, available, capabilities}
nlohmann::json solver_to_json(const Solver& solver);
// {solver, status, message, objective, primal_residual, dual_residual, duality_gap,
//  iterations, solve_time_s, x, and y, z when the solver gave duals}
nlohmann::json result_to_json(const SolverResult& result);

}  // namespace shelfplan
