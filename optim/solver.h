#pragma once
// The solver plug-in interface (Drake's split: a problem never knows its solver).
//
// Sign convention of duals (the one public QP benchmarks use): with the Lagrangian
//   L = ½xᵀPx + qᵀx + yᵀ(Ax) + zᵀx  (+ cone terms)
// y_i > 0 when the upper bound u_i is active, y_i < 0 when l_i is, and likewise z for bounds,
// so at an optimum Px + q + Aᵀy + z = 0.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "optim/quadratic_program.h"

namespace shelfplan {

enum class SolverStatus {
  kSolved,
  // The backend said solved, but shelfplan's own primal, dual or gap residual misses the
  // acceptance tolerance (Solver::solve downgrades it; the residuals are in the message).
  kInaccurate,
  kInfeasible,
  kUnbounded,
  kIterationLimit,
  kTimeLimit,
  kNumericalError,
  kUnsupported,
};
// "solved", "inaccurate", "infeasible", "unbounded", "iteration_limit", "time_limit",
// "numerical_error", "unsupported" — the strings of the JSON outputs.
const char* to_string(SolverStatus status);

struct SolverCapabilities {
  bool linear_constraints = false;  // l ≤ Ax ≤ u with l < u somewhere
  bool equality_constraints = false;
  bool bounds = false;
  bool equalities_with_bounds = true;  // both in one problem (Ceres: one or the other)
  bool cones = false;
  bool exact_arithmetic = false;
  bool warm_start = false;
  bool duals = false;  // returns y and z computed by the backend itself
  // Reports kInfeasible / kUnbounded for such problems (else only "not solved").
  bool detects_infeasibility = false;
  bool detects_unboundedness = false;
  // Accuracy the backend promises at default options on well-posed problems: x, the objective
  // (relative to 1 + |f*|) and the three residuals are within it. The conformance suite holds
  // every backend to its own declaration.
  double accuracy = 1e-6;
};

struct SolverOptions {
  double tolerance = 1e-8;  // feasibility / optimality tolerance handed to the backend
  // What a "solved" answer must meet: shelfplan's primal, dual and gap residuals (absolute,
  // compute_residuals) all ≤ it, else Solver::solve reports kInaccurate. 0 = `tolerance`.
  // Callers that ask a backend for more than they need (bench-solvers asks for a tenth) set it.
  double accept_tolerance = 0;
  double time_limit_s = kInf;  // > 0; +inf = none
  int max_iterations = 10000;  // ≥ 1
  bool verbose = false;
  std::optional<Eigen::VectorXd> warm_start_x;
  std::map<std::string, std::string> backend;  // backend-specific "key=value" settings
};

// Why `options` are not usable ("" when they are): tolerance finite and > 0, accept_tolerance
// 0 or finite and > 0, time limit > 0 (+inf allowed), max_iterations ≥ 1.
std::string invalid_options_reason(const SolverOptions& options);
double acceptance_tolerance(const SolverOptions& options);

// Residuals computed by shelfplan from x, y, z, never taken from the backend.
struct QpResiduals {
  double primal = kInf;  // max(‖Ax−b‖∞ over equalities, violation of inequalities, bounds, cones)
  double dual = kInf;  // ‖Px + q + Aᵀy + z (+ cone terms)‖∞; kInf when the solver gives no duals
  double gap = kInf;  // |xᵀPx + qᵀx + Σ support terms of (l,u,y) and (lb,ub,z)|
};

struct SolverResult {
  std::string solver;
  SolverStatus status = SolverStatus::kNumericalError;
  std::string message;
  Eigen::VectorXd x;
  Eigen::VectorXd y;  // constraint duals (size m) when has_duals
  Eigen::VectorXd z;  // bound duals (size n) when has_duals
  bool has_duals = false;
  // Duals (s_i; w_i) of the cones, size k_i + 1, in the dual cone s_i ≥ ‖w_i‖, with
  // stationarity Px + q + Aᵀy + z − Σ (s_i c_i + G_iᵀ w_i) = 0. Empty when the problem has no
  // cones or the solver gives none.
  std::vector<Eigen::VectorXd> cone_duals;
  double objective = kInf;  // including r
  int iterations = 0;
  double solve_time_s = 0;  // wall time of the backend call
  QpResiduals residuals;
  bool ok() const { return status == SolverStatus::kSolved; }
};

// y, z (and cone_duals when qp has cones) may be null: dual and gap are then kInf. A dual on an
// infinite side (y_i > 0 with u_i = +inf) makes the gap infinite, as in the public benchmarks.
QpResiduals compute_residuals(const QuadraticProgram& qp, const Eigen::VectorXd& x,
                              const Eigen::VectorXd* y, const Eigen::VectorXd* z,
                              const std::vector<Eigen::VectorXd>* cone_duals = nullptr);

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual std::string version() const = 0;
  virtual SolverCapabilities capabilities() const = 0;
  virtual bool available() const { return true; }

  // Why this solver cannot take `qp` ("" when it can), from its capabilities and any
  // backend-specific limits (for example Ceres: least-squares objectives only).
  virtual std::string unsupported_reason(const QuadraticProgram& qp) const;

  // Checks the options and support (returns kUnsupported with the reason, never drops a
  // constraint), times the backend, computes objective and residuals itself, and downgrades a
  // backend's kSolved to kInaccurate when those residuals miss acceptance_tolerance(options):
  // no backend can claim "solved" at a point shelfplan's own check rejects.
  SolverResult solve(const QuadraticProgram& qp, const SolverOptions& options = {}) const;

 protected:
  // Fills status, message, x, duals, iterations. Must not throw for solver failures.
  virtual SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions& options) const = 0;
};

}  // namespace shelfplan
