#include "optim/solvers/ruiz_scaling.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {
namespace {

// 1/√norm, clamped; an all-zero column or row is left unscaled.
double ruiz_factor(double norm, const RuizOptions& o) {
  if (!(norm > 0)) return 1;
  return std::clamp(1 / std::sqrt(norm), o.min_scale, o.max_scale);
}

}  // namespace

ScaledQp ruiz_scale(const QuadraticProgram& qp, const RuizOptions& options) {
  const int n = qp.num_variables();
  ScaledQp s;
  for (int i = 0; i < qp.num_constraints(); ++i)
    if (std::isfinite(qp.l()(i)) || std::isfinite(qp.u()(i))) s.rows.push_back(i);
  const int m = static_cast<int>(s.rows.size());
  Eigen::MatrixXd P = qp.P();
  Eigen::MatrixXd A(m, n);
  for (int r = 0; r < m; ++r) A.row(r) = qp.A().row(s.rows[r]);
  Eigen::VectorXd q = qp.q();
  s.D = Eigen::VectorXd::Ones(n);
  s.E = Eigen::VectorXd::Ones(m);

  for (int it = 0; it < options.iterations; ++it) {
    Eigen::VectorXd d(n), e(m);
    for (int j = 0; j < n; ++j) {
      double norm = P.col(j).lpNorm<Eigen::Infinity>();
      if (m > 0) norm = std::max(norm, A.col(j).lpNorm<Eigen::Infinity>());
      d(j) = ruiz_factor(norm, options);
    }
    for (int r = 0; r < m; ++r) e(r) = ruiz_factor(A.row(r).lpNorm<Eigen::Infinity>(), options);
    P = d.asDiagonal() * P * d.asDiagonal();
    A = e.asDiagonal() * A * d.asDiagonal();
    q = d.cwiseProduct(q);
    s.D = s.D.cwiseProduct(d);
    s.E = s.E.cwiseProduct(e);
  }

  // Cost scaling (OSQP's rule): the larger of the mean column norm of P and ‖q‖∞ becomes 1.
  double mean_col = 0;
  for (int j = 0; j < n; ++j) mean_col += P.col(j).lpNorm<Eigen::Infinity>();
  mean_col /= n;
  const double cost_norm = std::max(mean_col, q.lpNorm<Eigen::Infinity>());
  s.c = cost_norm > 0 ? std::clamp(1 / cost_norm, 1e-6, 1e6) : 1;
  P *= s.c;
  q *= s.c;

  s.P = P.sparseView();
  s.A = A.sparseView();
  s.q = q;
  s.l.resize(m);
  s.u.resize(m);
  for (int r = 0; r < m; ++r) {
    s.l(r) = s.E(r) * qp.l()(s.rows[r]);
    s.u(r) = s.E(r) * qp.u()(s.rows[r]);
  }
  s.lb = qp.lb().cwiseQuotient(s.D);
  s.ub = qp.ub().cwiseQuotient(s.D);
  return s;
}

}  // namespace shelfplan
