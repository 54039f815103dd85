#include "optim/solvers/presolve.h"

#include <Eigen/Dense>

#include <cmath>

namespace shelfplan {

std::vector<int> presolved_rows(const QuadraticProgram& qp) {
  const int m = qp.num_constraints(), n = qp.num_variables();
  std::vector<int> eq, rows;
  for (int i = 0; i < m; ++i)
    if (qp.l()(i) == qp.u()(i)) eq.push_back(i);
  std::vector<bool> drop(m, false);
  if (!eq.empty()) {
    Eigen::MatrixXd Ab(n + 1, static_cast<Eigen::Index>(eq.size()));  // columns = rows [a_i; b_i]
    for (size_t k = 0; k < eq.size(); ++k) {
      Ab.col(static_cast<Eigen::Index>(k)).head(n) = qp.A().row(eq[k]).transpose();
      Ab(n, static_cast<Eigen::Index>(k)) = qp.u()(eq[k]);
    }
    const Eigen::MatrixXd At = Ab.topRows(n);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(At);
    qr.setThreshold(1e-12);
    const Eigen::Index rank = qr.rank();
    if (rank < static_cast<Eigen::Index>(eq.size())) {
      // The pivoted columns beyond the rank are dependent on the first `rank` ones. Keep them
      // only if dropping them would hide an inconsistency (b not in the span as well).
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qrb(Ab);
      qrb.setThreshold(1e-12);
      if (qrb.rank() == rank) {
        const auto& perm = qr.colsPermutation().indices();
        for (Eigen::Index k = rank; k < perm.size(); ++k) drop[eq[perm(k)]] = true;
      }
    }
  }
  for (int i = 0; i < m; ++i) {
    if (drop[i]) continue;
    if (!std::isfinite(qp.l()(i)) && !std::isfinite(qp.u()(i))) continue;  // a free row
    rows.push_back(i);
  }
  return rows;
}

}  // namespace shelfplan
