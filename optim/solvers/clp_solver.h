#pragma once
// `clp`: COIN-OR CLP on quadratic objectives (a ClpQuadraticObjective) with its quadratic
// primal simplex (ClpSimplex::primal). Takes rows l ≤ Ax ≤ u and bounds natively, no cones.
// Backend option algorithm=barrier (or barrier-crossover) selects CLP's barrier instead: more
// accurate on many Maros–Meszaros problems, but it reports infeasible QPs as solved and aborts
// the process on unbounded ones (an assertion inside CLP 1.17.6), so it is opt-in only. Duals are
// CLP's row duals and reduced costs, mapped to the benchmark convention (y = −π, z = −d).
#include "optim/solver.h"

namespace shelfplan {

const Solver& clp_solver();

}  // namespace shelfplan
