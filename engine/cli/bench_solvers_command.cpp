// `shelfplan bench-solvers PATH...`: accuracy and timing of every backend on a set of QP files
// (the logic is optim/solver_benchmark.h; this command parses and prints).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "geometry/input_error.h"
#include "optim/solver_benchmark.h"
#include "optim/solver_registry.h"

namespace shelfplan::cli {
namespace {

class BenchSolversCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("paths", paths_, "QP files or directories (.qps/.QPS/.yaml)")->required();
    app.add_option("--solvers", solvers_, "Comma-separated solver names (default: all)")
        ->delimiter(',');
    app.add_option("--tolerance", options_.tolerance,
                   "Success criterion on primal/dual residual and duality gap")
        ->capture_default_str();
    app.add_option("--solver-tolerance", options_.solver_tolerance,
                   "Tolerance handed to the backends (default: tolerance / 10)");
    app.add_option("--time-limit", options_.time_limit_s, "Time limit per problem and solver (s)")
        ->capture_default_str();
    app.add_option("--repeat", options_.repeat, "Solves per pair (median time)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--no-isolate", no_isolate_,
                 "Run solves in this process (no child processes; the time limit is then only "
                 "the backends' own)");
    add_output_file(app, "--markdown", markdown_path_, "Write the tables as Markdown to FILE");
  }

  int run(const CommonOptions& common) override {
    // NaN fails every comparison, so each test is written to reject it.
    if (!(std::isfinite(options_.tolerance) && options_.tolerance > 0))
      throw InputError("", 0, 0, "--tolerance", "must be a finite number > 0");
    if (!(options_.solver_tolerance == 0 ||
          (std::isfinite(options_.solver_tolerance) && options_.solver_tolerance > 0)))
      throw InputError("", 0, 0, "--solver-tolerance", "must be a finite number > 0");
    if (!(std::isfinite(options_.time_limit_s) && options_.time_limit_s > 0))
      throw InputError("", 0, 0, "--time-limit", "must be a finite number of seconds > 0");
    if (!common.solver.empty() && solvers_.empty()) solvers_ = {common.solver};
    options_.solvers = solvers_;
    options_.isolate = !no_isolate_;
    for (const std::string& name : solvers_) {
      if (find_solver(name)) continue;
      std::string list;
      for (const Solver* s : all_solvers()) list += (list.empty() ? "" : ", ") + s->name();
      throw InputError("", 0, 0, "--solvers",
                       "unknown solver '" + name + "' (known: " + list + ")");
    }
    const Progress progress(common.quiet);
    progress.line("reading " + std::to_string(paths_.size()) + " path(s)");
    const std::vector<BenchmarkProblem> problems = collect_benchmark_problems(paths_);
    BenchmarkReport report;
    try {
      report = run_benchmark(problems, options_, [&](size_t k, size_t n, const std::string& t) {
        progress.step(k, n, t);
      });
    } catch (const std::invalid_argument& e) {
      throw InputError("", 0, 0, "--solvers", e.what());
    }
    progress.done();
    std::fputs(report_to_text(report).c_str(), stdout);
    if (!common.json_path.empty()) write_json_file(common.json_path, report_to_json(report));
    if (!markdown_path_.empty()) write_text_file(markdown_path_, report_to_markdown(report));
    return kExitOk;
  }

 private:
  std::vector<std::string> paths_, solvers_;
  BenchmarkOptions options_;
  bool no_isolate_ = false;
  std::string markdown_path_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(BenchSolversCommand, "bench-solvers",
                           "Benchmark the solver backends on QP files (accuracy and time)")

}  // namespace shelfplan::cli
