// `shelfplan solve TASK.yaml`: the main job. Perceive, plan, execute the first action in the
// Bullet simulator, perceive again, replan, until the goal is reached (engine/planner).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/cli/solve_options.h"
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
    add_model_options(app, &run_);
    add_output_directory(app, "--png", png_,
                         "Directory for PNG panels of the plan (start, actions, end)");
    add_run_limit_options(app, &run_);
    app.add_flag("--cap-tolerance", cap_tolerance_,
                 "Use at most the reference's goal tolerance, 1.5 cm / 10 deg (eval sets it: a "
                 "task may tighten it, not loosen it)");
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    TaskProblem task = load_task_problem(path_);
    if (run_.budget_s > 0) task.planner.budget_s = run_.budget_s;
    if (cap_tolerance_) {
      PlannerSettings& p = task.planner;
      p.goal_position_tolerance = std::min(p.goal_position_tolerance, 0.015);
      p.goal_rotation_tolerance = std::min(p.goal_rotation_tolerance, 10 * M_PI / 180);
    }
    SolveOptions options;
    options.method = method_;
    apply_model_and_heuristic(run_, &options);
    options.max_actions = run_.max_actions > 0 ? run_.max_actions : task.planner.max_replans;
    options.time_limit_s = run_.time_limit_s;
    options.max_unexecuted = run_.max_unexecuted;
    options.avoid_failed_attempts = !run_.repeat_failures;
    options.remember_cost_to_go = !run_.forget_visited;
    options.remember_expanded_states = run_.remember_expanded;
    options.seed = common.seed_given ? common.seed : task.seed;
    options.record_logs = !png_.empty();
    // HFVC synthesis backend: --solver, else the task's `solver`.
    options.skill.hfvc.solver = common.solver.empty() ? task.solver : common.solver;
    const std::unique_ptr<ActionGenerator> generator = make_skill_action_generator(task);
    auto report = [&](const std::string& s) { progress.line(s); };
    if (method_.empty()) {
      // Without a trained model `ours` cannot run: say so and fall back to No-PC.
      options.method = "ours";
      if (const MethodSetup probe = make_method_setup(task, options); !probe.ok()) {
        options.method = "no-pc";
        progress.line("note: method ours unavailable (" + probe.error + "); using no-pc");
      }
    }
    method_ = options.method;
    // A method that cannot be built (a missing model) is exit 2 before anything is printed,
    // naming the model file and the option that sets it.
    auto setup_error = [&](const std::string& why) {
      const Method* m = find_method(method_);
      const std::string file = m ? method_model_file(*m, options) : "";
      const char* option = m && m->transition == "dyn" ? "--dyn-model" : "--model";
      return InputError(file.empty() ? path_ : file, 0, 0, file.empty() ? "--method" : option, why);
    };
    if (const MethodSetup s = make_method_setup(task, options); !s.ok()) throw setup_error(s.error);
    print_task_header(task, method_);
    const SolveResult r = solve_task(task, *generator, options, report);
    if (r.status == SolveStatus::kSetupError) throw setup_error(r.message);
    print_solve_summary(task, r);
    if (!png_.empty()) {
      ensure_output_directory(png_, "--png");
      const std::string why = write_plan_pngs(task, r, png_);
      if (!why.empty()) throw InputError(png_, 0, 0, "--png", why);
      std::printf("png       %s/plan.png\n", png_.c_str());
    }
    if (!common.json_path.empty()) {
      nlohmann::json j = solve_json(task, method_, r);
      j["seed"] = options.seed;  // what reproduces the run, with the task file and the build
      j["failure_cost"] = to_string(options.failure_cost);
      j["remember_cost_to_go"] = options.remember_cost_to_go;
      j["remember_expanded_states"] = options.remember_expanded_states;
      j["min_probability"] = options.min_probability;
      j["stable_pose_penalty"] = options.stable_pose_penalty;
      j["commit_when_depth_limited"] = options.commit_when_depth_limited;
      j["keep_unlikely_when_nothing_else"] = options.keep_unlikely_when_nothing_else;
      j["goal_successors_first"] = options.goal_successors_first;
      j["p_calibration"] = {options.calibration.scale, options.calibration.offset};
      j["failure_penalty"] = options.failure_penalty;
      write_json_file(common.json_path, j);
    }
    return r.success ? kExitOk : kExitTaskFailed;
  }

 private:
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  std::string path_, method_, png_;
  SolveRunOptions run_;
  bool cap_tolerance_ = false;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(SolveCommand, "solve", "Plan and execute a task problem")

}  // namespace shelfplan::cli
