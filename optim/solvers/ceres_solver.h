#pragma once
// `ceres`: Ceres Solver (Levenberg–Marquardt, dense QR) on QPs whose objective is a least-squares
// ½‖Mx + b‖² (P = MᵀM positive semidefinite with q in the range of P; M from P's eigen
// decomposition). Equality constraints are eliminated by a null-space parameterisation
// x = x₀ + Nz (x₀ the minimum-norm solution, N an orthonormal null-space basis); variable
// bounds are Ceres parameter bounds. Anything else — inequality rows, cones, bounds together
// with equalities (they would become general inequalities in z), non-least-squares
// objectives — is unsupported, with the reason. Ceres returns no multipliers: shelfplan
// estimates them from the active set at x (optim/solvers/active_set_duals.h).
#include "optim/solver.h"

namespace shelfplan {

const Solver& ceres_solver();

}  // namespace shelfplan
