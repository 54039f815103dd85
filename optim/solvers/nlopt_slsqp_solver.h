#pragma once
// `nlopt-slsqp`: NLopt's SLSQP (Kraft's dense sequential least-squares QP), the light-weight
// backend for tiny problems. Rows of A become NLopt vector constraints (equalities and the
// finite sides of inequalities), bounds are NLopt bounds, cones the smooth pair t ≥ 0,
// ‖Gx + h‖² − t² ≤ 0. NLopt returns no multipliers: shelfplan estimates them from the active set
// at x (optim/solvers/active_set_duals.h) and the message says so. SLSQP cannot tell an
// infeasible or unbounded problem from a numerical failure; it reports numerical_error then.
#include "optim/solver.h"

namespace shelfplan {

const Solver& nlopt_slsqp_solver();

}  // namespace shelfplan
