#pragma once
// Random QPs shaped like HFVC force QPs, for the shelfplan-gi test and the solver benchmark: a
// strictly convex objective pulling towards an infeasible target, ~n/4 equality rows (balance
// equations), ~n/2 one-sided rows with slack at a known feasible point (friction pyramid
// faces) and lower bounds on a third of the variables (normal forces), so some rows are active
// at the optimum.
#include <Eigen/Dense>

#include <algorithm>
#include <random>
#include <string>

#include "optim/quadratic_program.h"

namespace shelfplan::testing {

inline QuadraticProgram hfvc_like_qp(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = g(rng);
    return m;
  };
  QpData d;
  d.name = "hfvc_like_" + std::to_string(n);
  const Eigen::MatrixXd M = randn(n, n);
  d.P = 1e-3 * Eigen::MatrixXd::Identity(n, n) + M.transpose() * M / n;
  d.q = -d.P * randn(n, 1);
  const int me = std::max(1, n / 4), mi = n / 2;
  const Eigen::VectorXd x0 = randn(n, 1).cwiseAbs();  // a feasible point
  d.A = randn(me + mi, n);
  d.l.resize(me + mi);
  d.u.resize(me + mi);
  d.l.head(me) = d.u.head(me) = d.A.topRows(me) * x0;
  for (int i = me; i < me + mi; ++i) {
    d.u(i) = d.A.row(i).dot(x0) + 0.1 * u01(rng);
    d.l(i) = -kInf;
  }
  d.lb = Eigen::VectorXd::Constant(n, -kInf);
  d.ub = Eigen::VectorXd::Constant(n, kInf);
  for (int j = 0; j < n; j += 3) d.lb(j) = 0;
  return QuadraticProgram(d);
}

}  // namespace shelfplan::testing
