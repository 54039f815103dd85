#pragma once
// Multipliers for a primal point, for backends that return none (NLopt, Ceres). From the
// constraints active at x, shelfplan solves the stationarity equations
//   Px + q + Aᵀy + z − Σ (s_i c_i + G_iᵀ w_i) = 0
// in the least-squares sense with the sign of each multiplier fixed by which side is active
// (equalities free). The residuals computed from these duals then say how close x is to a KKT
// point; they are estimates by shelfplan, not the backend's, and the results say so.
#include <vector>

#include "optim/quadratic_program.h"

namespace shelfplan {

struct DualEstimate {
  Eigen::VectorXd y, z;
  std::vector<Eigen::VectorXd> cone_duals;
};

// A side counts as active when within active_tol · (1 + |bound|) of x.
DualEstimate estimate_duals(const QuadraticProgram& qp, const Eigen::VectorXd& x,
                            double active_tol);

// The estimate over the active tolerances active_tol, 1e-6, 1e-5, 1e-4 (those ≥ active_tol)
// with the smallest max(dual residual, gap): a backend that stops on its own objective test
// (SLSQP) leaves sides active only to 1e-6 or so, and a tolerance that misses them leaves a
// dual residual of the size of their multipliers although x is right.
DualEstimate best_dual_estimate(const QuadraticProgram& qp, const Eigen::VectorXd& x,
                                double active_tol);

}  // namespace shelfplan
