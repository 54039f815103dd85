#pragma once
// `shelfplan eval`'s work: every (task, method) run as its own `shelfplan solve` worker process
// (its JSON is the record, so a run that crashes is contained and a rerun resumes: records
// already on disk are kept), and the aggregation into the reference's planning table.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>
#include "engine/cli/solve_options.h"

namespace shelfplan::cli {

struct EvalRun {
  std::string task_path, task_name, method;
  std::vector<std::string> tags;
  std::string record_path;  // the worker's --json
  std::string log_path;     // its stdout + stderr
};

struct WorkerOptions {
  std::string executable;  // this shelfplan binary
  SolveRunOptions run;     // passed on to every worker
  std::string solver;      // --solver
  // --seed: every worker runs with this seed instead of its task file's (nullopt: the task's).
  std::optional<uint64_t> seed;
  int jobs = 2;
  bool quiet = false;
};

// Runs the runs whose record is missing, `jobs` at a time, with a progress bar on stderr.
// Returns how many workers failed to produce a record (exit 2 or 3, crash).
int run_workers(const std::vector<EvalRun>& runs, const WorkerOptions& options);

// Per method, over the runs that have a record: tasks, successes, success_rate,
// plan_time_mean_s, plan_time_sd_s, plan_length_mean, plan_length_sd, by_scenario {tag: {tasks,
// successes, success_rate}}; missing_records counts runs without one (not run, worker failed).
nlohmann::json aggregate(const std::vector<EvalRun>& runs, const std::vector<std::string>& methods);

std::string markdown_tables(const nlohmann::json& summary, const std::vector<std::string>& methods);

// Bar charts (gnuplot, PNG) of success per method and per scenario into `directory`;
// returns "" or why it failed.
std::string write_eval_plots(const nlohmann::json& summary, const std::vector<std::string>& methods,
                             const std::string& directory);

}  // namespace shelfplan::cli
