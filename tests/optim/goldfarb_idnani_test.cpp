// shelfplan-gi on QPs large enough for its Householder update (more than 24 free columns; the
// conformance suite's problems are too small for it), checked against shelfplan-ipm, an
// independent method: same objective, and gi's own residuals at rounding level.
#include "optim/solvers/goldfarb_idnani_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "optim/solvers/interior_point_solver.h"

namespace shelfplan {
namespace {

// HFVC-shaped: strictly convex, n/4 equalities, n/2 one-sided rows with slack at a feasible
// point, bounds on a third of the variables, pulled towards an infeasible target.
QuadraticProgram random_qp(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = g(rng);
    return m;
  };
  QpData d;
  const Eigen::MatrixXd M = randn(n, n);
  d.P = 1e-3 * Eigen::MatrixXd::Identity(n, n) + M.transpose() * M / n;
  d.q = -d.P * randn(n, 1);
  const int me = n / 4, mi = n / 2;
  const Eigen::VectorXd x0 = randn(n, 1).cwiseAbs();
  d.A = randn(me + mi, n);
  d.l.resize(me + mi);
  d.u.resize(me + mi);
  d.l.head(me) = d.u.head(me) = d.A.topRows(me) * x0;
  for (int i = me; i < me + mi; ++i) {
    d.u(i) = d.A.row(i).dot(x0) + 0.1;
    d.l(i) = -kInf;
  }
  d.lb = Eigen::VectorXd::Constant(n, -kInf);
  for (int j = 0; j < n; j += 3) d.lb(j) = 0;
  return QuadraticProgram(d);
}

TEST(GoldfarbIdnani, AgreesWithInteriorPointAboveTheHouseholderThreshold) {
  for (int n : {30, 60})
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      const QuadraticProgram qp = random_qp(n, seed);
      const SolverResult gi = goldfarb_idnani_solver().solve(qp);
      const SolverResult ipm = interior_point_solver().solve(qp);
      ASSERT_EQ(gi.status, SolverStatus::kSolved) << gi.message;
      ASSERT_EQ(ipm.status, SolverStatus::kSolved) << ipm.message;
      EXPECT_NEAR(gi.objective, ipm.objective, 1e-6 * (1 + std::abs(ipm.objective)));
      EXPECT_LE(gi.residuals.primal, 1e-9);
      EXPECT_LE(gi.residuals.dual, 1e-9);
      EXPECT_LE(gi.residuals.gap, 1e-9);
      EXPECT_LE((gi.x - ipm.x).lpNorm<Eigen::Infinity>(), 1e-4);
    }
}

}  // namespace
}  // namespace shelfplan
