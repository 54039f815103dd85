// The shared conformance suite (Drake's pattern): every registered solver against QPs with
// analytic optima. A solver either solves within its declared accuracy — x, objective and the
// residuals shelfplan computes — or says the problem is unsupported, with a reason that its
// capabilities explain.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <set>

#include "optim/solver_registry.h"
#include "tests/optim/known_optimum_qp.h"

namespace shelfplan {
namespace {

struct Case {
  std::string name;
  std::function<QpData()> make;
  std::optional<Eigen::VectorXd> x_star;  // the unique optimum, if unique
  double f_star = 0;
  SolverStatus expected = SolverStatus::kSolved;
  // At a degenerate vertex interior-point iterates approach x* like √(f − f*): for a strongly
  // convex objective ‖x − x*‖ ≤ √(2(f − f*)/λ_min(P)), so x is held to √accuracy there.
  bool x_to_sqrt_accuracy = false;
};

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) out(i++) = d;
  return out;
}

// min ½‖x‖² s.t. x1 + x2 + x3 = 3 → x = (1,1,1), f = 1.5.
QpData equality_only() {
  QpData d;
  d.P = Eigen::MatrixXd::Identity(3, 3);
  d.q = Eigen::VectorXd::Zero(3);
  d.A = Eigen::MatrixXd::Ones(1, 3);
  d.l = d.u = vec({3});
  return d;
}

// min ½‖x − (2, −3, 0.5)‖² on [−1, 1]³ → x = (1, −1, 0.5), f = 2.5 (r = ½‖c‖² makes it so).
QpData active_bounds() {
  QpData d;
  const Eigen::VectorXd c = vec({2, -3, 0.5});
  d.P = Eigen::MatrixXd::Identity(3, 3);
  d.q = -c;
  d.r = 0.5 * c.squaredNorm();
  d.lb = Eigen::VectorXd::Constant(3, -1);
  d.ub = Eigen::VectorXd::Constant(3, 1);
  return d;
}

// min ½‖x‖² − 2x1 − 2x2 s.t. x1 + x2 ≤ 1 (active), −10 ≤ x1 − x2 ≤ 10 (inactive range),
// x1 ≥ −5 (inactive one-sided) → x = (0.5, 0.5), f = −1.75.
QpData active_inequalities() {
  QpData d;
  d.P = Eigen::MatrixXd::Identity(2, 2);
  d.q = vec({-2, -2});
  d.A.resize(3, 2);
  d.A << 1, 1, 1, -1, 1, 0;
  d.l = vec({-kInf, -10, -5});
  d.u = vec({1, 10, kInf});
  return d;
}

// min ½‖x − (2,2)‖² s.t. x1 + x2 = 2 twice (dependent rows), x1 − x2 ≤ 0, x1 ≤ 1: three
// constraints active at x = (1, 1) in the plane; f = 1 (with r = 4).
QpData degenerate() {
  QpData d;
  d.P = Eigen::MatrixXd::Identity(2, 2);
  d.q = vec({-2, -2});
  d.r = 4;
  d.A.resize(3, 2);
  d.A << 1, 1, 1, 1, 1, -1;
  d.l = vec({2, 2, -kInf});
  d.u = vec({2, 2, 0});
  d.lb = vec({-kInf, -kInf});
  d.ub = vec({1, kInf});
  return d;
}

// An LP (P = 0): min x1 + x2 s.t. x1 + 2x2 ≥ 2, x ≥ 0 → x = (0, 1), f = 1.
QpData linear_program() {
  QpData d;
  d.P = Eigen::MatrixXd::Zero(2, 2);
  d.q = vec({1, 1});
  d.A = vec({1, 2}).transpose();
  d.l = vec({2});
  d.u = vec({kInf});
  d.lb = vec({0, 0});
  return d;
}

// A least-squares QP with equalities and a bound that is active at the optimum:
// min ½‖x − (1, 2, 3, 4)‖² s.t. x1 + x2 + x3 + x4 = 6, x4 ≤ 2.5 →
// x = (0.5, 1.5, 2.5, 1.5)?  No: the projection onto the plane is c − 1 = (0, 1, 2, 3); x4 = 3
// violates the bound, so x4 = 2.5 and the other three share: x_i = c_i − 5/6 → (1/6, 7/6, 13/6).
QpData equality_and_bound() {
  QpData d;
  const Eigen::VectorXd c = vec({1, 2, 3, 4});
  d.P = Eigen::MatrixXd::Identity(4, 4);
  d.q = -c;
  d.r = 0.5 * c.squaredNorm();
  d.A = Eigen::MatrixXd::Ones(1, 4);
  d.l = d.u = vec({6});
  d.ub = vec({kInf, kInf, kInf, 2.5});
  return d;
}

// x1 + x2 ≥ 3 with x ∈ [0, 1]²: infeasible.
QpData infeasible() {
  QpData d;
  d.P = Eigen::MatrixXd::Identity(2, 2);
  d.q = Eigen::VectorXd::Zero(2);
  d.A = vec({1, 1}).transpose();
  d.l = vec({3});
  d.u = vec({kInf});
  d.lb = vec({0, 0});
  d.ub = vec({1, 1});
  return d;
}

// min −x1 + ½x2² s.t. x1 − x2 ≥ 0: unbounded below along x1.
QpData unbounded() {
  QpData d;
  d.P = Eigen::MatrixXd::Zero(2, 2);
  d.P(1, 1) = 1;
  d.q = vec({-1, 0});
  d.A = vec({1, -1}).transpose();
  d.l = vec({0});
  d.u = vec({kInf});
  return d;
}

// min ½‖x − (3, 4)‖² s.t. ‖x‖ ≤ 1 → x = (0.6, 0.8), f = 8.
QpData cone_projection() {
  QpData d;
  const Eigen::VectorXd c = vec({3, 4});
  d.P = Eigen::MatrixXd::Identity(2, 2);
  d.q = -c;
  d.r = 0.5 * c.squaredNorm();
  SecondOrderCone k;
  k.G = Eigen::MatrixXd::Identity(2, 2);
  k.h = Eigen::VectorXd::Zero(2);
  k.c = Eigen::VectorXd::Zero(2);
  k.d = 1;
  d.cones.push_back(k);
  return d;
}

// A friction-cone-like problem: min ½‖f − f_des‖² with ‖(f_x, f_y)‖ ≤ μ f_z, f_z ≤ 2,
// f_des = (2, 0, 1), μ = 0.5. On the cone boundary the optimum is x = (a, 0, b) with the
// projection of (2, 1) onto the 2-d cone |a| ≤ 0.5 b: the cone's ray is (0.5, 1)/‖·‖,
// projection = ((2·0.5 + 1)/1.25)·(0.5, 1) = (0.8, 1.6); f = ½(1.2² + 0.6²) = 0.9.
QpData friction_cone() {
  QpData d;
  const Eigen::VectorXd c = vec({2, 0, 1});
  d.P = Eigen::MatrixXd::Identity(3, 3);
  d.q = -c;
  d.r = 0.5 * c.squaredNorm();
  SecondOrderCone k;
  k.G = Eigen::MatrixXd::Zero(2, 3);
  k.G(0, 0) = k.G(1, 1) = 1;
  k.h = Eigen::VectorXd::Zero(2);
  k.c = vec({0, 0, 0.5});
  d.cones.push_back(k);
  d.ub = vec({kInf, kInf, 2});
  return d;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"equality_only", equality_only, vec({1, 1, 1}), 1.5},
      {"active_bounds", active_bounds, vec({1, -1, 0.5}), 2.5},
      {"active_inequalities", active_inequalities, vec({0.5, 0.5}), -1.75},
      {"degenerate", degenerate, vec({1, 1}), 1, SolverStatus::kSolved, true},
      {"linear_program", linear_program, vec({0, 1}), 1},
      {"equality_and_bound", equality_and_bound, vec({1.0 / 6, 7.0 / 6, 13.0 / 6, 2.5}),
       0.5 * (3 * std::pow(5.0 / 6, 2) + 2.25)},
      {"infeasible", infeasible, std::nullopt, 0, SolverStatus::kInfeasible},
      {"unbounded", unbounded, std::nullopt, 0, SolverStatus::kUnbounded},
      {"cone_projection", cone_projection, vec({0.6, 0.8}), 8},
      {"friction_cone", friction_cone, vec({0.8, 0, 1.6}), 0.9},
  };
  return all;
}

std::vector<std::string> registered() {
  std::vector<std::string> names;
  for (const Solver* s : all_solvers()) names.push_back(s->name());
  return names;
}

// The problem features a solver must declare to take `qp`.
bool capabilities_cover(const SolverCapabilities& caps, const QuadraticProgram& qp) {
  return (!qp.has_cones() || caps.cones) && (!qp.has_inequalities() || caps.linear_constraints) &&
         (!qp.has_equalities() || caps.equality_constraints) && (!qp.has_bounds() || caps.bounds) &&
         (!qp.has_equalities() || !qp.has_bounds() || caps.equalities_with_bounds);
}

using Param = std::tuple<std::string, size_t>;

class Conformance : public ::testing::TestWithParam<Param> {};

TEST_P(Conformance, SolvesWithinDeclaredAccuracyOrSaysUnsupported) {
  const Solver* solver = find_solver(std::get<0>(GetParam()));
  ASSERT_NE(solver, nullptr);
  const Case& c = cases()[std::get<1>(GetParam())];
  const QuadraticProgram qp(c.make());
  const SolverCapabilities caps = solver->capabilities();
  SolverOptions options;
  options.accept_tolerance = caps.accuracy;  // each backend is held to its own declaration
  if (c.expected != SolverStatus::kSolved) {
    // Backends that cannot detect these cases iterate to their limits; keep the suite fast.
    options.max_iterations = 300;
    options.time_limit_s = 5;
  }
  const SolverResult r = solver->solve(qp, options);
  EXPECT_EQ(r.solver, solver->name());
  SCOPED_TRACE(solver->name() + " on " + c.name + ": " + to_string(r.status) + ": " + r.message);

  if (r.status == SolverStatus::kUnsupported) {
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.message, solver->unsupported_reason(qp));
    return;
  }
  // Not unsupported: then the capabilities must have covered the problem.
  EXPECT_TRUE(capabilities_cover(caps, qp));

  if (c.expected == SolverStatus::kInfeasible) {
    EXPECT_NE(r.status, SolverStatus::kSolved);
    if (caps.detects_infeasibility) {
      EXPECT_EQ(r.status, SolverStatus::kInfeasible);
    }
    return;
  }
  if (c.expected == SolverStatus::kUnbounded) {
    EXPECT_NE(r.status, SolverStatus::kSolved);
    if (caps.detects_unboundedness) {
      EXPECT_EQ(r.status, SolverStatus::kUnbounded);
    }
    return;
  }
  ASSERT_EQ(r.status, SolverStatus::kSolved);
  const double acc = caps.accuracy;
  ASSERT_EQ(r.x.size(), qp.num_variables());
  if (c.x_star) {
    const double x_tol = c.x_to_sqrt_accuracy ? std::sqrt(acc) : 10 * acc;
    EXPECT_LE((r.x - *c.x_star).lpNorm<Eigen::Infinity>(), x_tol)
        << "x = " << r.x.transpose() << ", expected " << c.x_star->transpose();
  }
  EXPECT_NEAR(r.objective, c.f_star, acc * (1 + std::abs(c.f_star)));
  EXPECT_NEAR(r.objective, qp.objective(r.x), 1e-12 * (1 + std::abs(r.objective)));
  EXPECT_LE(r.residuals.primal, acc);
  EXPECT_LE(r.residuals.dual, acc) << "y = " << r.y.transpose() << ", z = " << r.z.transpose();
  EXPECT_LE(r.residuals.gap, acc);
  EXPECT_GE(r.solve_time_s, 0);
  if (caps.duals) {
    EXPECT_TRUE(r.has_duals);
  }
}

// A solver that declares every feature of a strictly convex problem never turns it down.
TEST_P(Conformance, DeclaredCapabilityIsNeverUnsupported) {
  const Solver* solver = find_solver(std::get<0>(GetParam()));
  ASSERT_NE(solver, nullptr);
  const Case& c = cases()[std::get<1>(GetParam())];
  const QuadraticProgram qp(c.make());
  const bool strictly_convex = Eigen::LLT<Eigen::MatrixXd>(qp.P()).info() == Eigen::Success;
  if (!strictly_convex || !capabilities_cover(solver->capabilities(), qp)) {
    // Then unsupported is allowed, but only with a reason.
    SolverOptions options;
    options.max_iterations = 300;
    options.time_limit_s = 5;
    const SolverResult r = solver->solve(qp, options);
    if (r.status == SolverStatus::kUnsupported) {
      EXPECT_FALSE(r.message.empty());
    }
    return;
  }
  EXPECT_EQ(solver->unsupported_reason(qp), "") << solver->name() << " on " << c.name;
  SolverOptions options;
  options.max_iterations = 300;
  options.time_limit_s = 5;
  EXPECT_NE(solver->solve(qp, options).status, SolverStatus::kUnsupported);
}

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
  std::string s = std::get<0>(info.param) + "_" + cases()[std::get<1>(info.param)].name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, Conformance,
                         ::testing::Combine(::testing::ValuesIn(registered()),
                                            ::testing::Range<size_t>(0, cases().size())),
                         param_name);

TEST(Registry, NamesAreUniqueAndResolvable) {
  const std::vector<std::string> names = solver_names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.back(), "auto");
  for (size_t i = 0; i < names.size(); ++i)
    for (size_t j = i + 1; j < names.size(); ++j) EXPECT_NE(names[i], names[j]);
  const QuadraticProgram qp(equality_only());
  EXPECT_EQ(resolve_solver("", qp).name(), kDefaultSolverName);
  EXPECT_EQ(resolve_solver("nlopt-slsqp", qp).name(), "nlopt-slsqp");
  EXPECT_NO_THROW(resolve_solver("auto", qp));
  try {
    resolve_solver("no-such-solver", qp);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ipopt"), std::string::npos) << e.what();
  }
}

TEST(Registry, AutoPicksASolverThatAcceptsTheProblem) {
  for (const Case& c : cases()) {
    const QuadraticProgram qp(c.make());
    const Solver* s = choose_solver(qp);
    ASSERT_NE(s, nullptr) << c.name;
    EXPECT_EQ(s->unsupported_reason(qp), "") << c.name;
  }
}

// Random feasible strictly convex QPs with known optima (known_optimum_qp.h): no backend may
// claim "solved" at a point other than x* (qpbenchmark's rule, checked against the constructed
// optimum, independent of the residual check Solver::solve applies), and the backends that
// declare every feature of these problems solve them.
class KnownOptimum : public ::testing::TestWithParam<std::string> {};

TEST_P(KnownOptimum, NoWrongSolvedClaims) {
  const Solver* solver = find_solver(GetParam());
  ASSERT_NE(solver, nullptr);
  const SolverCapabilities caps = solver->capabilities();
  constexpr int kProblems = 40;
  int taken = 0, solved = 0, wrong = 0;
  std::string first_wrong;
  for (unsigned seed = 1; seed <= kProblems; ++seed) {
    const testing::KnownOptimumQp k = testing::make_known_optimum_qp(seed);
    const QuadraticProgram qp(k.data);
    SolverOptions options;
    options.accept_tolerance = caps.accuracy;
    options.time_limit_s = 5;
    const SolverResult r = solver->solve(qp, options);
    if (r.status == SolverStatus::kUnsupported) continue;
    ++taken;
    if (r.status != SolverStatus::kSolved) continue;
    ++solved;
    // P ⪰ 0.2 I: ‖x − x*‖² ≤ 2(f − f*)/0.2 at a feasible point, so these bounds are loose for
    // a right answer and far below the errors of a wrong one.
    const double x_err = (r.x - k.x_star).lpNorm<Eigen::Infinity>();
    const double f_err = std::abs(r.objective - k.f_star) / (1 + std::abs(k.f_star));
    if (x_err > 1e-3 || f_err > 1e-5) {
      ++wrong;
      if (first_wrong.empty())
        first_wrong = k.data.name + ": x error " + std::to_string(x_err) + ", f error " +
                      std::to_string(f_err) + " (" + r.message + ")";
    }
  }
  EXPECT_EQ(wrong, 0) << solver->name() << ": " << wrong << " wrong solved claims of " << solved
                      << "; first: " << first_wrong;
  // Every problem has rows and bounds, so only a backend declaring both together takes them.
  if (caps.linear_constraints && caps.equality_constraints && caps.bounds &&
      caps.equalities_with_bounds) {
    EXPECT_GT(taken, 0) << solver->name();
  }
  // These solve every one (measured 40/40; clp solved none before its P-triangle fix, Ipopt
  // lost the multipliers of the fixed variables before fixed_variable_treatment).
  static const std::set<std::string> kSolveAll = {"ipopt", "cgal-exact", "clp", "shelfplan-gi",
                                                  "shelfplan-ipm"};
  if (kSolveAll.count(solver->name())) {
    EXPECT_EQ(solved, taken) << solver->name();
  }
  RecordProperty("taken", taken);
  RecordProperty("solved", solved);
  std::printf("%s: %d of %d known-optimum QPs taken, %d solved, %d wrong claims\n",
              solver->name().c_str(), taken, kProblems, solved, wrong);
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, KnownOptimum, ::testing::ValuesIn(registered()),
                         [](const ::testing::TestParamInfo<std::string>& solver) {
                           std::string s = solver.param;
                           for (char& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

}  // namespace
}  // namespace shelfplan
