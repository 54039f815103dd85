// `shelfplan bench-planner [DIR] [--methods a,b] [--repeat K]`: times planning calls, the cost
// `solve` pays once per round. For every task file of DIR the start is perceived once (the
// seed of solve's first round), then each method plans from it K times with the seed of solve's
// first planning call, so every repeat makes the same decisions and only the time varies.
// Prints wall and CPU seconds per call (median, p90, mean) per method; --json adds every call
// (status, expansions, the first action) so runs of two builds can be compared decision by
// decision.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/cli/solve_options.h"
#include "engine/planner/method.h"
#include "engine/planner/perceive_state.h"
#include "engine/planner/replanning_loop.h"
#include "engine/planner/skill_action_generator.h"
#include "engine/task_problem.h"
#include "geometry/cpu_clock.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

namespace fs = std::filesystem;

// Nearest-rank quantile (q in [0, 1]) of a non-empty sample.
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

struct Stats {
  std::vector<double> wall, cpu;
};

class BenchPlannerCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("dir", dir_, "Directory of task files (*.yaml); default: problems/tasks");
    app.add_option("--methods", methods_, "Comma-separated methods (default: ours,no-pc)");
    app.add_option("--repeat", repeat_, "Planning calls per task and method")
        ->check(CLI::Range(1, 1000));
    add_model_options(app, &run_);
    add_planning_budget_option(app, &run_);
    add_failure_cost_option(app, &run_);
    add_output_file(app, "--markdown", markdown_, "Write the table as Markdown to FILE");
  }

  int run(const CommonOptions& common) override {
    const std::vector<std::string> methods = parse_methods(methods_, {"ours", "no-pc"});
    const std::vector<std::string> files = task_files(dir_);
    std::vector<TaskProblem> tasks;
    for (const std::string& f : files) tasks.push_back(load_task_problem(f));  // bad: exit 2

    Progress progress(common.quiet);
    std::map<std::string, Stats> stats;
    nlohmann::json calls = nlohmann::json::array();
    const size_t total = tasks.size() * methods.size() * static_cast<size_t>(repeat_);
    size_t done = 0;
    for (size_t t = 0; t < tasks.size(); ++t) {
      TaskProblem& task = tasks[t];
      if (run_.budget_s > 0) task.planner.budget_s = run_.budget_s;
      const uint64_t seed = common.seed_given ? common.seed : task.seed;
      const PerceivedState seen = perceive_state(task, task.start, perception_seed(seed, 0));
      const std::string name = fs::path(files[t]).stem().string();
      if (!seen.ok) {
        progress.line(name + ": perception failed (" + seen.message + "); skipped");
        done += methods.size() * static_cast<size_t>(repeat_);
        continue;
      }
      const std::unique_ptr<ActionGenerator> generator = make_skill_action_generator(task);
      for (const std::string& m : methods) {
        SolveOptions options;
        options.method = m;
        options.seed = seed;
        apply_model_and_heuristic(run_, &options);
        options.skill.hfvc.solver = common.solver.empty() ? task.solver : common.solver;
        const MethodSetup setup = make_method_setup(task, options);
        if (!setup.ok()) {
          const std::string file = method_model_file(*setup.method, options);
          throw InputError(file.empty() ? "--methods" : file, 0, 0,
                           setup.method->transition == "dyn" ? "--dyn-model" : "--model",
                           setup.error);
        }
        const PlanningProblem problem = planning_problem(setup, task, seen.state, *generator);
        PlannerOptions po = setup.planner_options;
        po.seed = planning_seed(seed, 0);
        for (int k = 0; k < repeat_; ++k) {
          const auto t0 = std::chrono::steady_clock::now();
          const double c0 = process_cpu_seconds();
          const PlanResult r = setup.planner->plan(problem, po);
          const double cpu = process_cpu_seconds() - c0;
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          stats[m].wall.push_back(wall);
          stats[m].cpu.push_back(cpu);
          nlohmann::json first = nullptr;
          if (!r.steps.empty())
            first = {{"label", r.steps[0].action.label},
                     {"type", to_string(r.steps[0].action.type)},
                     {"p", r.steps[0].p},
                     {"predicted", pose_to_json(r.steps[0].predicted)}};
          calls.push_back({{"task", name},
                           {"method", m},
                           {"repeat", k},
                           {"wall_s", wall},
                           {"cpu_s", cpu},
                           {"status", to_string(r.status)},
                           {"expansions", r.expansions},
                           {"generated", r.generated},
                           {"kept", r.kept},
                           {"reused", r.reused},
                           {"plan_length", r.steps.size()},
                           {"first_action", first}});
          progress.step(++done, total,
                        name + " " + m + ": " + to_string(r.status) + ", " +
                            std::to_string(r.expansions) + " expansions");
        }
      }
    }
    progress.done();

    char line[256];
    std::string md =
        "| method | calls | wall median (s) | wall p90 (s) | CPU median (s) | CPU p90 (s) | CPU "
        "mean "
        "(s) |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    std::printf("%-16s %6s %12s %10s %11s %9s %9s\n", "method", "calls", "wall median", "wall p90",
                "CPU median", "CPU p90", "CPU mean");
    nlohmann::json by_method = nlohmann::json::object();
    for (const std::string& m : methods) {
      const Stats& s = stats[m];
      if (s.wall.empty()) continue;
      const double wm = median(s.wall), w9 = quantile(s.wall, 0.9), cm = median(s.cpu),
                   c9 = quantile(s.cpu, 0.9), ca = mean(s.cpu);
      std::printf("%-16s %6zu %12.3f %10.3f %11.3f %9.3f %9.3f\n", m.c_str(), s.wall.size(), wm, w9,
                  cm, c9, ca);
      std::snprintf(line, sizeof line, "| %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                    m.c_str(), s.wall.size(), wm, w9, cm, c9, ca);
      md += line;
      by_method[m] = {{"calls", s.wall.size()}, {"wall_median_s", wm},
                      {"wall_p90_s", w9},       {"wall_mean_s", mean(s.wall)},
                      {"cpu_median_s", cm},     {"cpu_p90_s", c9},
                      {"cpu_mean_s", ca}};
    }
    if (!markdown_.empty()) write_text_file(markdown_, md, "--markdown");
    if (!common.json_path.empty())
      write_json_file(common.json_path, {{"dir", dir_},
                                         {"tasks", files.size()},
                                         {"repeat", repeat_},
                                         {"methods", by_method},
                                         {"calls", calls}});
    return kExitOk;
  }

 private:
  std::string dir_ = "problems/tasks", methods_, markdown_;
  SolveRunOptions run_;
  int repeat_ = 3;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(BenchPlannerCommand, "bench-planner",
                           "Time planning calls per method over task files (CPU and wall)")

}  // namespace shelfplan::cli
