#include "optim/solvers/clp_solver.h"

#include <ClpConfig.h>
#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shelfplan {
namespace {

constexpr double kLargestCost = 1e10;  // larger objectives are scaled down (see do_solve)

double to_clp(double v) { return std::isinf(v) ? (v > 0 ? COIN_DBL_MAX : -COIN_DBL_MAX) : v; }

class ClpSolver : public Solver {
 public:
  std::string name() const override { return "clp"; }
  std::string version() const override { return CLP_VERSION; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.linear_constraints = c.equality_constraints = c.bounds = true;
    c.warm_start = false;
    c.duals = true;
    c.detects_infeasibility = c.detects_unboundedness = true;
    return c;
  }

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions& options) const override {
    const int n = qp.num_variables(), m = qp.num_constraints();
    // CLP aborts the process on a cost of magnitude ≥ 1e25 (an assertion in
    // ClpSimplex::createRim, q = 1e25 did). Scaling the objective does not move the optimum,
    // so huge objectives are handed over divided by their largest entry (duals scaled back).
    const double largest = std::max(qp.q().cwiseAbs().maxCoeff(), qp.P().cwiseAbs().maxCoeff());
    const double obj_scale = largest > kLargestCost ? 1.0 / largest : 1.0;
    const Eigen::VectorXd q = obj_scale * qp.q();
    // Column-major sparse copies of A and of the lower triangle of P: CLP's
    // loadQuadraticObjective takes one triangle and adds the mirror of every off-diagonal
    // entry itself (ClpQuadraticObjective without fullMatrix_), so handing it the full P made
    // its objective ½xᵀ(P + offdiag(P))x: "optimal" answers of another problem.
    std::vector<CoinBigIndex> a_start{0}, p_start{0};
    std::vector<int> a_index, p_index;
    std::vector<double> a_value, p_value;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < m; ++i)
        if (qp.A()(i, j) != 0) {
          a_index.push_back(i);
          a_value.push_back(qp.A()(i, j));
        }
      a_start.push_back(static_cast<CoinBigIndex>(a_index.size()));
      for (int i = j; i < n; ++i)
        if (qp.P()(i, j) != 0) {
          p_index.push_back(i);
          p_value.push_back(obj_scale * qp.P()(i, j));
        }
      p_start.push_back(static_cast<CoinBigIndex>(p_index.size()));
    }
    std::vector<double> col_lb(n), col_ub(n), row_lb(m), row_ub(m);
    for (int j = 0; j < n; ++j) {
      col_lb[j] = to_clp(qp.lb()(j));
      col_ub[j] = to_clp(qp.ub()(j));
    }
    for (int i = 0; i < m; ++i) {
      row_lb[i] = to_clp(qp.l()(i));
      row_ub[i] = to_clp(qp.u()(i));
    }
    ClpSimplex model;
    model.setLogLevel(options.verbose ? 1 : 0);
    model.loadProblem(n, m, a_start.data(), a_index.data(), a_value.data(), col_lb.data(),
                      col_ub.data(), q.data(), row_lb.data(), row_ub.data());
    if (!p_value.empty())
      model.loadQuadraticObjective(n, p_start.data(), p_index.data(), p_value.data());
    model.setPrimalTolerance(std::max(1e-10, options.tolerance));
    model.setDualTolerance(std::max(1e-10, options.tolerance));
    model.setMaximumIterations(options.max_iterations);
    if (std::isfinite(options.time_limit_s)) model.setMaximumSeconds(options.time_limit_s);
    // Default: CLP's quadratic primal simplex, the method that passes the conformance suite.
    // Its barrier (algorithm=barrier, no crossover) is more accurate on many Maros–Meszaros
    // problems but reports an infeasible QP as solved and aborts the process on an unbounded
    // one (an assertion in ClpPredictorCorrector::setupForSolve in Debian's CLP 1.17.6), so it
    // is opt-in only.
    const auto algo = options.backend.find("algorithm");
    const std::string method = algo == options.backend.end() ? "primal" : algo->second;
    if (method == "primal") {
      model.primal();
    } else if (method == "barrier" || method == "barrier-crossover") {
      model.barrier(method == "barrier-crossover");
    } else {
      SolverResult bad;
      bad.status = SolverStatus::kUnsupported;
      bad.message = "clp: unknown algorithm '" + method + "' (primal, barrier, barrier-crossover)";
      return bad;
    }

    SolverResult result;
    result.iterations = model.numberIterations();
    const int status = model.status(), secondary = model.secondaryStatus();
    switch (status) {
      case 0:
        result.status = SolverStatus::kSolved;
        result.message = "clp: optimal";
        if (secondary >= 2 && secondary <= 4)
          result.message += " for the scaled problem; the unscaled one has infeasibilities";
        break;
      case 1:
        result.status = SolverStatus::kInfeasible;
        result.message = "clp: primal infeasible";
        break;
      case 2:
        result.status = SolverStatus::kUnbounded;
        result.message = "clp: dual infeasible (unbounded)";
        break;
      case 3:
        result.status = secondary == 9 ? SolverStatus::kTimeLimit : SolverStatus::kIterationLimit;
        result.message =
            secondary == 9 ? "clp: stopped on the time limit" : "clp: stopped on iterations";
        break;
      default:
        result.status = SolverStatus::kNumericalError;
        result.message = "clp: stopped on errors (status " + std::to_string(status) +
                         ", secondary " + std::to_string(secondary) + ")";
        break;
    }
    if (status == 1 || status == 2) return result;  // the point is not meaningful
    result.x = Eigen::Map<const Eigen::VectorXd>(model.primalColumnSolution(), n);
    // CLP's QP path can stop "optimal" with a variable at its infinity (1e30) on an unbounded
    // problem: that is an unbounded ray, not a solution.
    if (result.status == SolverStatus::kSolved && result.x.cwiseAbs().maxCoeff() >= 1e20) {
      result.status = SolverStatus::kUnbounded;
      result.message = "clp: reported optimal with a variable at infinity (unbounded)";
      result.x.resize(0);
      return result;
    }
    // CLP: reduced cost d = q + Px − Aᵀπ; the benchmark convention has Px + q + Aᵀy + z = 0.
    result.y = -Eigen::Map<const Eigen::VectorXd>(model.dualRowSolution(), m) / obj_scale;
    result.z = -Eigen::Map<const Eigen::VectorXd>(model.dualColumnSolution(), n) / obj_scale;
    result.has_duals = true;
    return result;
  }
};

}  // namespace

const Solver& clp_solver() {
  static const ClpSolver solver;
  return solver;
}

}  // namespace shelfplan
