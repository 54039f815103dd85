// The solver layer's own checks, independent of any real backend: a backend's "solved" is
// downgraded when shelfplan's residuals disagree, bad options never reach a backend, and a
// non-convex P is refused when the problem is built.
#include <gtest/gtest.h>

#include <cmath>

#include "optim/solver.h"

namespace shelfplan {
namespace {

// min ½‖x − (1, 2)‖² with x1 + x2 ≤ 2: x* = (0.5, 1.5), y* = 0.5, z* = 0.
QuadraticProgram small_qp() {
  QpData d;
  d.P = Eigen::Matrix2d::Identity();
  d.q = Eigen::Vector2d(-1, -2);
  d.A = Eigen::RowVector2d(1, 1);
  d.l = Eigen::VectorXd::Constant(1, -kInf);
  d.u = Eigen::VectorXd::Constant(1, 2);
  return QuadraticProgram(d);
}

// A backend that always says "solved" at the point it was given.
class ClaimingSolver : public Solver {
 public:
  ClaimingSolver(Eigen::VectorXd x, Eigen::VectorXd y) : x_(std::move(x)), y_(std::move(y)) {}
  std::string name() const override { return "claiming"; }
  std::string version() const override { return "0"; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.linear_constraints = c.equality_constraints = c.bounds = true;
    c.duals = true;
    return c;
  }
  mutable int calls = 0;

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions&) const override {
    ++calls;
    SolverResult r;
    r.status = SolverStatus::kSolved;
    r.message = "claiming: optimal";
    r.x = x_;
    r.y = y_;
    r.z = Eigen::VectorXd::Zero(qp.num_variables());
    r.has_duals = true;
    return r;
  }

 private:
  Eigen::VectorXd x_, y_;
};

TEST(SolverClaims, RightAnswerStaysSolved) {
  const ClaimingSolver s(Eigen::Vector2d(0.5, 1.5), Eigen::VectorXd::Constant(1, 0.5));
  const SolverResult r = s.solve(small_qp());
  EXPECT_EQ(r.status, SolverStatus::kSolved) << r.message;
  EXPECT_LE(r.residuals.dual, 1e-15);
}

TEST(SolverClaims, WrongPointIsDowngradedWithTheResiduals) {
  // Feasible but not optimal: x = (0, 0) with y = 0 leaves stationarity (−1, −2).
  const ClaimingSolver s(Eigen::Vector2d(0, 0), Eigen::VectorXd::Zero(1));
  const SolverResult r = s.solve(small_qp());
  EXPECT_EQ(r.status, SolverStatus::kInaccurate);
  EXPECT_STREQ(to_string(r.status), "inaccurate");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("claiming: optimal"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("dual 2"), std::string::npos) << r.message;
}

TEST(SolverClaims, SlightlyOffPointDependsOnTheAcceptanceTolerance) {
  // 1e-7 off the optimum along the constraint: residuals ~1e-7.
  const ClaimingSolver s(Eigen::Vector2d(0.5 + 1e-7, 1.5 - 1e-7),
                         Eigen::VectorXd::Constant(1, 0.5));
  SolverOptions o;
  o.tolerance = 1e-8;
  EXPECT_EQ(s.solve(small_qp(), o).status, SolverStatus::kInaccurate);
  o.accept_tolerance = 1e-6;
  EXPECT_EQ(s.solve(small_qp(), o).status, SolverStatus::kSolved);
}

TEST(SolverClaims, NonFinitePointIsNeverSolved) {
  const ClaimingSolver s(Eigen::Vector2d(std::nan(""), 0), Eigen::VectorXd::Zero(1));
  const SolverResult r = s.solve(small_qp());
  EXPECT_EQ(r.status, SolverStatus::kInaccurate);
  EXPECT_NE(r.message.find("no finite point"), std::string::npos) << r.message;
}

TEST(SolverClaims, InvalidOptionsNeverReachTheBackend) {
  const ClaimingSolver s(Eigen::Vector2d(0.5, 1.5), Eigen::VectorXd::Constant(1, 0.5));
  const double nan = std::nan("");
  std::vector<SolverOptions> bad(8);
  bad[0].tolerance = nan;
  bad[1].tolerance = 0;
  bad[2].tolerance = -1;
  bad[3].tolerance = kInf;
  bad[4].time_limit_s = -1;
  bad[5].time_limit_s = nan;
  bad[6].max_iterations = -1;
  bad[7].accept_tolerance = -1;
  for (const SolverOptions& o : bad) {
    EXPECT_NE(invalid_options_reason(o), "");
    const SolverResult r = s.solve(small_qp(), o);
    EXPECT_EQ(r.status, SolverStatus::kUnsupported);
    EXPECT_NE(r.message.find("invalid solver options"), std::string::npos) << r.message;
  }
  EXPECT_EQ(s.calls, 0);
  SolverOptions fine;
  fine.time_limit_s = kInf;
  EXPECT_EQ(invalid_options_reason(fine), "");
}

QpData with_P(const Eigen::MatrixXd& P) {
  QpData d;
  d.P = P;
  d.q = Eigen::VectorXd::Zero(P.rows());
  d.lb = Eigen::VectorXd::Constant(P.rows(), -1);
  d.ub = Eigen::VectorXd::Constant(P.rows(), 1);
  return d;
}

TEST(Convexity, NonConvexObjectivesAreRefused) {
  // min −‖x‖² on a box: five backends used to say "solved" at a maximum.
  const std::string neg = QuadraticProgram::check(with_P(-2 * Eigen::MatrixXd::Identity(3, 3)));
  EXPECT_NE(neg.find("not positive semidefinite"), std::string::npos) << neg;
  EXPECT_THROW(QuadraticProgram(with_P(-Eigen::MatrixXd::Identity(2, 2))), std::invalid_argument);
  Eigen::Matrix2d saddle;
  saddle << 0, 1, 1, 0;  // zero diagonal, eigenvalues ±1: no pivot shows it
  EXPECT_NE(QuadraticProgram::check(with_P(saddle)), "");
  Eigen::Matrix3d indefinite;
  indefinite << 2, 0, 3, 0, 1, 0, 3, 0, 2;  // eigenvalues 5, 1, −1
  EXPECT_NE(QuadraticProgram::check(with_P(indefinite)), "");
}

TEST(Convexity, SemidefiniteObjectivesAreAccepted) {
  Eigen::Matrix2d rank_one;
  rank_one << 1, 1, 1, 1;
  EXPECT_EQ(QuadraticProgram::check(with_P(rank_one)), "");
  EXPECT_EQ(QuadraticProgram::check(with_P(Eigen::MatrixXd::Zero(3, 3))), "");
  // Rounding of a Gram matrix: eigenvalue −1e-14 relative to its norm is within tolerance.
  Eigen::MatrixXd B = Eigen::MatrixXd::Random(3, 6);
  Eigen::MatrixXd gram = 1e4 * B.transpose() * B;  // rank 3 of 6
  gram(0, 0) -= 1e-10;
  EXPECT_EQ(QuadraticProgram::check(with_P(gram)), "");
}

}  // namespace
}  // namespace shelfplan
