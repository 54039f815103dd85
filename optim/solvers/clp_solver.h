#pragma once
// `clp`: COIN-OR CLP's simplex for quadratic objectives (ClpSimplex::primal with a
// ClpQuadraticObjective: a primal simplex / reduced-gradient method). Takes rows l ≤ Ax ≤ u
// natively, bounds natively, no cones. Duals are CLP's row duals and reduced costs, mapped to
// the benchmark convention (y = −π, z = −d).
#include "optim/solver.h"

namespace shelfplan {

const Solver& clp_solver();

}  // namespace shelfplan
