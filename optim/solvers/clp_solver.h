#pragma once
// `clp`: COIN-OR CLP on quadratic objectives (a ClpQuadraticObjective), by default with its
// primal-dual barrier without crossover (ClpSimplex::barrier(false)); backend option
// algorithm=primal selects CLP's quadratic primal simplex (worse on Maros–Meszaros: it stops
// at suboptimal points on QAFIRO and DUALC1), barrier-crossover the barrier with crossover. Takes
// rows l ≤ Ax ≤ u natively, bounds natively, no cones. Duals are CLP's row duals and reduced costs,
// mapped to the benchmark convention (y = −π, z = −d).
#include "optim/solver.h"

namespace shelfplan {

const Solver& clp_solver();

}  // namespace shelfplan
