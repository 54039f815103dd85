// `shelfplan qp FILE`: solve one QP file (.qps or .yaml) with one backend and report status,
// objective, residuals, time and iterations.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "geometry/input_error.h"
#include "optim/qp_file.h"
#include "optim/solver_json.h"
#include "optim/solver_registry.h"

namespace shelfplan::cli {
namespace {

class QpCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("file", path_, "QP file (.qps/.QPS or .yaml)")->required();
    app.add_option("--tolerance", options_.tolerance,
                   "Tolerance handed to the backend; a 'solved' answer whose residuals miss it is "
                   "reported 'inaccurate' (exit 1)")
        ->capture_default_str();
    app.add_option("--time-limit", options_.time_limit_s, "Time limit in seconds");
    app.add_option("--max-iterations", options_.max_iterations, "Iteration limit")
        ->capture_default_str();
    app.add_flag("--verbose", options_.verbose, "Let the backend print its log");
    app.add_option("--backend-option", backend_options_,
                   "Backend-specific KEY=VALUE setting (repeatable), e.g. max_iter=50 for ipopt");
  }

  int run(const CommonOptions& common) override {
    for (const std::string& kv : backend_options_) {
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("", 0, 0, "--backend-option", "expected KEY=VALUE, got '" + kv + "'");
      options_.backend[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    validate_options();
    const QpFile file = read_qp_file(path_);
    const Solver* solver = nullptr;
    try {
      solver = &resolve_solver(common.solver, file.qp);
    } catch (const std::invalid_argument& e) {
      throw InputError("", 0, 0, "--solver", e.what());
    }
    Progress(common.quiet)
        .line("solving " + path_ + " (" + std::to_string(file.qp.num_variables()) + " variables, " +
              std::to_string(file.qp.num_constraints()) + " rows, " +
              std::to_string(file.qp.cones().size()) + " cones) with " + solver->name());
    const SolverResult r = solver->solve(file.qp, options_);
    std::printf("problem          %s\n", file.qp.name().c_str());
    std::printf("solver           %s %s\n", solver->name().c_str(), solver->version().c_str());
    std::printf("status           %s\n", to_string(r.status));
    std::printf("message          %s\n", r.message.c_str());
    std::printf("objective        %.12g\n", r.objective);
    if (file.reference_objective)
      std::printf("reference        %.12g\n", *file.reference_objective);
    std::printf("primal residual  %.3e\n", r.residuals.primal);
    std::printf("dual residual    %.3e\n", r.residuals.dual);
    std::printf("duality gap      %.3e\n", r.residuals.gap);
    std::printf("iterations       %d\n", r.iterations);
    std::printf("solve time       %.6f s\n", r.solve_time_s);
    if (!common.json_path.empty()) {
      nlohmann::json j = result_to_json(r);
      j["problem"] = file.qp.name();
      j["file"] = path_;
      if (file.reference_objective) j["reference_objective"] = *file.reference_objective;
      write_json_file(common.json_path, j);
    }
    return r.ok() ? kExitOk : kExitTaskFailed;
  }

 private:
  // The solver layer refuses bad options too (as a status); here they are bad input, exit 2.
  void validate_options() const {
    if (!(std::isfinite(options_.tolerance) && options_.tolerance > 0))
      throw InputError("", 0, 0, "--tolerance", "must be a finite number > 0");
    if (!(options_.time_limit_s > 0))
      throw InputError("", 0, 0, "--time-limit", "must be a number of seconds > 0");
    if (options_.max_iterations < 1) throw InputError("", 0, 0, "--max-iterations", "must be >= 1");
    if (std::string bad = invalid_options_reason(options_); !bad.empty())
      throw InputError("", 0, 0, "", bad);
  }

  std::string path_;
  SolverOptions options_;
  std::vector<std::string> backend_options_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(QpCommand, "qp",
                           "Solve one QP file (.qps or .yaml) and report residuals")

}  // namespace shelfplan::cli
