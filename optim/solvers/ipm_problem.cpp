#include "optim/solvers/ipm_problem.h"

#include <cmath>

namespace shelfplan {

using SpMat = Eigen::SparseMatrix<double>;
using Eigen::VectorXd;

IpmProblem build_ipm_problem(const QuadraticProgram& qp) {
  IpmProblem p;
  p.s = ruiz_scale(qp);
  const ScaledQp& s = p.s;
  const int n = qp.num_variables(), m = static_cast<int>(s.rows.size());
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (SpMat::InnerIterator it(s.A, j); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), j, it.value());
  std::vector<double> b;
  for (int r = 0; r < m; ++r) {
    p.origin.push_back(s.rows[r]);
    const bool is_eq = s.l(r) == s.u(r);
    p.eq.push_back(is_eq);
    b.push_back(is_eq ? s.u(r) : 0);
    if (is_eq) continue;
    if (std::isfinite(s.u(r))) p.sides.push_back({r, false, 1, s.u(r)});
    if (std::isfinite(s.l(r))) p.sides.push_back({r, false, -1, -s.l(r)});
  }
  int rows = m;
  for (int j = 0; j < n; ++j) {
    if (s.lb(j) == s.ub(j)) {
      t.emplace_back(rows++, j, 1.0);
      p.origin.push_back(-1 - j);
      p.eq.push_back(1);
      b.push_back(s.ub(j));
      continue;
    }
    if (std::isfinite(s.ub(j))) p.sides.push_back({j, true, 1, s.ub(j)});
    if (std::isfinite(s.lb(j))) p.sides.push_back({j, true, -1, -s.lb(j)});
  }
  p.A.resize(rows, n);
  p.A.setFromTriplets(t.begin(), t.end());
  p.b = Eigen::Map<VectorXd>(b.data(), rows);
  return p;
}

}  // namespace shelfplan
