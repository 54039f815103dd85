#include "optim/solvers/nlopt_slsqp_solver.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include "optim/solvers/active_set_duals.h"
#include "optim/solvers/presolve.h"

namespace shelfplan {
namespace {

// The QP in NLopt's callback form: linear rows C x − d (= 0 or ≤ 0) and the cones.
struct NloptQp {
  const QuadraticProgram* qp = nullptr;
  Eigen::MatrixXd C_eq, C_in;  // row-major use below: NLopt wants gradient[i*n + j]
  Eigen::VectorXd d_eq, d_in;
  int evaluations = 0;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& p = *static_cast<NloptQp*>(data);
  ++p.evaluations;
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  const Eigen::VectorXd Px = p.qp->P() * xv;
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = Px + p.qp->q();
  return 0.5 * xv.dot(Px) + p.qp->q().dot(xv);
}

void linear_rows(unsigned m, double* result, unsigned n, const double* x, double* grad,
                 const Eigen::MatrixXd& C, const Eigen::VectorXd& d) {
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::Map<Eigen::VectorXd>(result, m) = C * xv - d;
  if (grad)
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m, n) =
        C;
}

void equalities(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto& p = *static_cast<NloptQp*>(data);
  linear_rows(m, result, n, x, grad, p.C_eq, p.d_eq);
}

void inequalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                  void* data) {
  auto& p = *static_cast<NloptQp*>(data);
  linear_rows(m, result, n, x, grad, p.C_in, p.d_in);
}

// Per cone: −t ≤ 0 and ‖Gx + h‖² − t² ≤ 0.
void cones(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto& p = *static_cast<NloptQp*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  unsigned row = 0;
  for (const SecondOrderCone& c : p.qp->cones()) {
    const double t = c.c.dot(xv) + c.d;
    const Eigen::VectorXd r = c.G * xv + c.h;
    result[row] = -t;
    result[row + 1] = r.squaredNorm() - t * t;
    if (grad) {
      Eigen::Map<Eigen::VectorXd>(grad + row * n, n) = -c.c;
      Eigen::Map<Eigen::VectorXd>(grad + (row + 1) * n, n) = 2 * c.G.transpose() * r - 2 * t * c.c;
    }
    row += 2;
  }
  (void)m;
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};

class NloptSlsqpSolver : public Solver {
 public:
  std::string name() const override { return "nlopt-slsqp"; }
  std::string version() const override {
    int major = 0, minor = 0, bugfix = 0;
    nlopt_version(&major, &minor, &bugfix);
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix);
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.linear_constraints = c.equality_constraints = c.bounds = c.cones = true;
    c.warm_start = true;
    return c;
  }

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions& options) const override {
    SolverResult result;
    const int n = qp.num_variables();
    NloptQp p;
    p.qp = &qp;
    std::vector<int> eq, up, lo;
    for (int i : presolved_rows(qp)) {
      if (qp.l()(i) == qp.u()(i)) {
        eq.push_back(i);
        continue;
      }
      if (std::isfinite(qp.u()(i))) up.push_back(i);
      if (std::isfinite(qp.l()(i))) lo.push_back(i);
    }
    p.C_eq.resize(static_cast<Eigen::Index>(eq.size()), n);
    p.d_eq.resize(static_cast<Eigen::Index>(eq.size()));
    for (size_t k = 0; k < eq.size(); ++k) {
      p.C_eq.row(static_cast<Eigen::Index>(k)) = qp.A().row(eq[k]);
      p.d_eq(static_cast<Eigen::Index>(k)) = qp.u()(eq[k]);
    }
    const size_t n_in = up.size() + lo.size();
    p.C_in.resize(static_cast<Eigen::Index>(n_in), n);
    p.d_in.resize(static_cast<Eigen::Index>(n_in));
    for (size_t k = 0; k < up.size(); ++k) {
      p.C_in.row(static_cast<Eigen::Index>(k)) = qp.A().row(up[k]);
      p.d_in(static_cast<Eigen::Index>(k)) = qp.u()(up[k]);
    }
    for (size_t k = 0; k < lo.size(); ++k) {
      p.C_in.row(static_cast<Eigen::Index>(up.size() + k)) = -qp.A().row(lo[k]);
      p.d_in(static_cast<Eigen::Index>(up.size() + k)) = -qp.l()(lo[k]);
    }

    std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter> opt(
        nlopt_create(NLOPT_LD_SLSQP, n));
    if (!opt) {
      result.message = "nlopt-slsqp: nlopt_create failed";
      return result;
    }
    nlopt_opt o = opt.get();
    nlopt_set_min_objective(o, objective, &p);
    nlopt_set_lower_bounds(o, qp.lb().data());
    nlopt_set_upper_bounds(o, qp.ub().data());
    const std::vector<double> tol_eq(eq.size(), options.tolerance),
        tol_in(n_in + 2 * qp.cones().size(), options.tolerance);
    if (!eq.empty())
      nlopt_add_equality_mconstraint(o, static_cast<unsigned>(eq.size()), equalities, &p,
                                     tol_eq.data());
    if (n_in > 0)
      nlopt_add_inequality_mconstraint(o, static_cast<unsigned>(n_in), inequalities, &p,
                                       tol_in.data());
    if (qp.has_cones())
      nlopt_add_inequality_mconstraint(o, static_cast<unsigned>(2 * qp.cones().size()), cones, &p,
                                       tol_in.data());
    nlopt_set_ftol_rel(o, 0.1 * options.tolerance);
    nlopt_set_xtol_rel(o, 0.1 * options.tolerance);
    nlopt_set_maxeval(o, options.max_iterations);
    if (std::isfinite(options.time_limit_s)) nlopt_set_maxtime(o, options.time_limit_s);

    Eigen::VectorXd x(n);
    const bool warm = options.warm_start_x && options.warm_start_x->size() == n;
    for (int j = 0; j < n; ++j)
      x(j) = std::clamp(warm ? (*options.warm_start_x)(j) : 0.0, qp.lb()(j), qp.ub()(j));
    double f = 0;
    const nlopt_result r = nlopt_optimize(o, x.data(), &f);
    result.iterations = p.evaluations;
    const char* errmsg = nlopt_get_errmsg(o);
    std::string detail = errmsg ? std::string(" (") + errmsg + ")" : "";
    switch (r) {
      case NLOPT_SUCCESS:
      case NLOPT_STOPVAL_REACHED:
      case NLOPT_FTOL_REACHED:
      case NLOPT_XTOL_REACHED:
        result.status = SolverStatus::kSolved;
        result.message = "nlopt-slsqp: converged";
        break;
      case NLOPT_MAXEVAL_REACHED:
        result.status = SolverStatus::kIterationLimit;
        result.message = "nlopt-slsqp: evaluation limit reached";
        break;
      case NLOPT_MAXTIME_REACHED:
        result.status = SolverStatus::kTimeLimit;
        result.message = "nlopt-slsqp: time limit reached";
        break;
      case NLOPT_ROUNDOFF_LIMITED:
        result.status = SolverStatus::kNumericalError;
        result.message = "nlopt-slsqp: roundoff limited" + detail;
        break;
      case NLOPT_OUT_OF_MEMORY:
        result.status = SolverStatus::kNumericalError;
        result.message = "nlopt-slsqp: out of memory";
        break;
      default:
        result.status = SolverStatus::kNumericalError;
        result.message = "nlopt-slsqp: failure" + detail +
                         "; SLSQP does not distinguish infeasible or unbounded problems";
        break;
    }
    if (x.allFinite() && result.status == SolverStatus::kSolved) {
      // SLSQP can stop "converged" at a point that violates the linearised constraints it
      // could not satisfy (an infeasible problem): that is not a solution.
      const double violation = compute_residuals(qp, x, nullptr, nullptr).primal;
      if (violation > std::max(1e-6, 1e3 * options.tolerance)) {
        result.status = SolverStatus::kNumericalError;
        result.message = "nlopt-slsqp: stopped at a point violating the constraints by " +
                         std::to_string(violation) + " (the problem may be infeasible)";
      }
    }
    if (x.allFinite()) {
      result.x = x;
      const DualEstimate duals = best_dual_estimate(qp, x, std::max(1e-7, 10 * options.tolerance));
      result.y = duals.y;
      result.z = duals.z;
      result.cone_duals = duals.cone_duals;
      result.has_duals = true;
      result.message += "; duals estimated by shelfplan from the active set";
    }
    return result;
  }
};

}  // namespace

const Solver& nlopt_slsqp_solver() {
  static const NloptSlsqpSolver solver;
  return solver;
}

}  // namespace shelfplan
