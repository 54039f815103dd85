// shelfplan-ipm beyond the shared conformance suite: the cases Maros–Meszaros problems are made
// of (dependent equality rows, fixed variables, ranges, free variables, bad scaling, LPs),
// certificates, the sign convention of the duals, limits and options, and three real problems
// of the set as regression fixtures.
#include "optim/solvers/interior_point_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

#include "optim/qps_reader.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

const std::string kData = std::string(SHELFPLAN_SOURCE_DIR) + "/tests/optim/data/";

SolverResult solve(const QpData& d, SolverOptions o = {}) {
  return interior_point_solver().solve(QuadraticProgram(d), o);
}

void expect_accurate(const SolverResult& r, double tol = 1e-7) {
  ASSERT_EQ(r.status, SolverStatus::kSolved) << r.message;
  EXPECT_LE(r.residuals.primal, tol);
  EXPECT_LE(r.residuals.dual, tol);
  EXPECT_LE(r.residuals.gap, tol);
}

// min ½‖x − c‖² s.t. x1 + x2 = 1, x2 + x3 = 1, and their sum x1 + 2x2 + x3 = 2 (dependent,
// consistent), x3 fixed at 0.25 by its bounds, −0.5 ≤ x1 − x2 ≤ 0.5 (a range).
QpData dependent_rows_fixed_variable_range() {
  QpData d;
  const Eigen::Vector3d c(1, 0, 2);
  d.P = Eigen::Matrix3d::Identity();
  d.q = -c;
  d.r = 0.5 * c.squaredNorm();
  d.A.resize(4, 3);
  d.A << 1, 1, 0, 0, 1, 1, 1, 2, 1, 1, -1, 0;
  d.l = Eigen::Vector4d(1, 1, 2, -0.5);
  d.u = Eigen::Vector4d(1, 1, 2, 0.5);
  d.lb = Eigen::Vector3d(-kInf, -kInf, 0.25);
  d.ub = Eigen::Vector3d(kInf, kInf, 0.25);
  return d;
}

TEST(InteriorPoint, DependentEqualitiesFixedVariableAndRange) {
  // x3 = 0.25 → x2 = 0.75 → x1 = 0.25; x1 − x2 = −0.5 sits on the range's lower side.
  const SolverResult r = solve(dependent_rows_fixed_variable_range());
  expect_accurate(r);
  EXPECT_NEAR(r.x(0), 0.25, 1e-7);
  EXPECT_NEAR(r.x(1), 0.75, 1e-7);
  EXPECT_NEAR(r.x(2), 0.25, 1e-9);
}

// Badly scaled rows and columns (1e-5 … 1e5) of a small LP with free variables:
// min x1 + x2 s.t. 1e5·x1 ≥ 1e5, 1e-5·x2 ≥ 2e-5, x1 − x2 ≤ 10 → x = (1, 2), f = 3.
TEST(InteriorPoint, BadlyScaledLinearProgram) {
  QpData d;
  d.P = Eigen::Matrix2d::Zero();
  d.q = Eigen::Vector2d(1, 1);
  d.A.resize(3, 2);
  d.A << 1e5, 0, 0, 1e-5, 1, -1;
  d.l = Eigen::Vector3d(1e5, 2e-5, -kInf);
  d.u = Eigen::Vector3d(kInf, kInf, 10);
  const SolverResult r = solve(d);
  expect_accurate(r);
  EXPECT_NEAR(r.objective, 3, 1e-7);
  EXPECT_NEAR(r.x(0), 1, 1e-6);
  EXPECT_NEAR(r.x(1), 2, 1e-6);
}

// Signs (optim/solver.h): y > 0 on an active upper side, y < 0 on an active lower side, and
// the same for bounds. min ½‖x − (3, −3)‖² s.t. x1 ≤ 1 (row), x2 ≥ −1 (bound).
TEST(InteriorPoint, DualSignConvention) {
  QpData d;
  d.P = Eigen::Matrix2d::Identity();
  d.q = Eigen::Vector2d(-3, 3);
  d.A = Eigen::RowVector2d(1, 0);
  d.l = Eigen::VectorXd::Constant(1, -kInf);
  d.u = Eigen::VectorXd::Constant(1, 1);
  d.lb = Eigen::Vector2d(-kInf, -1);
  d.ub = Eigen::Vector2d(kInf, kInf);
  const SolverResult r = solve(d);
  expect_accurate(r);
  ASSERT_TRUE(r.has_duals);
  EXPECT_NEAR(r.y(0), 2, 1e-6);   // Px + q = (−2, 2) → y = 2 on the upper side
  EXPECT_NEAR(r.z(1), -2, 1e-6);  // and z = −2 on the lower bound
  EXPECT_NEAR(r.z(0), 0, 1e-6);
}

TEST(InteriorPoint, InconsistentEqualitiesAreInfeasible) {
  QpData d;
  d.P = Eigen::Matrix2d::Identity();
  d.q = Eigen::Vector2d::Zero();
  d.A.resize(2, 2);
  d.A << 1, 1, 2, 2;
  d.l = d.u = Eigen::Vector2d(1, 3);
  const SolverResult r = solve(d);
  EXPECT_EQ(r.status, SolverStatus::kInfeasible) << r.message;
  EXPECT_NE(r.message.find("infeasible"), std::string::npos);
}

// An LP unbounded below along a free variable, with a bounded one beside it.
TEST(InteriorPoint, UnboundedLinearProgram) {
  QpData d;
  d.P = Eigen::Matrix2d::Zero();
  d.q = Eigen::Vector2d(1, -1);
  d.A = Eigen::RowVector2d(1, 0);
  d.l = Eigen::VectorXd::Constant(1, 0);
  d.u = Eigen::VectorXd::Constant(1, 1);
  const SolverResult r = solve(d);
  EXPECT_EQ(r.status, SolverStatus::kUnbounded) << r.message;
}

TEST(InteriorPoint, LimitsAndOptions) {
  const QpData d = dependent_rows_fixed_variable_range();
  SolverOptions o;
  o.max_iterations = 1;
  // One iteration, then the polish on the guessed active set (ipm_polish.h) may already be
  // exact: either way the limit holds and a "solved" passed the solver layer's check.
  const SolverResult limited = solve(d, o);
  EXPECT_LE(limited.iterations, 1);
  EXPECT_TRUE(limited.status == SolverStatus::kIterationLimit ||
              limited.status == SolverStatus::kSolved)
      << limited.message;
  o = {};
  o.time_limit_s = 0;  // not a valid time limit: refused before the backend runs
  EXPECT_EQ(solve(d, o).status, SolverStatus::kUnsupported);
  o.time_limit_s = 1e-12;
  const SolverResult timed = solve(d, o);
  EXPECT_TRUE(timed.status == SolverStatus::kTimeLimit || timed.status == SolverStatus::kSolved)
      << timed.message;
  o = {};
  o.backend["no_such_option"] = "1";
  SolverResult r = solve(d, o);
  EXPECT_EQ(r.status, SolverStatus::kUnsupported);
  EXPECT_NE(r.message.find("no_such_option"), std::string::npos);
  o.backend = {{"delta_min", "abc"}};
  EXPECT_EQ(solve(d, o).status, SolverStatus::kUnsupported);
  o.backend = {{"delta_min", "1e-8"}, {"rho_min", "1e-8"}};
  expect_accurate(solve(d, o));
}

TEST(InteriorPoint, DeclinesConesWithAReason) {
  QpData d;
  d.P = Eigen::Matrix2d::Identity();
  d.q = Eigen::Vector2d(-3, -4);
  SecondOrderCone k;
  k.G = Eigen::Matrix2d::Identity();
  k.h = Eigen::Vector2d::Zero();
  k.c = Eigen::Vector2d::Zero();
  k.d = 1;
  d.cones.push_back(k);
  const SolverResult r = solve(d);
  EXPECT_EQ(r.status, SolverStatus::kUnsupported);
  EXPECT_NE(r.message.find("cone"), std::string::npos);
}

struct MmCase {
  const char* file;
  double f_star;
};

class MarosMeszaros : public ::testing::TestWithParam<MmCase> {};

std::string mm_name(const ::testing::TestParamInfo<MmCase>& info) {
  const std::string file = info.param.file;
  return file.substr(0, file.find('.'));
}

// Absolute residuals ≤ 1e-6 (the benchmark's mid accuracy) and the published objective.
TEST_P(MarosMeszaros, SolvesToMidAccuracy) {
  const QuadraticProgram qp = read_qps_file(kData + "maros_meszaros/" + GetParam().file);
  SolverOptions o;
  o.tolerance = 1e-7;
  o.time_limit_s = 20;
  const SolverResult r = interior_point_solver().solve(qp, o);
  expect_accurate(r, 1e-6);
  const double f = GetParam().f_star;
  // The references are published to 8 digits.
  EXPECT_NEAR(r.objective, f, 1e-7 * (1 + std::abs(f)));
}

INSTANTIATE_TEST_SUITE_P(Fixtures, MarosMeszaros,
                         ::testing::Values(MmCase{"QAFIRO.QPS", -1.5907818},
                                           MmCase{"GENHS28.QPS", 0.92717369},
                                           MmCase{"QADLITTL.QPS", 480318.86}),
                         mm_name);

}  // namespace
}  // namespace shelfplan
