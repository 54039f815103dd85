#pragma once
// Small presolve steps that backends share. They never change the feasible set or the optimum:
// they only drop rows that are implied by others.
#include <vector>

#include "optim/quadratic_program.h"

namespace shelfplan {

// Indices of constraint rows to hand to a backend: every row with a finite side, except
// equality rows that are linear combinations of earlier kept equality rows (rank-revealing QR,
// relative tolerance 1e-12). Dependent equality rows confuse interior-point and SQP backends
// (Ipopt treats n equalities in n unknowns as a square system and stops once feasible); their
// duals are 0. A dependent row that is inconsistent with the others is kept, so that the
// backend sees (and reports) the infeasibility.
std::vector<int> presolved_rows(const QuadraticProgram& qp);

}  // namespace shelfplan
