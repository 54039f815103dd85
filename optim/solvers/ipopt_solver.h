#pragma once
// `ipopt`: the default backend. Ipopt (interior point, MUMPS) through a TNLP with the exact,
// constant Hessian P and the constant Jacobian A. Second-order cones become the smooth pair
// t ≥ 0, t² − ‖Gx + h‖² ≥ 0 with t = cᵀx + d (the same convex set). Solves are serialised
// in the process: Ipopt 3.11's MUMPS is not thread-safe.
//
// Backend options (SolverOptions::backend) are passed to Ipopt as options: integers with
// SetIntegerValue, other numbers with SetNumericValue, the rest with SetStringValue.
#include "optim/solver.h"

namespace shelfplan {

const Solver& ipopt_solver();

}  // namespace shelfplan
