#include "optim/solver_registry.h"

#include <stdexcept>

#include "optim/solvers/ceres_solver.h"
#include "optim/solvers/cgal_exact_solver.h"
#include "optim/solvers/clp_solver.h"
#include "optim/solvers/goldfarb_idnani_solver.h"
#include "optim/solvers/interior_point_solver.h"
#include "optim/solvers/ipopt_solver.h"
#include "optim/solvers/nlopt_slsqp_solver.h"

namespace shelfplan {

const std::vector<const Solver*>& all_solvers() {
  static const std::vector<const Solver*> solvers = {
      &ipopt_solver(), &nlopt_slsqp_solver(),     &cgal_exact_solver(),     &ceres_solver(),
      &clp_solver(),   &goldfarb_idnani_solver(), &interior_point_solver(),
  };
  return solvers;
}

const Solver* find_solver(const std::string& name) {
  for (const Solver* s : all_solvers())
    if (s->name() == name) return s;
  return nullptr;
}

std::vector<std::string> solver_names() {
  std::vector<std::string> names;
  for (const Solver* s : all_solvers()) names.push_back(s->name());
  names.push_back("auto");
  return names;
}

const Solver* choose_solver(const QuadraticProgram& qp) {
  // Measured (docs/solver-benchmark.md): shelfplan-gi is the fastest and exact to rounding on
  // strictly convex linearly constrained QPs (it declines anything else), shelfplan-ipm
  // solves 62/62 of the dense Maros–Meszaros subset at 1e-6 (Ipopt 47/62) in an eighth of Ipopt's
  // shifted geometric mean time but takes no cones, Ipopt takes every convex QP including
  // cones. A backend that declines the problem (unsupported_reason) is skipped.
  static const char* const kPreference[] = {"shelfplan-gi", "shelfplan-ipm", "ipopt", "clp",
                                            "nlopt-slsqp"};
  for (const char* name : kPreference) {
    const Solver* s = find_solver(name);
    if (s && s->available() && s->unsupported_reason(qp).empty()) return s;
  }
  return nullptr;
}

const Solver& resolve_solver(const std::string& name, const QuadraticProgram& qp) {
  if (name.empty()) {
    const Solver* s = find_solver(kDefaultSolverName);
    if (!s) throw std::logic_error("default solver is not registered");
    return *s;
  }
  if (name == "auto") {
    const Solver* s = choose_solver(qp);
    if (!s) throw std::invalid_argument("no registered solver accepts this problem");
    return *s;
  }
  if (const Solver* s = find_solver(name)) return *s;
  std::string list;
  for (const std::string& n : solver_names()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown solver '" + name + "' (known: " + list + ")");
}

}  // namespace shelfplan
