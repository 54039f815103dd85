#pragma once
// `cgal-exact`: CGAL's linear and quadratic programming solver (a simplex-like method for
// convex QPs) in exact arithmetic with CGAL::Gmpzf. The double input is converted exactly (every
// double is a Gmpzf), so the result is the exact optimum of the problem as given, rounded once to
// double at the end: the accuracy reference for linearly constrained QPs. Two-sided rows become
// two CGAL rows. Duals come from CGAL's optimality certificate (row multipliers λ) and the reduced
// costs z = −(Px + q + Aᵀλ). It takes no cones, has no iteration or time limit of its own
// (bench-solvers enforces the time limit from outside) and is slow on large dense problems.
#include "optim/solver.h"

namespace shelfplan {

const Solver& cgal_exact_solver();

}  // namespace shelfplan
