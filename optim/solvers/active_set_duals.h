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

}  // namespace shelfplan
