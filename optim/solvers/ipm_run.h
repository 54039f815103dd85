#pragma once
// One run of shelfplan-ipm's proximal interior-point iteration (optim/solvers/
// interior_point_solver.h) with fixed settings.
#include <map>
#include <string>

#include "optim/solver.h"

namespace shelfplan {

// Tuning knobs (`--backend-option KEY=VALUE`): the proximal regularisation of the scaled
// problem starts at *_init and shrinks with each step down to *_min.
struct IpmSettings {
  double rho_init = 1e-6, delta_init = 1e-4;
  double rho_min = 1e-9, delta_min = 1e-9;
  double mu_floor = 0.01;  // centring target ≥ mu_floor · tolerance · c / (number of sides)

  // Replaces the fields named in `backend`; returns what is wrong with an option ("" if
  // nothing).
  std::string apply(const std::map<std::string, std::string>& backend);
};

// Solves `qp` from Mehrotra's starting point; status, message, the unscaled x, y, z (the best
// iterate when unsolved) and iterations.
SolverResult run_interior_point(const QuadraticProgram& qp, const SolverOptions& options,
                                const IpmSettings& settings);

}  // namespace shelfplan
