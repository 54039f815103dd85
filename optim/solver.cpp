#include "optim/solver.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

namespace shelfplan {
namespace {

// Σ of the support function of the interval [lo, hi] at the dual y: hi·y⁺ + lo·y⁻. A dual that
// pushes against an infinite side has no finite support value.
double support(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& y) {
  double s = 0;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (y(i) > 0) s += std::isfinite(hi(i)) ? hi(i) * y(i) : kInf;
    if (y(i) < 0) s += std::isfinite(lo(i)) ? lo(i) * y(i) : kInf;
  }
  return s;
}

double interval_violation(const Eigen::VectorXd& v, const Eigen::VectorXd& lo,
                          const Eigen::VectorXd& hi) {
  double worst = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) worst = std::max({worst, lo(i) - v(i), v(i) - hi(i)});
  return worst;
}

// A multiplier that pushes against an infinite side (y_i > 0 with u_i = +inf, ...) has no
// meaning; backends leave rounding noise of that kind (−1e-12 on a free variable). It is set to
// zero, so that it shows as what it is, a dual infeasibility in the dual residual, instead of
// making the duality gap infinite. The same rule applies to every backend.
void zero_infinite_sides(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, Eigen::VectorXd& y) {
  if (y.size() != lo.size()) return;
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if ((y(i) > 0 && hi(i) == kInf) || (y(i) < 0 && lo(i) == -kInf)) y(i) = 0;
}

void project_duals(const QuadraticProgram& qp, SolverResult& r) {
  zero_infinite_sides(qp.l(), qp.u(), r.y);
  zero_infinite_sides(qp.lb(), qp.ub(), r.z);
}

// The structural check of every backend's "solved": the point must meet the acceptance
// tolerance by shelfplan's own residuals (qpbenchmark's rule), else it is kInaccurate.
void check_claim(double tolerance, SolverResult& r) {
  const QpResiduals& res = r.residuals;
  const bool finite_point = r.x.size() > 0 && r.x.allFinite() && std::isfinite(r.objective);
  if (finite_point && res.primal <= tolerance && res.dual <= tolerance && res.gap <= tolerance)
    return;
  char buf[256];
  if (!finite_point)
    std::snprintf(buf, sizeof buf, "; shelfplan's check: no finite point or objective");
  else
    std::snprintf(buf, sizeof buf,
                  "; shelfplan's check: primal %.3g, dual %.3g, gap %.3g, tolerance %.3g",
                  res.primal, res.dual, res.gap, tolerance);
  r.status = SolverStatus::kInaccurate;
  r.message += std::string(" (the backend said solved") + buf + ")";
}

}  // namespace

const char* to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::kSolved:
      return "solved";
    case SolverStatus::kInaccurate:
      return "inaccurate";
    case SolverStatus::kInfeasible:
      return "infeasible";
    case SolverStatus::kUnbounded:
      return "unbounded";
    case SolverStatus::kIterationLimit:
      return "iteration_limit";
    case SolverStatus::kTimeLimit:
      return "time_limit";
    case SolverStatus::kNumericalError:
      return "numerical_error";
    case SolverStatus::kUnsupported:
      return "unsupported";
  }
  return "numerical_error";
}

QpResiduals compute_residuals(const QuadraticProgram& qp, const Eigen::VectorXd& x,
                              const Eigen::VectorXd* y, const Eigen::VectorXd* z,
                              const std::vector<Eigen::VectorXd>* cone_duals) {
  QpResiduals res;
  const int n = qp.num_variables();
  if (x.size() != n || !x.allFinite()) return res;
  const Eigen::VectorXd Ax = qp.A() * x;
  double primal =
      std::max(interval_violation(Ax, qp.l(), qp.u()), interval_violation(x, qp.lb(), qp.ub()));
  for (const SecondOrderCone& c : qp.cones())
    primal = std::max(primal, (c.G * x + c.h).norm() - (c.c.dot(x) + c.d));
  res.primal = primal;

  const bool cones_ok = !qp.has_cones() || (cone_duals && cone_duals->size() == qp.cones().size());
  if (!y || !z || y->size() != qp.num_constraints() || z->size() != n || !cones_ok ||
      !y->allFinite() || !z->allFinite())
    return res;
  const Eigen::VectorXd Px = qp.P() * x;
  Eigen::VectorXd stationarity = Px + qp.q() + qp.A().transpose() * *y + *z;
  double gap =
      x.dot(Px) + qp.q().dot(x) + support(qp.l(), qp.u(), *y) + support(qp.lb(), qp.ub(), *z);
  double cone_dual_violation = 0;
  for (size_t k = 0; k < qp.cones().size(); ++k) {
    const SecondOrderCone& c = qp.cones()[k];
    const Eigen::VectorXd& sw = (*cone_duals)[k];
    if (sw.size() != c.G.rows() + 1 || !sw.allFinite()) return res;
    const double s = sw(0);
    const Eigen::VectorXd w = sw.tail(c.G.rows());
    stationarity -= s * c.c + c.G.transpose() * w;
    gap += s * c.d + w.dot(c.h);
    // A dual outside the dual cone is a dual infeasibility, counted with the stationarity.
    cone_dual_violation = std::max(cone_dual_violation, w.norm() - s);
  }
  res.dual = std::max(cone_dual_violation, stationarity.lpNorm<Eigen::Infinity>());
  res.gap = std::abs(gap);
  return res;
}

std::string invalid_options_reason(const SolverOptions& o) {
  if (!(std::isfinite(o.tolerance) && o.tolerance > 0))
    return "tolerance must be a finite number > 0, got " + std::to_string(o.tolerance);
  if (!(o.accept_tolerance == 0 || (std::isfinite(o.accept_tolerance) && o.accept_tolerance > 0)))
    return "accept_tolerance must be 0 (= tolerance) or a finite number > 0, got " +
           std::to_string(o.accept_tolerance);
  if (!(o.time_limit_s > 0))  // NaN fails too
    return "time limit must be > 0 s (or infinite), got " + std::to_string(o.time_limit_s);
  if (o.max_iterations < 1)
    return "max_iterations must be >= 1, got " + std::to_string(o.max_iterations);
  if (o.warm_start_x && !o.warm_start_x->allFinite()) return "warm start x is not finite";
  return "";
}

double acceptance_tolerance(const SolverOptions& o) {
  return o.accept_tolerance > 0 ? o.accept_tolerance : o.tolerance;
}

std::string Solver::unsupported_reason(const QuadraticProgram& qp) const {
  const SolverCapabilities caps = capabilities();
  if (qp.has_cones() && !caps.cones) return name() + " does not take second-order cones";
  if (qp.has_inequalities() && !caps.linear_constraints)
    return name() + " does not take linear inequality constraints";
  if (qp.has_equalities() && !caps.equality_constraints)
    return name() + " does not take linear equality constraints";
  if (qp.has_bounds() && !caps.bounds) return name() + " does not take variable bounds";
  if (qp.has_bounds() && qp.has_equalities() && !caps.equalities_with_bounds)
    return name() + " does not take equality constraints and variable bounds together";
  return "";
}

SolverResult Solver::solve(const QuadraticProgram& qp, const SolverOptions& options) const {
  SolverResult result;
  std::string reason;
  if (std::string bad = invalid_options_reason(options); !bad.empty())
    reason = "invalid solver options: " + bad;
  if (reason.empty() && !available()) reason = name() + " is not available in this build";
  if (reason.empty()) reason = unsupported_reason(qp);
  if (!reason.empty()) {
    result.solver = name();
    result.status = SolverStatus::kUnsupported;
    result.message = reason;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    result = do_solve(qp, options);
  } catch (const std::exception& e) {
    // Backends report failures as statuses; an exception escaping one is still not a crash of
    // the caller, but it is never a success.
    result = SolverResult{};
    result.status = SolverStatus::kNumericalError;
    result.message = std::string("backend threw: ") + e.what();
  }
  result.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.solver = name();
  if (result.has_duals) project_duals(qp, result);
  if (result.x.size() == qp.num_variables() && result.x.allFinite()) {
    result.objective = qp.objective(result.x);
    result.residuals =
        compute_residuals(qp, result.x, result.has_duals ? &result.y : nullptr,
                          result.has_duals ? &result.z : nullptr, &result.cone_duals);
  }
  if (result.status == SolverStatus::kSolved) check_claim(acceptance_tolerance(options), result);
  return result;
}

}  // namespace shelfplan
