// `shelfplan solve TASK.yaml`: the main job. Perceive, plan, execute the first action in the
// Bullet simulator, perceive again, replan, until the goal is reached (engine/planner).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/cli/solve_report.h"
#include "engine/planner/method.h"
#include "engine/planner/replanning_loop.h"
#include "engine/planner/skill_action_generator.h"
#include "engine/task_problem.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

class SolveCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("task", path_, "Task problem file (problems/tasks/*.yaml)")->required();
    app.add_option("--method", method_,
                   "Planning method: " + join(method_names()) +
                       " (default: ours, or no-pc when no precondition model can be loaded)")
        ->check(CLI::IsMember(method_names()));
    app.add_option("--model", model_,
                   "Learned precondition model file (methods ours, only-pick-place, no-replan, "
                   "dyn); default: the shipped model");
    app.add_option("--png", png_, "Directory for PNG panels of the plan (start, actions, end)");
    app.add_option("--max-actions", max_actions_, "Executed actions before giving up")
        ->check(CLI::Range(1, 100));
    app.add_option("--time-limit", time_limit_, "Wall-clock limit of the whole loop (s)")
        ->check(CLI::Range(1.0, 1e6));
    app.add_option("--budget", budget_, "Planning budget per call (s; default: the task's)")
        ->check(CLI::Range(0.01, 1e4));
    app.add_flag("--cap-tolerance", cap_tolerance_,
                 "Use at most the reference's goal tolerance, 1.5 cm / 10 deg (eval sets it: a "
                 "task may tighten it, not loosen it)");
  }

  int run(const CommonOptions& common) override {
    if (!png_.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(png_, ec);
      if (ec) throw InputError(png_, 0, 0, "--png", "cannot create directory: " + ec.message());
    }
    Progress progress(common.quiet);
    TaskProblem task = load_task_problem(path_);
    if (budget_ > 0) task.planner.budget_s = budget_;
    if (cap_tolerance_) {
      PlannerSettings& p = task.planner;
      p.goal_position_tolerance = std::min(p.goal_position_tolerance, 0.015);
      p.goal_rotation_tolerance = std::min(p.goal_rotation_tolerance, 10 * M_PI / 180);
    }
    SolveOptions options;
    options.method = method_;
    options.model_path = model_;
    options.max_actions = max_actions_ > 0 ? max_actions_ : task.planner.max_replans;
    options.time_limit_s = time_limit_;
    options.seed = common.seed_given ? common.seed : task.seed;
    options.record_logs = !png_.empty();
    // HFVC synthesis backend: --solver, else the task's `solver`.
    options.skill.hfvc.solver = common.solver.empty() ? task.solver : common.solver;
    const std::unique_ptr<ActionGenerator> generator = make_skill_action_generator(task);
    auto report = [&](const std::string& s) { progress.line(s); };
    if (method_.empty()) {
      // Without a trained model `ours` cannot run: say so and fall back to No-PC.
      options.method = "ours";
      SolveOptions probe = options;
      probe.max_actions = 0;
      const SolveResult p = solve_task(task, *generator, probe);
      options.method = p.status == SolveStatus::kSetupError ? "no-pc" : "ours";
      if (p.status == SolveStatus::kSetupError)
        progress.line("note: method ours unavailable (" + p.message + "); using no-pc");
    }
    method_ = options.method;
    print_task_header(task, method_);
    const SolveResult r = solve_task(task, *generator, options, report);
    if (r.status == SolveStatus::kSetupError)
      throw InputError(model_.empty() ? path_ : model_, 0, 0,
                       model_.empty() ? "--method" : "--model", r.message);
    print_solve_summary(task, r);
    if (!png_.empty()) {
      const std::string why = write_plan_pngs(task, r, png_);
      if (!why.empty()) throw InputError(png_, 0, 0, "--png", why);
      std::printf("png       %s/plan.png\n", png_.c_str());
    }
    if (!common.json_path.empty()) write_json_file(common.json_path, solve_json(task, method_, r));
    return r.success ? kExitOk : kExitTaskFailed;
  }

 private:
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  std::string path_, method_, model_, png_;
  int max_actions_ = 0;
  double time_limit_ = 900, budget_ = 0;
  bool cap_tolerance_ = false;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(SolveCommand, "solve", "Plan and execute a task problem")

}  // namespace shelfplan::cli
