#include "optim/solvers/ipopt_solver.h"

#include "optim/solvers/presolve.h"

#include <IpoptConfig.h>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace shelfplan {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInf = 1e20;  // ≥ nlp_upper_bound_inf (1e19): Ipopt treats it as none

double to_ipopt(double v) { return std::isinf(v) ? (v > 0 ? kIpoptInf : -kIpoptInf) : v; }

// The QP as an Ipopt NLP. Rows: the m rows of A, then per cone the linear row t = cᵀx + d ≥ 0
// and the quadratic row t² − ‖Gx + h‖² ≥ 0.
class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp(const QuadraticProgram& qp, const SolverOptions& options)
      : qp_(qp), options_(options), rows_(presolved_rows(qp)) {
    const int n = qp.num_variables();
    mA_ = static_cast<Index>(rows_.size());
    A_.resize(mA_, n);
    for (Index i = 0; i < mA_; ++i) A_.row(i) = qp.A().row(rows_[i]);
    for (Index i = 0; i < mA_; ++i)
      for (int j = 0; j < n; ++j)
        if (A_(i, j) != 0) jac_.push_back({i, j});
    Index row = mA_;
    // Hessian structure: lower triangle of P plus the dense block of each cone's support.
    std::vector<char> hess(static_cast<size_t>(n) * n, 0);
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i)
        if (qp.P()(i, j) != 0) hess[i * n + j] = 1;
    for (const SecondOrderCone& c : qp.cones()) {
      std::vector<int> support;
      for (int j = 0; j < n; ++j)
        if (c.c(j) != 0 || c.G.col(j).cwiseAbs().maxCoeff() != 0) support.push_back(j);
      for (int j = 0; j < n; ++j)
        if (c.c(j) != 0) jac_.push_back({row, j});
      for (int j : support) jac_.push_back({row + 1, j});
      for (int a : support)
        for (int b : support)
          if (a >= b) hess[a * n + b] = 1;
      cone_support_.push_back(std::move(support));
      row += 2;
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j)
        if (hess[i * n + j]) hess_.push_back({i, j});
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_.num_variables();
    m = mA_ + 2 * static_cast<Index>(qp_.cones().size());
    nnz_jac_g = static_cast<Index>(jac_.size());
    nnz_h_lag = static_cast<Index>(hess_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = to_ipopt(qp_.lb()(j));
      x_u[j] = to_ipopt(qp_.ub()(j));
    }
    for (Index i = 0; i < mA_; ++i) {
      g_l[i] = to_ipopt(qp_.l()(rows_[i]));
      g_u[i] = to_ipopt(qp_.u()(rows_[i]));
    }
    for (Index i = mA_; i < m; ++i) {
      g_l[i] = 0;
      g_u[i] = kIpoptInf;
    }
    return true;
  }

  bool get_constraints_linearity(Index m, LinearityType* types) override {
    for (Index i = 0; i < m; ++i)
      types[i] = (i < mA_ || (i - mA_) % 2 == 0) ? Ipopt::TNLP::LINEAR : Ipopt::TNLP::NON_LINEAR;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (!init_x) return true;
    const bool warm = options_.warm_start_x && options_.warm_start_x->size() == n;
    for (Index j = 0; j < n; ++j) {
      // Ipopt pushes the point into the interior of the bounds itself.
      const double x0 = warm ? (*options_.warm_start_x)(j) : 0.0;
      x[j] = std::clamp(x0, qp_.lb()(j), qp_.ub()(j));
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = qp_.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) =
        qp_.P() * Eigen::Map<const Eigen::VectorXd>(x, n) + qp_.q();
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (mA_ > 0) Eigen::Map<Eigen::VectorXd>(g, mA_) = A_ * xv;
    Index row = mA_;
    for (const SecondOrderCone& c : qp_.cones()) {
      const double t = c.c.dot(xv) + c.d;
      g[row] = t;
      g[row + 1] = t * t - (c.G * xv + c.h).squaredNorm();
      row += 2;
    }
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (size_t k = 0; k < jac_.size(); ++k) {
        iRow[k] = jac_[k].first;
        jCol[k] = jac_[k].second;
      }
      return true;
    }
    size_t k = 0;
    for (; k < jac_.size() && jac_[k].first < mA_; ++k)
      values[k] = A_(jac_[k].first, jac_[k].second);
    if (qp_.cones().empty()) return true;
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    for (size_t ci = 0; ci < qp_.cones().size(); ++ci) {
      const SecondOrderCone& c = qp_.cones()[ci];
      for (Index j = 0; j < n; ++j)
        if (c.c(j) != 0) values[k++] = c.c(j);
      const double t = c.c.dot(xv) + c.d;
      const Eigen::VectorXd grad = 2 * t * c.c - 2 * c.G.transpose() * (c.G * xv + c.h);
      for (int j : cone_support_[ci]) values[k++] = grad(j);
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (size_t k = 0; k < hess_.size(); ++k) {
        iRow[k] = hess_[k].first;
        jCol[k] = hess_[k].second;
      }
      return true;
    }
    Eigen::MatrixXd H = obj_factor * qp_.P();
    Index row = mA_;
    for (const SecondOrderCone& c : qp_.cones()) {
      const double mu = lambda[row + 1];
      H += mu * (2 * c.c * c.c.transpose() - 2 * c.G.transpose() * c.G);
      row += 2;
    }
    for (size_t k = 0; k < hess_.size(); ++k) values[k] = H(hess_[k].first, hess_[k].second);
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    // Ipopt: ∇f + Jᵀλ − z_L + z_U = 0, the benchmark convention's z is z_U − z_L.
    z_ = Eigen::Map<const Eigen::VectorXd>(z_U, n) - Eigen::Map<const Eigen::VectorXd>(z_L, n);
    y_ = Eigen::VectorXd::Zero(qp_.num_constraints());  // dropped rows have zero duals
    for (Index i = 0; i < mA_; ++i) y_(rows_[i]) = lambda[i];
    cone_duals_.clear();
    Index row = mA_;
    const Eigen::VectorXd xv = x_;
    for (const SecondOrderCone& c : qp_.cones()) {
      // Ipopt's multipliers of the ≥ rows are ≤ 0; with μ = −λ_g, ν = −λ_t the stationarity
      // term is μ∇g + νc = (2μt + ν)c + Gᵀ(−2μ(Gx + h)), i.e. s = 2μt + ν, w = −2μ(Gx + h).
      const double nu = -lambda[row], mu = -lambda[row + 1];
      const double t = c.c.dot(xv) + c.d;
      Eigen::VectorXd sw(c.G.rows() + 1);
      sw(0) = 2 * mu * t + nu;
      sw.tail(c.G.rows()) = -2 * mu * (c.G * xv + c.h);
      cone_duals_.push_back(std::move(sw));
      row += 2;
    }
    (void)m;
    have_solution_ = true;
  }

  bool have_solution_ = false;
  Eigen::VectorXd x_, y_, z_;
  std::vector<Eigen::VectorXd> cone_duals_;

 private:
  const QuadraticProgram& qp_;
  const SolverOptions& options_;
  std::vector<int> rows_;  // rows of A handed to Ipopt (optim/solvers/presolve.h)
  Index mA_ = 0;
  Eigen::MatrixXd A_;
  std::vector<std::pair<Index, Index>> jac_, hess_;
  std::vector<std::vector<int>> cone_support_;
};

struct StatusMap {
  SolverStatus status;
  const char* message;
};

StatusMap map_status(Ipopt::ApplicationReturnStatus s) {
  using S = SolverStatus;
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return {S::kSolved, "optimal solution found"};
    case Ipopt::Solved_To_Acceptable_Level:
      return {S::kSolved, "solved to the acceptable (looser) tolerance level"};
    case Ipopt::Infeasible_Problem_Detected:
      return {S::kInfeasible, "converged to a point of local infeasibility"};
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return {S::kNumericalError, "search direction became too small"};
    case Ipopt::Diverging_Iterates:
      return {S::kUnbounded, "iterates diverging (problem probably unbounded)"};
    case Ipopt::User_Requested_Stop:
      return {S::kNumericalError, "user requested stop"};
    case Ipopt::Feasible_Point_Found:
      return {S::kNumericalError, "feasible point found"};
    case Ipopt::Maximum_Iterations_Exceeded:
      return {S::kIterationLimit, "maximum number of iterations exceeded"};
    case Ipopt::Restoration_Failed:
      return {S::kNumericalError, "restoration phase failed"};
    case Ipopt::Error_In_Step_Computation:
      return {S::kNumericalError, "error in step computation"};
    case Ipopt::Maximum_CpuTime_Exceeded:
      return {S::kTimeLimit, "maximum CPU time exceeded"};
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return {S::kNumericalError, "not enough degrees of freedom (more equalities than variables)"};
    case Ipopt::Invalid_Problem_Definition:
      return {S::kNumericalError, "invalid problem definition"};
    case Ipopt::Invalid_Option:
      return {S::kNumericalError, "invalid option"};
    case Ipopt::Invalid_Number_Detected:
      return {S::kNumericalError, "invalid number (NaN or Inf) detected"};
    case Ipopt::Insufficient_Memory:
      return {S::kNumericalError, "insufficient memory"};
    default:
      return {S::kNumericalError, "internal error or exception in Ipopt"};
  }
}

// One application for the process, created on first use; every solve takes the mutex and
// sets all options it relies on, so solves do not leak settings into each other.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

class IpoptSolver : public Solver {
 public:
  std::string name() const override { return "ipopt"; }
  std::string version() const override { return IPOPT_VERSION; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.linear_constraints = c.equality_constraints = c.bounds = c.cones = true;
    c.warm_start = true;
    c.duals = true;
    return c;
  }

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions& options) const override {
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    static Ipopt::SmartPtr<Ipopt::IpoptApplication> app = [] {
      Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
      a->Options()->SetStringValue("sb", "yes");
      a->Options()->SetIntegerValue("print_level", 0);
      a->Options()->SetStringValue("option_file_name", "");
      a->Initialize();
      return a;
    }();
    SolverResult result;
    Ipopt::OptionsList& o = *app->Options();
    const bool linear = !qp.has_cones();
    o.SetIntegerValue("print_level", options.verbose ? 5 : 0);
    o.SetStringValue("hessian_approximation", "exact");
    o.SetStringValue("hessian_constant", linear ? "yes" : "no");
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", linear ? "yes" : "no");
    o.SetStringValue("mu_strategy", "adaptive");
    o.SetNumericValue("tol", options.tolerance);
    o.SetNumericValue("constr_viol_tol", options.tolerance);
    o.SetNumericValue("dual_inf_tol", options.tolerance);
    o.SetNumericValue("compl_inf_tol", options.tolerance);
    // Ipopt relaxes every bound by 1e-8·max(1, |bound|) by default: on Maros–Meszaros bounds
    // of 1e6 that alone is a primal residual of 1e-2, and the multipliers then satisfy
    // complementarity only for the relaxed bounds. The QP is solved with its own bounds.
    o.SetNumericValue("bound_relax_factor", 0.0);
    // Ipopt's default treatment of a variable with lb = ub removes it from the problem and
    // then reports no bound multiplier for it (z = 0), so its stationarity row is left unmet
    // (HS35MOD: dual residual 1.0). As a constraint its multiplier comes back.
    o.SetStringValue("fixed_variable_treatment", "make_constraint");
    // Ipopt's "acceptable" exit (15 iterations below acceptable_* tolerances) defaults to a dual
    // infeasibility of 1e10; keep it within 100 × the requested tolerance.
    o.SetNumericValue("acceptable_tol", 100 * options.tolerance);
    o.SetNumericValue("acceptable_dual_inf_tol", 100 * options.tolerance);
    o.SetNumericValue("acceptable_constr_viol_tol", 100 * options.tolerance);
    o.SetNumericValue("acceptable_compl_inf_tol", 100 * options.tolerance);
    o.SetIntegerValue("max_iter", options.max_iterations);
    o.SetNumericValue("max_cpu_time", std::isfinite(options.time_limit_s)
                                          ? std::max(1e-3, options.time_limit_s)
                                          : 1e6);
    for (const auto& [key, value] : options.backend) {
      bool set = false;
      char* end = nullptr;
      const long iv = std::strtol(value.c_str(), &end, 10);
      if (end && *end == 0 && !value.empty()) set = o.SetIntegerValue(key, static_cast<int>(iv));
      if (!set) {
        const double dv = std::strtod(value.c_str(), &end);
        if (end && *end == 0 && !value.empty()) set = o.SetNumericValue(key, dv);
      }
      if (!set) set = o.SetStringValue(key, value);
      if (!set) {
        result.status = SolverStatus::kUnsupported;
        result.message = "ipopt: cannot set option " + key + "=" + value;
        return result;
      }
    }
    Ipopt::SmartPtr<QpTnlp> nlp = new QpTnlp(qp, options);
    const Ipopt::ApplicationReturnStatus s = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
    const StatusMap mapped = map_status(s);
    result.status = mapped.status;
    result.message = std::string("ipopt: ") + mapped.message;
    if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
    if (nlp->have_solution_) {
      result.x = nlp->x_;
      result.y = nlp->y_;
      result.z = nlp->z_;
      result.cone_duals = nlp->cone_duals_;
      result.has_duals = true;
    }
    return result;
  }
};

}  // namespace

const Solver& ipopt_solver() {
  static const IpoptSolver solver;
  return solver;
}

}  // namespace shelfplan
