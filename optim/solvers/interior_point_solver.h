#pragma once
// `shelfplan-ipm`: shelfplan's OWN implementation (not a wrapper of any library) of a proximal
// primal-dual interior-point method for convex QPs, after PIQP (Schwan, Jiang, Kuhn, Jones,
// "PIQP: A Proximal Interior-Point Quadratic Programming Solver", CDC 2023): Ruiz equilibration
// and cost scaling, equalities (l = u, lb = ub), one- and two-sided rows and bounds (infinite
// sides skipped), Mehrotra predictor-corrector steps on the proximally regularised KKT system
// (quasi-definite, so a sparse LDLᵀ with AMD ordering always exists), iterative refinement,
// and termination on the unscaled residuals with the public definitions (optim/solver.h).
// P may be singular (LPs too); cones are not taken. Proves infeasibility and unboundedness by
// Farkas-type certificates built from the iterates' steps.
#include "optim/solver.h"

namespace shelfplan {

const Solver& interior_point_solver();

}  // namespace shelfplan
