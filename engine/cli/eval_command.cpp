// `shelfplan eval DIR`: every task x method in worker processes, the reference's planning table
// and the per-scenario success breakdown (docs/planning.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/cli/command.h"
#include "engine/cli/eval_runner.h"
#include "engine/cli/output.h"
#include "engine/cli/solve_options.h"
#include "engine/planner/method.h"
#include "engine/task_problem.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

namespace fs = std::filesystem;

class EvalCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("dir", dir_, "Directory of task files (*.yaml), e.g. from `shelfplan suite`")
        ->required();
    app.add_option("--methods", methods_, "Comma-separated methods (default: all)");
    app.add_option("--jobs", worker_.jobs, "Worker processes at a time")->check(CLI::Range(1, 64));
    add_output_directory(app, "--runs", runs_dir_,
                         "Directory of per-run records (resumed: existing records are kept); "
                         "default DIR/../eval-runs-<name of DIR>");
    add_output_file(app, "--markdown", markdown_, "Write the tables as Markdown");
    add_output_directory(app, "--png", png_, "Directory for plots (gnuplot)");
    app.add_option("--shard", shard_,
                   "Run only slice I of K (0 <= I < K) of the task x method runs");
    add_model_options(app, &worker_.run);
    add_run_limit_options(app, &worker_.run);
    app.add_flag("--no-run", no_run_, "Only aggregate the records on disk (e.g. merged shards)");
  }

  int run(const CommonOptions& common) override {
    if (runs_dir_.empty())
      runs_dir_ = (fs::path(dir_).lexically_normal().parent_path() /
                   ("eval-runs-" + fs::path(dir_).lexically_normal().filename().string()))
                      .string();
    check_output_directory(runs_dir_, "--runs");  // the default is known only now
    const std::vector<std::string> methods = parse_methods(methods_, method_names());
    int shard_i = 0, shard_k = 1;
    if (!shard_.empty() && (std::sscanf(shard_.c_str(), "%d/%d", &shard_i, &shard_k) != 2 ||
                            shard_k < 1 || shard_i < 0 || shard_i >= shard_k))
      throw InputError("--shard", 0, 0, "--shard",
                       "expected I/K with 0 <= I < K, got '" + shard_ + "'");
    const std::vector<std::string> files = task_files(dir_);
    std::vector<EvalRun> all;
    std::vector<std::string> looser;
    for (const std::string& f : files) {
      const TaskProblem t = load_task_problem(f);  // bad task: exit 2 before anything runs
      if (t.planner.goal_position_tolerance > 0.015 + 1e-12 ||
          t.planner.goal_rotation_tolerance > 10 * M_PI / 180 + 1e-12)
        looser.push_back(f);
      const std::string stem = fs::path(f).stem().string();
      for (const std::string& m : methods) {
        const std::string base = runs_dir_ + "/" + stem + "__" + m;
        all.push_back({f, stem, m, t.tags, base + ".json", base + ".log"});
      }
    }
    ensure_output_directory(runs_dir_, "--runs");  // every task file has been read
    for (const std::string& f : looser)
      std::fprintf(stderr,
                   "note: %s has a looser goal tolerance than 1.5 cm / 10 deg; eval uses 1.5 cm / "
                   "10 deg\n",
                   f.c_str());
    std::vector<EvalRun> mine;
    for (size_t i = 0; i < all.size(); ++i)
      if (static_cast<int>(i % static_cast<size_t>(shard_k)) == shard_i) mine.push_back(all[i]);
    int failed = 0;
    if (!no_run_) {
      WorkerOptions w = worker_;
      w.executable = fs::read_symlink("/proc/self/exe").string();
      w.solver = common.solver;
      if (common.seed_given) w.seed = common.seed;
      w.quiet = common.quiet;
      failed = run_workers(mine, w);
    }
    // The table covers every record on disk for this suite (all shards that have run).
    const std::vector<EvalRun>& table_runs = shard_k > 1 && !no_run_ ? mine : all;
    const nlohmann::json summary = aggregate(table_runs, methods);
    const std::string md = markdown_tables(summary, methods);
    std::printf("%s", md.c_str());
    if (failed)
      std::printf("\n%d worker(s) failed to write a record (logs in %s)\n", failed,
                  runs_dir_.c_str());
    if (!markdown_.empty()) write_text_file(markdown_, md);
    if (!png_.empty()) {
      ensure_output_directory(png_, "--png");
      const std::string why = write_eval_plots(summary, methods, png_);
      if (!why.empty()) std::fprintf(stderr, "plots: %s\n", why.c_str());
    }
    if (!common.json_path.empty()) {
      nlohmann::json loose = looser;
      write_json_file(common.json_path, {{"suite", dir_},
                                         {"runs", runs_dir_},
                                         {"shard", shard_.empty() ? "0/1" : shard_},
                                         {"task_files", files.size()},
                                         {"looser_tolerance_tasks", loose},
                                         {"worker_failures", failed},
                                         {"methods", summary}});
    }
    return failed ? kExitTaskFailed : kExitOk;
  }

 private:
  std::string dir_, methods_, runs_dir_, markdown_, png_, shard_;
  WorkerOptions worker_;
  bool no_run_ = false;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(EvalCommand, "eval", "Evaluate planning methods over a task suite")

}  // namespace shelfplan::cli
