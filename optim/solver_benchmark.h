#pragma once
// The accuracy and timing benchmark of the solver layer (`shelfplan bench-solvers`), following
// the conventions of the public QP benchmarks (qpbenchmark on Maros–Meszaros):
//  - a problem counts as solved by a solver when the solver reports `solved` and shelfplan's
//    primal residual, dual residual and duality gap are all ≤ the tolerance;
//  - run times are summarised per solver by the shifted geometric mean
//    exp(mean(log(t + shift))) − shift with shift 10 s, a failure counted as the time limit,
//    and normalised to the best solver (1.0 = best).
// Each (problem, solver) pair runs in a child process by default, so a backend without its own
// time limit (CGAL) or one that ignores it is killed at the limit, and a crash is recorded as
// a failure instead of ending the run.
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optim/solver.h"

namespace shelfplan {

struct BenchmarkProblem {
  std::string name;  // the file's stem
  std::string path;
  std::optional<double> reference_objective;  // from reference.json beside it, or the YAML file
  int num_variables = 0;
  int num_constraints = 0;
};

// Files (.qps, .QPS, .yaml, .yml) and directories (their QP files, not recursive) in the given
// order, directories sorted by name. Reads every file once to validate it: a bad file throws
// InputError (file:line). reference.json beside a file maps NAME → {optimal_objective: v|null}.
std::vector<BenchmarkProblem> collect_benchmark_problems(const std::vector<std::string>& paths);

struct BenchmarkOptions {
  std::vector<std::string> solvers;  // empty = every registered solver
  double tolerance = 1e-6;           // the success criterion on the three residuals
  // What the backends are asked for (SolverOptions::tolerance); 0 = tolerance / 10, since a
  // backend's own stopping test is on scaled or relative quantities.
  double solver_tolerance = 0;
  double time_limit_s = 10;
  int repeat = 1;       // solves per pair; the median time is reported
  bool isolate = true;  // one child process per pair (see above)
  double shift_s = 10;  // of the shifted geometric mean
};

struct BenchmarkRecord {
  std::string problem;
  std::string solver;
  SolverStatus status = SolverStatus::kNumericalError;
  std::string message;
  double objective = kInf;
  std::optional<double> relative_error;  // |f − f*| / (1 + |f*|) where f* is known
  QpResiduals residuals;
  int iterations = 0;
  double median_time_s = 0;
  bool success = false;
};

struct SolverSummary {
  std::string solver;
  int solved = 0;
  int problems = 0;
  double success_rate = 0;  // solved / problems
  double shifted_geomean_s = 0;
  double normalised_time = 0;  // shifted_geomean_s / the best solver's
};

struct BenchmarkReport {
  BenchmarkOptions options;
  std::vector<BenchmarkProblem> problems;
  std::vector<std::string> solvers;
  std::vector<BenchmarkRecord> records;  // problem-major, in solver order
  std::vector<SolverSummary> summaries;
};

using BenchmarkProgress = std::function<void(size_t k, size_t n, const std::string& text)>;

// Throws std::invalid_argument for an unknown solver name.
BenchmarkReport run_benchmark(const std::vector<BenchmarkProblem>& problems,
                              const BenchmarkOptions& options,
                              const BenchmarkProgress& progress = {});

// The shifted geometric mean of `times` (seconds).
double shifted_geometric_mean(const std::vector<double>& times, double shift);
std::vector<SolverSummary> summarise(const std::vector<BenchmarkRecord>& records,
                                     const std::vector<std::string>& solvers, size_t num_problems,
                                     double time_limit_s, double shift_s);

nlohmann::json report_to_json(const BenchmarkReport& report);
std::string report_to_markdown(const BenchmarkReport& report);
std::string report_to_text(const BenchmarkReport& report);  // the stdout table

}  // namespace shelfplan
