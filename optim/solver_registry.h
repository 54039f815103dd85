#pragma once
// Solvers by name, and the `auto` choice by problem type (an ordered preference list, as
// Drake's ChooseBestSolver).
#include <string>
#include <vector>

#include "optim/solver.h"

namespace shelfplan {

constexpr const char* kDefaultSolverName = "ipopt";

// Every registered backend, in a fixed order.
const std::vector<const Solver*>& all_solvers();
// nullptr when no solver has that name.
const Solver* find_solver(const std::string& name);
std::vector<std::string> solver_names();  // includes "auto"
// The first available solver of the preference list that accepts `qp`.
const Solver* choose_solver(const QuadraticProgram& qp);
// Resolves a --solver value: a name, "auto" (choose_solver) or "" (the default, ipopt).
// Throws std::invalid_argument listing the names when unknown.
const Solver& resolve_solver(const std::string& name, const QuadraticProgram& qp);

}  // namespace shelfplan
