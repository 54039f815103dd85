#pragma once
// `shelfplan-gi`: shelfplan's OWN implementation (not a wrapper of any library) of the dual
// active-set method of Goldfarb and Idnani (Math. Programming 27, 1983) on dense Eigen
// matrices, for the small strictly convex QPs of HFVC synthesis (6–60 variables) where the
// library backends' set-up costs dominate. P must be positive definite (a Cholesky factor
// exists and is not numerically singular); cones are not taken. Equality rows enter first,
// then the most violated inequality (rows and bounds) is added per step, with the partial
// steps that drop constraints whose multipliers would change sign. It proves infeasibility
// (no primal or dual step exists) and, with P ≻ 0, a problem is never unbounded. Duals are
// the active-set multipliers. Measured against the other backends by the same conformance
// suite and benchmarks.
#include "optim/solver.h"

namespace shelfplan {

const Solver& goldfarb_idnani_solver();

}  // namespace shelfplan
