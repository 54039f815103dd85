#include "optim/solvers/cgal_exact_solver.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shelfplan {
namespace {

using ET = CGAL::Gmpzf;
using Solution = CGAL::Quadratic_program_solution<ET>;

// CGAL's solver adds input entries in the input number type (D_ij + D_ji of the quadratic
// part, in QP_basis_inverse::transition): with doubles near the top of their range the sum is
// infinite and GMP's conversion of it raises SIGFPE (P(0,0) = 9e307 did). Above this
// magnitude the program is handed to CGAL in the exact type itself.
constexpr double kDoubleSafeMagnitude = 1e300;

// Largest finite magnitude among the problem's numbers (infinite sides excluded).
double max_magnitude(const QuadraticProgram& qp) {
  double m = std::max({qp.P().cwiseAbs().maxCoeff(), qp.q().cwiseAbs().maxCoeff(),
                       qp.A().size() ? qp.A().cwiseAbs().maxCoeff() : 0.0});
  for (const Eigen::VectorXd* v : {&qp.l(), &qp.u(), &qp.lb(), &qp.ub()})
    for (Eigen::Index i = 0; i < v->size(); ++i)
      if (std::isfinite((*v)(i))) m = std::max(m, std::abs((*v)(i)));
  return m;
}

class CgalExactSolver : public Solver {
 public:
  std::string name() const override { return "cgal-exact"; }
  std::string version() const override { return CGAL_VERSION_STR; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.linear_constraints = c.equality_constraints = c.bounds = true;
    c.exact_arithmetic = true;
    c.duals = true;
    c.detects_infeasibility = c.detects_unboundedness = true;
    c.accuracy = 1e-12;
    return c;
  }

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions&) const override {
    if (max_magnitude(qp) > kDoubleSafeMagnitude) return solve_as<ET>(qp);
    return solve_as<double>(qp);
  }

 private:
  // NT: the number type of the program handed to CGAL (double, or ET for huge entries).
  template <typename NT>
  static SolverResult solve_as(const QuadraticProgram& qp) {
    const int n = qp.num_variables(), m = qp.num_constraints();
    CGAL::Quadratic_program<NT> p(CGAL::SMALLER, false, NT(0), false, NT(0));  // free variables
    // Each of our rows maps to up to two CGAL rows; `origin` remembers which.
    std::vector<int> origin;
    int row = 0;
    auto add_row = [&](int i, CGAL::Comparison_result rel, double b) {
      for (int j = 0; j < n; ++j)
        if (qp.A()(i, j) != 0) p.set_a(j, row, qp.A()(i, j));
      p.set_b(row, b);
      p.set_r(row, rel);
      origin.push_back(i);
      ++row;
    };
    for (int i = 0; i < m; ++i) {
      const double l = qp.l()(i), u = qp.u()(i);
      if (l == u) {
        add_row(i, CGAL::EQUAL, u);
        continue;
      }
      if (std::isfinite(u)) add_row(i, CGAL::SMALLER, u);
      if (std::isfinite(l)) add_row(i, CGAL::LARGER, l);
    }
    for (int j = 0; j < n; ++j) {
      if (std::isfinite(qp.lb()(j))) p.set_l(j, true, qp.lb()(j));
      if (std::isfinite(qp.ub()(j))) p.set_u(j, true, qp.ub()(j));
      p.set_c(j, qp.q()(j));  // also makes CGAL's n cover unused variables
      // CGAL minimises xᵀDx + cᵀx and set_d takes the entries of 2D = P (lower triangle).
      for (int k = 0; k <= j; ++k)
        if (qp.P()(j, k) != 0) p.set_d(j, k, qp.P()(j, k));
    }

    const Solution s = CGAL::solve_quadratic_program(p, ET());
    SolverResult result;
    result.iterations = s.number_of_iterations();
    if (s.is_infeasible()) {
      result.status = SolverStatus::kInfeasible;
      result.message = "cgal-exact: infeasible (exact)";
      return result;
    }
    if (s.is_unbounded()) {
      result.status = SolverStatus::kUnbounded;
      result.message = "cgal-exact: unbounded (exact)";
      return result;
    }
    if (!s.is_optimal()) {
      result.status = SolverStatus::kNumericalError;
      result.message = "cgal-exact: no optimal solution reported";
      return result;
    }
    result.status = SolverStatus::kSolved;
    result.message = "cgal-exact: optimal (exact, rounded to double)";
    result.x.resize(n);
    auto xi = s.variable_values_begin();
    for (int j = 0; j < n; ++j, ++xi) result.x(j) = CGAL::to_double(*xi);
    // Certificate: λ ≥ 0 on ≤ rows, ≤ 0 on ≥ rows — the benchmark convention's y.
    result.y = Eigen::VectorXd::Zero(m);
    auto li = s.optimality_certificate_begin();
    for (int r = 0; r < row; ++r, ++li) result.y(origin[r]) += CGAL::to_double(*li);
    // Bound multipliers are the reduced costs of the variables CGAL left at a bound (exactly
    // there, so the comparison is exact); every other variable has z = 0, and whatever rounding
    // remains in its stationarity row shows in the dual residual.
    const Eigen::VectorXd reduced = -(qp.P() * result.x + qp.q() + qp.A().transpose() * result.y);
    result.z = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < n; ++j)
      if (result.x(j) == qp.lb()(j) || result.x(j) == qp.ub()(j)) result.z(j) = reduced(j);
    result.has_duals = true;
    return result;
  }
};

}  // namespace

const Solver& cgal_exact_solver() {
  static const CgalExactSolver solver;
  return solver;
}

}  // namespace shelfplan
