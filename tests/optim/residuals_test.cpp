// shelfplan's own residuals (the public benchmark definitions) on hand-computed cases, and the
// checks QuadraticProgram makes once at construction.
#include <gtest/gtest.h>

#include "optim/solver.h"

namespace shelfplan {
namespace {

// min ½‖x‖² + x1 s.t. 1 ≤ x1 + x2 ≤ 3 (row 0), x2 = 2 (row 1), x1 ∈ [0, 5], x2 free.
QuadraticProgram example() {
  QpData d;
  d.P = Eigen::Matrix2d::Identity();
  d.q = Eigen::Vector2d(1, 0);
  d.A.resize(2, 2);
  d.A << 1, 1, 0, 1;
  d.l = Eigen::Vector2d(1, 2);
  d.u = Eigen::Vector2d(3, 2);
  d.lb = Eigen::Vector2d(0, -kInf);
  d.ub = Eigen::Vector2d(5, kInf);
  return QuadraticProgram(d);
}

TEST(Residuals, PrimalIsTheWorstViolation) {
  const QuadraticProgram qp = example();
  // x = (−0.5, 4): row 0 = 3.5 (0.5 above u), row 1 = 4 (2 off the equality), x1 0.5 below lb.
  EXPECT_DOUBLE_EQ(compute_residuals(qp, Eigen::Vector2d(-0.5, 4), nullptr, nullptr).primal, 2);
  EXPECT_DOUBLE_EQ(compute_residuals(qp, Eigen::Vector2d(0, 2), nullptr, nullptr).primal, 0);
  const QpResiduals none = compute_residuals(qp, Eigen::Vector2d(0, 2), nullptr, nullptr);
  EXPECT_EQ(none.dual, kInf);  // no duals, no dual residual
  EXPECT_EQ(none.gap, kInf);
}

TEST(Residuals, DualAndGapAtTheOptimum) {
  const QuadraticProgram qp = example();
  // Optimum: x2 = 2; x1 ≥ 0 active (unconstrained x1 = −1), row 0 = 2 inside [1, 3].
  // Stationarity: x1 + 1 + z1 = 0 → z1 = −1 (lower bound active); x2 + y1 = 0 → y1 = −2.
  const Eigen::VectorXd x = Eigen::Vector2d(0, 2), y = Eigen::Vector2d(0, -2),
                        z = Eigen::Vector2d(-1, 0);
  const QpResiduals r = compute_residuals(qp, x, &y, &z);
  EXPECT_DOUBLE_EQ(r.primal, 0);
  EXPECT_DOUBLE_EQ(r.dual, 0);
  // xᵀPx + qᵀx + support terms: 4 + 0 + (l1·y1 = 2·(−2)) + (lb1·z1 = 0) = 0.
  EXPECT_DOUBLE_EQ(r.gap, 0);
  // A wrong dual shows in both.
  const Eigen::VectorXd y_bad = Eigen::Vector2d(0.5, -2);
  const QpResiduals b = compute_residuals(qp, x, &y_bad, &z);
  EXPECT_DOUBLE_EQ(b.dual, 0.5);
  EXPECT_DOUBLE_EQ(b.gap, 1.5);  // + u0 · 0.5
}

TEST(Residuals, DualOnAnInfiniteSideMakesTheGapInfinite) {
  const QuadraticProgram qp = example();
  // x2 has no upper bound:
  const Eigen::VectorXd x = Eigen::Vector2d(0, 2), y = Eigen::Vector2d(0, -2),
                        z = Eigen::Vector2d(-1, 1e-3);
  EXPECT_EQ(compute_residuals(qp, x, &y, &z).gap, kInf);
}

TEST(Residuals, ConeTermsEnterPrimalDualAndGap) {
  // min ½‖x − (3, 4)‖² s.t. ‖x‖ ≤ 1 → x = (0.6, 0.8); stationarity x − c − (s·0 + Gᵀw) = 0
  // with w = −4·x... : x − c = (−2.4, −3.2) = Gᵀw → w = (−2.4, −3.2), s = ‖w‖ = 4.
  QpData d;
  d.P = Eigen::Matrix2d::Identity();
  d.q = Eigen::Vector2d(-3, -4);
  SecondOrderCone c;
  c.G = Eigen::Matrix2d::Identity();
  c.h = Eigen::Vector2d::Zero();
  c.c = Eigen::Vector2d::Zero();
  c.d = 1;
  d.cones.push_back(c);
  const QuadraticProgram qp(d);
  const Eigen::Vector2d x(0.6, 0.8);
  const Eigen::VectorXd y(0), z = Eigen::Vector2d::Zero();
  std::vector<Eigen::VectorXd> cone_duals = {Eigen::Vector3d(4, -2.4, -3.2)};
  const QpResiduals r = compute_residuals(qp, x, &y, &z, &cone_duals);
  EXPECT_NEAR(r.primal, 0, 1e-15);
  EXPECT_NEAR(r.dual, 0, 1e-15);
  // xᵀx + qᵀx + s·d + wᵀh = 1 − 5 + 4 = 0.
  EXPECT_NEAR(r.gap, 0, 1e-14);
  EXPECT_NEAR(compute_residuals(qp, Eigen::Vector2d(1.2, 1.6), nullptr, nullptr).primal, 1, 1e-15);
  // Without cone duals there is no dual residual for a cone problem.
  EXPECT_EQ(compute_residuals(qp, x, &y, &z).dual, kInf);
}

TEST(QuadraticProgram, ChecksOnce) {
  QpData d;
  d.q = Eigen::Vector2d(1, 1);
  EXPECT_EQ(QuadraticProgram::check(d), "");  // empty P, A and bounds are the defaults
  const QuadraticProgram qp(d);
  EXPECT_EQ(qp.P(), Eigen::Matrix2d::Zero());
  EXPECT_EQ(qp.lb()(0), -kInf);
  EXPECT_FALSE(qp.has_bounds());
  d.P = Eigen::Matrix2d::Identity();
  d.P(0, 1) = 1;
  EXPECT_NE(QuadraticProgram::check(d).find("symmetric"), std::string::npos);
  d.P(0, 1) = 0;
  d.q(1) = NAN;
  EXPECT_NE(QuadraticProgram::check(d).find("q[1]"), std::string::npos);
  d.q(1) = 0;
  d.lb = Eigen::Vector2d(1, kInf);
  d.ub = Eigen::Vector2d(2, kInf);
  EXPECT_NE(QuadraticProgram::check(d).find("lb[1] is +infinity"), std::string::npos);
  d.lb = Eigen::Vector2d(3, 0);
  EXPECT_THROW(QuadraticProgram{d}, std::invalid_argument);
  d.lb.resize(0);
  d.ub.resize(0);
  d.A = Eigen::MatrixXd::Ones(1, 3);
  d.l = d.u = Eigen::VectorXd::Ones(1);
  EXPECT_NE(QuadraticProgram::check(d).find("A has 3 columns"), std::string::npos);
}

}  // namespace
}  // namespace shelfplan
