#include "optim/solvers/ipm_kkt.h"

#include <cmath>

namespace shelfplan {

IpmKkt::IpmKkt(const Eigen::SparseMatrix<double>& P, const Eigen::SparseMatrix<double>& A)
    : n_(static_cast<int>(P.cols())), m_(static_cast<int>(A.rows())) {
  const int N = n_ + m_;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(P.nonZeros() / 2 + A.nonZeros() + N);
  base_diag_ = Eigen::VectorXd::Zero(N);
  for (int j = 0; j < n_; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(P, j); it; ++it) {
      if (it.row() < j) t.emplace_back(static_cast<int>(it.row()), j, it.value());
      if (it.row() == j) base_diag_(j) = it.value();
    }
  for (int j = 0; j < n_; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      t.emplace_back(j, n_ + static_cast<int>(it.row()), it.value());
  // Every diagonal entry exists in the pattern, even where P has none, for the regularisation.
  for (int i = 0; i < N; ++i) t.emplace_back(i, i, 0.0);
  K_.resize(N, N);
  K_.setFromTriplets(t.begin(), t.end());
  K_.makeCompressed();
  diag_index_.resize(N);
  for (int j = 0; j < N; ++j) {
    const int end = K_.outerIndexPtr()[j + 1];
    for (int p = K_.outerIndexPtr()[j]; p < end; ++p)
      if (K_.innerIndexPtr()[p] == j) diag_index_[j] = p;
  }
  ldlt_.analyzePattern(K_);
}

bool IpmKkt::factorize(const Eigen::VectorXd& dx, const Eigen::VectorXd& dy) {
  double* v = K_.valuePtr();
  for (int i = 0; i < n_; ++i) v[diag_index_[i]] = base_diag_(i) + dx(i);
  for (int r = 0; r < m_; ++r) v[diag_index_[n_ + r]] = -dy(r);
  ldlt_.factorize(K_);
  if (ldlt_.info() != Eigen::Success) return false;
  // The permutation maps variables to pivots; a quasi-definite K keeps the sign of each
  // diagonal block in its pivot.
  const Eigen::VectorXd& D = ldlt_.vectorD();
  const auto& perm = ldlt_.permutationP().indices();
  for (int i = 0; i < n_ + m_; ++i) {
    const double d = D(perm(i));
    if (!std::isfinite(d) || (i < n_ ? !(d > 0) : !(d < 0))) return false;
  }
  return true;
}

Eigen::VectorXd IpmKkt::solve(const Eigen::VectorXd& rhs, int refinement_steps) const {
  Eigen::VectorXd sol = ldlt_.solve(rhs);
  const double scale = 1 + rhs.lpNorm<Eigen::Infinity>();
  for (int k = 0; k < refinement_steps; ++k) {
    const Eigen::VectorXd res = rhs - K_.selfadjointView<Eigen::Upper>() * sol;
    if (res.lpNorm<Eigen::Infinity>() <= 1e-14 * scale) break;
    sol += ldlt_.solve(res);
  }
  return sol;
}

}  // namespace shelfplan
