#include "optim/solvers/ceres_solver.h"

#include <ceres/ceres.h>
#include <ceres/version.h>

#include <Eigen/Dense>

#include <cmath>

#include "optim/solvers/active_set_duals.h"

namespace shelfplan {
namespace {

// ½xᵀPx + qᵀx = ½‖Mx + b‖² − ½‖b‖², or the reason why P, q have no such form.
struct LeastSquares {
  Eigen::MatrixXd M;
  Eigen::VectorXd b;
  std::string defect;
};

LeastSquares factor(const QuadraticProgram& qp) {
  LeastSquares ls;
  const int n = qp.num_variables();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(qp.P());
  if (eig.info() != Eigen::Success) {
    ls.defect = "eigen decomposition of P failed";
    return ls;
  }
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double scale = n > 0 ? std::max(1.0, lambda.cwiseAbs().maxCoeff()) : 1.0;
  const double tol = 1e-12 * scale * std::max(1, n);
  if (n > 0 && lambda.minCoeff() < -tol) {
    ls.defect = "P is not positive semidefinite (smallest eigenvalue " +
                std::to_string(lambda.minCoeff()) + ")";
    return ls;
  }
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (lambda(i) > tol) keep.push_back(i);
  const int k = static_cast<int>(keep.size());
  ls.M.resize(k, n);
  ls.b.resize(k);
  Eigen::VectorXd q_in_range = Eigen::VectorXd::Zero(n);
  for (int r = 0; r < k; ++r) {
    const Eigen::VectorXd v = eig.eigenvectors().col(keep[r]);
    const double s = std::sqrt(lambda(keep[r]));
    ls.M.row(r) = s * v.transpose();
    const double vq = v.dot(qp.q());
    ls.b(r) = vq / s;  // Mᵀb = Σ v vᵀq = projection of q on the range of P
    q_in_range += vq * v;
  }
  if ((qp.q() - q_in_range).norm() > 1e-9 * (1 + qp.q().norm()))
    ls.defect =
        "q is not in the range of P: the objective is not a least-squares ½‖Mx + b‖² (an LP "
        "part)";
  return ls;
}

// r(z) = J z + r0 with a constant Jacobian.
class LinearResidual : public ceres::CostFunction {
 public:
  LinearResidual(Eigen::MatrixXd J, Eigen::VectorXd r0) : J_(std::move(J)), r0_(std::move(r0)) {
    set_num_residuals(static_cast<int>(J_.rows()));
    mutable_parameter_block_sizes()->push_back(static_cast<int32_t>(J_.cols()));
  }
  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> z(params[0], J_.cols());
    Eigen::Map<Eigen::VectorXd>(residuals, J_.rows()) = J_ * z + r0_;
    if (jacobians && jacobians[0])
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], J_.rows(), J_.cols()) = J_;
    return true;
  }

 private:
  Eigen::MatrixXd J_;
  Eigen::VectorXd r0_;
};

class CeresSolver : public Solver {
 public:
  std::string name() const override { return "ceres"; }
  std::string version() const override { return CERES_VERSION_STRING; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.equality_constraints = c.bounds = true;
    c.equalities_with_bounds = false;
    c.warm_start = true;
    c.detects_infeasibility = false;  // only inconsistent equalities are detected
    return c;
  }

  std::string unsupported_reason(const QuadraticProgram& qp) const override {
    if (qp.has_equalities() && qp.has_bounds())
      return "ceres: equalities are eliminated by a null-space parameterisation, which turns "
             "variable bounds into general inequalities that Ceres cannot take";
    if (std::string base = Solver::unsupported_reason(qp); !base.empty()) return base;
    if (std::string d = factor(qp).defect; !d.empty()) return "ceres: " + d;
    return "";
  }

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions& options) const override {
    SolverResult result;
    const int n = qp.num_variables();
    const LeastSquares ls = factor(qp);
    // Equalities: x = x0 + N z.
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
    std::vector<int> eq;
    for (int i = 0; i < qp.num_constraints(); ++i)
      if (qp.l()(i) == qp.u()(i)) eq.push_back(i);
    if (!eq.empty()) {
      Eigen::MatrixXd Ae(static_cast<Eigen::Index>(eq.size()), n);
      Eigen::VectorXd be(static_cast<Eigen::Index>(eq.size()));
      for (size_t k = 0; k < eq.size(); ++k) {
        Ae.row(static_cast<Eigen::Index>(k)) = qp.A().row(eq[k]);
        be(static_cast<Eigen::Index>(k)) = qp.u()(eq[k]);
      }
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Ae);
      x0 = cod.solve(be);
      const double inconsistency = (Ae * x0 - be).lpNorm<Eigen::Infinity>();
      if (inconsistency > 1e-9 * (1 + be.lpNorm<Eigen::Infinity>())) {
        result.status = SolverStatus::kInfeasible;
        result.message =
            "ceres: the equality constraints are inconsistent (least-squares "
            "residual " +
            std::to_string(inconsistency) + ")";
        return result;
      }
      // Orthonormal null-space basis: the trailing columns of the full Q of Aeᵀ's QR.
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ae.transpose());
      const Eigen::Index rank = qr.rank();
      const Eigen::MatrixXd Q = qr.householderQ();
      N = Q.rightCols(n - rank);
    }
    const int dim = static_cast<int>(N.cols());
    Eigen::VectorXd z = Eigen::VectorXd::Zero(dim);
    if (options.warm_start_x && options.warm_start_x->size() == n)
      z = N.transpose() * (*options.warm_start_x - x0);
    if (eq.empty())
      for (int j = 0; j < n; ++j) z(j) = std::clamp(z(j), qp.lb()(j), qp.ub()(j));

    if (dim == 0 || ls.M.rows() == 0) {
      // Nothing to minimise: the point is determined by the constraints (or any is optimal).
      result.status = SolverStatus::kSolved;
      result.message = "ceres: solution fixed by the constraints (no Ceres iterations)";
    } else {
      ceres::Problem::Options popt;
      ceres::Problem problem(popt);
      problem.AddResidualBlock(new LinearResidual(ls.M * N, ls.M * x0 + ls.b), nullptr, z.data());
      if (eq.empty())
        for (int j = 0; j < n; ++j) {
          if (std::isfinite(qp.lb()(j))) problem.SetParameterLowerBound(z.data(), j, qp.lb()(j));
          if (std::isfinite(qp.ub()(j))) problem.SetParameterUpperBound(z.data(), j, qp.ub()(j));
        }
      ceres::Solver::Options o;
      o.linear_solver_type = ceres::DENSE_QR;
      // Dogleg with a large initial region takes the exact Gauss–Newton step of the linear
      // residual at once; Levenberg–Marquardt's damping stalls against active bounds.
      o.trust_region_strategy_type = ceres::DOGLEG;
      o.initial_trust_region_radius = 1e8;
      o.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
      o.minimizer_progress_to_stdout = options.verbose;
      o.max_num_iterations = options.max_iterations;
      if (std::isfinite(options.time_limit_s)) o.max_solver_time_in_seconds = options.time_limit_s;
      // Ceres' relative cost-change test stops bounded problems early (their projected steps
      // shrink slowly), so convergence is decided by the projected gradient alone.
      o.function_tolerance = 1e-20;
      o.parameter_tolerance = 1e-20;
      o.gradient_tolerance = 1e-3 * options.tolerance;
      o.num_threads = 1;
      ceres::Solver::Summary summary;
      ceres::Solve(o, &problem, &summary);
      result.iterations = static_cast<int>(summary.iterations.size());
      switch (summary.termination_type) {
        case ceres::CONVERGENCE:
        case ceres::USER_SUCCESS:
          result.status = SolverStatus::kSolved;
          break;
        case ceres::NO_CONVERGENCE:
          result.status = summary.message.find("time") != std::string::npos
                              ? SolverStatus::kTimeLimit
                              : SolverStatus::kIterationLimit;
          break;
        default:
          result.status = SolverStatus::kNumericalError;
          break;
      }
      result.message = "ceres: " + summary.message;
    }
    result.x = x0 + N * z;
    const DualEstimate duals =
        best_dual_estimate(qp, result.x, std::max(1e-7, 10 * options.tolerance));
    result.y = duals.y;
    result.z = duals.z;
    result.has_duals = true;
    result.message += "; duals estimated by shelfplan from the active set";
    return result;
  }
};

}  // namespace

const Solver& ceres_solver() {
  static const CeresSolver solver;
  return solver;
}

}  // namespace shelfplan
