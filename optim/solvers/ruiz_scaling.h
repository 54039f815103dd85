#pragma once
// Ruiz equilibration of a QP for shelfplan's own interior-point backend: variables x = D·x̃,
// rows scaled by E, the objective by c, so that every column of the KKT matrix [P Aᵀ; A 0] of
// the scaled problem has an ∞-norm near 1 (Ruiz 2001, as OSQP and PIQP use it). Badly scaled
// Maros–Meszaros problems (entries from 1e-6 to 1e6) otherwise make the interior-point
// Newton systems too ill-conditioned for 1e-9 accuracy.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "optim/quadratic_program.h"

namespace shelfplan {

struct RuizOptions {
  int iterations = 25;
  double min_scale = 1e-4;  // per-step factors are clamped to [min_scale, max_scale]
  double max_scale = 1e4;
};

struct ScaledQp {
  Eigen::SparseMatrix<double> P;  // c·D·P·D, both triangles
  Eigen::VectorXd q;              // c·D·q
  Eigen::SparseMatrix<double> A;  // E·A·D over the kept rows (`rows`)
  Eigen::VectorXd l, u;           // E·l, E·u over the kept rows
  Eigen::VectorXd lb, ub;         // lb / D, ub / D
  std::vector<int> rows;          // rows of the original A with a finite side
  Eigen::VectorXd D, E;           // E over the kept rows
  double c = 1;
};

// Rows with both sides infinite constrain nothing and are left out (their duals are 0).
ScaledQp ruiz_scale(const QuadraticProgram& qp, const RuizOptions& options = {});

}  // namespace shelfplan
