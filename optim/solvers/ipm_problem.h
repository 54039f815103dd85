#pragma once
// The layout of a QP inside shelfplan-ipm (optim/solvers/interior_point_solver.h): the Ruiz-scaled
// problem with its constraint rows as KKT rows and every finite side of an inequality or bound
// as one slack/multiplier pair.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "optim/quadratic_program.h"
#include "optim/solvers/ruiz_scaling.h"

namespace shelfplan {

// One finite side of an inequality, written σ·v ≤ h with v a KKT row value (Ax)_r or x_j.
struct IpmSide {
  int index;
  bool bound;
  double sigma;  // +1: upper side, −1: lower side
  double h;      // σ · (the finite side)
};

// The scaled problem in the layout of the KKT system: rows of A with a finite side, then one
// equality row e_jᵀx = lb_j per fixed variable (an interior point cannot sit strictly inside
// lb = ub).
struct IpmProblem {
  ScaledQp s;
  Eigen::SparseMatrix<double> A;  // KKT rows
  std::vector<char> eq;           // per KKT row: equality
  Eigen::VectorXd b;              // right-hand side of equality rows
  std::vector<int> origin;     // per KKT row: row of the QP (≥ 0) or −1 − j for a fixed x_j
  std::vector<IpmSide> sides;  // every finite side of an inequality row or bound
};

IpmProblem build_ipm_problem(const QuadraticProgram& qp);

}  // namespace shelfplan
