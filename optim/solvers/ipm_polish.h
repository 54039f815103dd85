#pragma once
// Solution polishing for shelfplan-ipm (as OSQP's polish step): guess the active set from an
// interior-point iterate (a side is active when its multiplier exceeds its slack), then solve
// the equality-constrained QP on that set exactly — one sparse LU of the KKT matrix with a tiny
// regularisation and iterative refinement against the unregularised system. An interior point
// near the limits of double precision stalls at residuals of 1e-8–1e-10 on badly scaled
// problems; on the right active set the polished point is accurate to rounding. Wrong guesses
// (a multiplier of the wrong sign, a violated inactive side) are corrected for a few rounds;
// the caller keeps the polished point only if shelfplan's residuals improve.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "optim/solvers/ipm_problem.h"

namespace shelfplan {

struct PolishedPoint {
  bool ok = false;
  Eigen::VectorXd x;   // scaled variables
  Eigen::VectorXd yk;  // combined multiplier per KKT row (scaled)
  Eigen::VectorXd zb;  // combined multiplier per bound (scaled)
  std::string note;    // what happened (for --verbose)
};

// s, z: the scaled iterate's per-side slacks and multipliers. One candidate per round of
// active-set correction (the first is the initial guess); the caller picks by its residuals.
// A single candidate with ok = false (and the reason in `note`) when the first solve failed.
std::vector<PolishedPoint> polish_ipm_point(const IpmProblem& p, const Eigen::VectorXd& s,
                                            const Eigen::VectorXd& z);

}  // namespace shelfplan
