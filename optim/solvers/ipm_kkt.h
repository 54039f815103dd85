#pragma once
// The regularised KKT system of shelfplan's interior-point backend,
//
//   K = [ P + diag(dx)     Aᵀ       ]      dx > 0 (primal proximal term + bound weights),
//       [ A             −diag(dy)   ]      dy > 0 (dual proximal term / inequality weights),
//
// which is quasi-definite, so an LDLᵀ factorisation exists for every symmetric ordering
// (Vanderbei 1995). Stored as the upper triangle of an Eigen::SparseMatrix; the pattern is
// analysed once (AMD ordering), only the diagonal changes between iterations.
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

namespace shelfplan {

class IpmKkt {
 public:
  IpmKkt(const Eigen::SparseMatrix<double>& P, const Eigen::SparseMatrix<double>& A);

  // Sets the diagonal terms and factorises. False when the factorisation fails or its pivots
  // do not have the signs of a quasi-definite matrix (n positive, m negative): the caller
  // then raises the regularisation.
  bool factorize(const Eigen::VectorXd& dx, const Eigen::VectorXd& dy);

  // Solves K·sol = rhs with up to `refinement_steps` steps of iterative refinement against K
  // itself (the factorisation of a badly conditioned K loses digits that refinement recovers).
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs, int refinement_steps = 4) const;

 private:
  int n_, m_;
  Eigen::SparseMatrix<double> K_;  // upper triangle
  std::vector<int> diag_index_;    // position of K(i, i) in K_.valuePtr()
  Eigen::VectorXd base_diag_;      // P(i, i) for i < n, 0 below
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::AMDOrdering<int>> ldlt_;
};

}  // namespace shelfplan
