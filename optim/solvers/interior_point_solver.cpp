#include "optim/solvers/interior_point_solver.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "optim/solvers/ipm_run.h"

namespace shelfplan {
namespace {

double elapsed_s(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class InteriorPointSolver : public Solver {
 public:
  std::string name() const override { return "shelfplan-ipm"; }
  std::string version() const override { return "1.0 (shelfplan's own implementation)"; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.linear_constraints = c.equality_constraints = c.bounds = true;
    c.duals = true;
    c.detects_infeasibility = c.detects_unboundedness = true;
    c.accuracy = 1e-7;
    return c;
  }

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions& options) const override {
    // The tail of an interior-point run near the limits of double precision is sensitive to
    // the regularisation floor and the complementarity floor (measured on Maros–Meszaros: each
    // setting alone loses a different few problems), so a run that stalls or breaks down is
    // repeated with the next setting, within the same time limit. Infeasibility,
    // unboundedness and the limits are final.
    static const IpmSettings kAttempts[] = {
        {1e-6, 1e-4, 1e-9, 1e-9, 0.01},
        {1e-6, 1e-4, 1e-9, 1e-9, 0.1},
        {1e-6, 1e-4, 1e-10, 1e-10, 0.1},
        {1e-6, 1e-4, 1e-8, 1e-8, 0.1},
    };
    if (IpmSettings probe; !probe.apply(options.backend).empty()) {
      SolverResult r;
      r.status = SolverStatus::kUnsupported;
      r.message = probe.apply(options.backend);
      return r;
    }
    const auto start = std::chrono::steady_clock::now();
    SolverResult best;
    double best_score = kInf;
    int iterations = 0, attempt = 0;
    for (const IpmSettings& base : kAttempts) {
      ++attempt;
      SolverOptions o = options;
      o.time_limit_s = options.time_limit_s - elapsed_s(start);
      o.max_iterations = options.max_iterations - iterations;
      IpmSettings settings = base;
      settings.apply(options.backend);
      SolverResult r = run_interior_point(qp, o, settings);
      iterations += r.iterations;
      r.iterations = iterations;
      if (attempt > 1) r.message += " (attempt " + std::to_string(attempt) + ")";
      if (r.status != SolverStatus::kNumericalError) return r;
      const double score = r.x.size() == qp.num_variables()
                               ? [&] {
                                   const QpResiduals res = compute_residuals(qp, r.x, &r.y, &r.z);
                                   return std::max({res.primal, res.dual, res.gap});
                                 }()
                               : kInf;
      if (score < best_score || best.x.size() == 0) {
        best_score = score;
        best = r;
      }
      if (o.time_limit_s <= 0 || o.max_iterations <= 0) break;
    }
    best.iterations = iterations;
    return best;
  }
};

}  // namespace

const Solver& interior_point_solver() {
  static const InteriorPointSolver solver;
  return solver;
}

}  // namespace shelfplan
