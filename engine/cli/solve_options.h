#pragma once
// The options of one `shelfplan solve` run that `eval` passes on to each of its solve workers
// (and `bench-planner` partly): defined once here so the commands cannot drift apart.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/planner/method.h"
#include "engine/planner/planner.h"
#include "engine/planner/replanning_loop.h"
#include "engine/planner/scorer.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {

struct SolveRunOptions {
  std::string model;      // --model: learned precondition model ("" = the shipped one)
  std::string dyn_model;  // --dyn-model: method dyn's model ("" = models/hfvc_dyn.spm)
  double budget_s = 0;    // --budget: planning budget per call (0 = the task's)
  int max_actions = 0;    // --max-actions (0 = the task's max_replans)
  double time_limit_s = 900;
  int max_unexecuted = 10;  // --max-unexecuted (SolveOptions::max_unexecuted)
  // --repeat-failures: no FailedAttempts memory (the reference's loop)
  bool repeat_failures = false;
  // --forget-visited: no RTA* cost-to-go memory across the loop's planning calls
  bool forget_visited = false;
  // --remember-expanded: the memory also stores every expanded node's value (LSS-LRTA*)
  bool remember_expanded = SolveOptions{}.remember_expanded_states;
  FailureCost failure_cost = FailureCost::kReference;                 // --failure-cost
  double min_probability = PlannerOptions{}.min_probability;          // --min-probability
  double stable_pose_penalty = PlannerOptions{}.stable_pose_penalty;  // --stable-pose-penalty
  ProbabilityCalibration calibration;                                 // --p-calibration
  double failure_penalty = PlannerOptions{}.failure_penalty;          // --failure-penalty
  bool commit_when_depth_limited =
      PlannerOptions{}.commit_when_depth_limited;  // --stop-depth-limited sets false
  bool keep_unlikely_when_nothing_else =
      PlannerOptions{}.keep_unlikely_when_nothing_else;  // --stop-below-floor sets false
  bool goal_successors_first =
      PlannerOptions{}.goal_successors_first;  // --score-every-survivor sets false
};

inline void add_model_options(CLI::App& app, SolveRunOptions* o) {
  app.add_option("--model", o->model,
                 "Learned precondition model file (methods ours, only-pick-place, no-replan); "
                 "default: models/hfvc_precondition.spm");
  app.add_option("--dyn-model", o->dyn_model,
                 "Model of method dyn, trained with `shelfplan train --variant dyn` (its "
                 "preconditions and reached poses); default: models/hfvc_dyn.spm");
}

inline void add_planning_budget_option(CLI::App& app, SolveRunOptions* o) {
  app.add_option("--budget", o->budget_s, "Planning budget per call (s; default: each task's)")
      ->check(CLI::Range(0.01, 1e4));
}

inline std::vector<std::string> failure_cost_names() {
  std::vector<std::string> names;
  for (const FailureCost c : kFailureCosts) names.emplace_back(to_string(c));
  return names;
}

inline void add_failure_cost_option(CLI::App& app, SolveRunOptions* o) {
  app.add_option_function<std::string>(
         "--failure-cost",
         [o](const std::string& name) { parse_failure_cost(name, &o->failure_cost); },
         "What the heuristic charges for an action that may fail: reference ((1-p)*1, "
         "the default), stay-put ((1-p)*(D(parent,goal)+D(parent,child))) or stay-floor "
         "((1-p)*max(X,D(parent,goal)), X = --failure-penalty)")
      ->check(CLI::IsMember(failure_cost_names()));
  app.add_option("--min-probability", o->min_probability,
                 "Actions the scorer gives a lower probability are not planned (default 0.05; 0 "
                 "keeps all, as the reference)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--stable-pose-penalty", o->stable_pose_penalty,
                 "Heuristic cost per 90 deg topple still between a state and the goal's stable "
                 "pose (default 1; 0 = the reference)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--failure-penalty", o->failure_penalty,
                 "With --failure-cost reference: the heuristic's charge X in (1-p)*X for an action "
                 "that fails (default 1, the reference's); with stay-floor the X in max(X, D)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_flag_callback(
      "--stop-below-floor", [o] { o->keep_unlikely_when_nothing_else = false; },
      "When every action at the start is below --min-probability, stop (no_plan); by "
      "default the planner then plans with those actions");
  app.add_flag_callback(
      "--stop-depth-limited", [o] { o->commit_when_depth_limited = false; },
      "When every node within the depth limit is expanded without reaching the goal, stop "
      "(no_plan); by default the first action towards the best node is executed");
  app.add_flag_callback(
      "--commit-depth-limited", [o] { o->commit_when_depth_limited = true; },
      "The default since 2026-12-24 (kept for older command lines)");
  app.add_flag_callback(
      "--score-every-survivor", [o] { o->goal_successors_first = false; },
      "est-primitive: simulate every survivor of an expansion; by default those reaching the "
      "goal go first and, when one of them is a successor, the rest are not simulated (the "
      "search ends there either way)");
  app.add_option_function<std::vector<double>>(
         "--p-calibration",
         [o](const std::vector<double>& v) {
           o->calibration = {v[0], v[1]};
         },
         "A,B: the learned model's HFVC probabilities become sigmoid(A*logit(p)+B) (Platt "
         "scaling; fit A and B with `shelfplan calibrate`; default 1,0 = the model's own)")
      ->expected(2)
      ->delimiter(',')
      ->check(CLI::Range(-100.0, 100.0));
}

inline void add_run_limit_options(CLI::App& app, SolveRunOptions* o) {
  add_planning_budget_option(app, o);
  app.add_option("--max-actions", o->max_actions,
                 "Executed actions per run before giving up (default: each task's)")
      ->check(CLI::Range(1, 100));
  app.add_option("--time-limit", o->time_limit_s, "Wall-clock limit of one run (s)")
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--max-unexecuted", o->max_unexecuted,
                 "Attempts the skills may refuse before the arm moves (no approach, HFVC "
                 "synthesis failing at the start) per run; they do not count as executed "
                 "actions. 0 counts them as actions (default: 10)")
      ->check(CLI::Range(0, 1000));
  app.add_flag("--repeat-failures", o->repeat_failures,
               "Let the planner choose again an action that was just executed from the same "
               "perceived pose without moving the object (off by default)");
  app.add_flag("--forget-visited", o->forget_visited,
               "Plan from every state as if it were new: no Real-time A* memory of the "
               "cost-to-go at states the loop has left (remembered by default)");
  app.add_flag("--remember-expanded", o->remember_expanded,
               "With the Real-time A* memory, also remember the value of every state a search "
               "expanded (LSS-LRTA*), not only of the states the loop left");
  add_failure_cost_option(app, o);
}

// The model files and the heuristic's options into a planning run's SolveOptions: solve and
// bench-planner share these lines so that a new heuristic option cannot reach one and not the
// other.
inline void apply_model_and_heuristic(const SolveRunOptions& o, SolveOptions* s) {
  s->model_path = o.model;
  s->dyn_model_path = o.dyn_model;
  s->failure_cost = o.failure_cost;
  s->min_probability = o.min_probability;
  s->stable_pose_penalty = o.stable_pose_penalty;
  s->calibration = o.calibration;
  s->failure_penalty = o.failure_penalty;
  s->commit_when_depth_limited = o.commit_when_depth_limited;
  s->keep_unlikely_when_nothing_else = o.keep_unlikely_when_nothing_else;
  s->goal_successors_first = o.goal_successors_first;
}

// The same options as `shelfplan solve` arguments (eval's workers).
inline std::vector<std::string> solve_arguments(const SolveRunOptions& o) {
  std::vector<std::string> args;
  if (!o.model.empty()) args.insert(args.end(), {"--model", o.model});
  if (!o.dyn_model.empty()) args.insert(args.end(), {"--dyn-model", o.dyn_model});
  if (o.budget_s > 0) args.insert(args.end(), {"--budget", std::to_string(o.budget_s)});
  if (o.max_actions > 0) args.insert(args.end(), {"--max-actions", std::to_string(o.max_actions)});
  args.insert(args.end(), {"--time-limit", std::to_string(o.time_limit_s)});
  args.insert(args.end(), {"--max-unexecuted", std::to_string(o.max_unexecuted)});
  if (o.repeat_failures) args.push_back("--repeat-failures");
  if (o.forget_visited) args.push_back("--forget-visited");
  if (o.remember_expanded) args.push_back("--remember-expanded");
  if (o.failure_cost != FailureCost::kReference)
    args.insert(args.end(), {"--failure-cost", to_string(o.failure_cost)});
  if (o.min_probability != PlannerOptions{}.min_probability)
    args.insert(args.end(), {"--min-probability", std::to_string(o.min_probability)});
  if (o.stable_pose_penalty != PlannerOptions{}.stable_pose_penalty)
    args.insert(args.end(), {"--stable-pose-penalty", std::to_string(o.stable_pose_penalty)});
  if (o.failure_penalty != PlannerOptions{}.failure_penalty)
    args.insert(args.end(), {"--failure-penalty", std::to_string(o.failure_penalty)});
  if (!o.commit_when_depth_limited) args.push_back("--stop-depth-limited");
  if (!o.keep_unlikely_when_nothing_else) args.push_back("--stop-below-floor");
  if (!o.goal_successors_first) args.push_back("--score-every-survivor");
  if (!o.calibration.identity())
    args.insert(args.end(), {"--p-calibration", std::to_string(o.calibration.scale) + "," +
                                                    std::to_string(o.calibration.offset)});
  return args;
}

// The task files (*.yaml) of a directory, sorted; not a directory or none is exit 2.
inline std::vector<std::string> task_files(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(dir, 0, 0, "dir", "not a directory");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir, 0, 0, "dir", "no *.yaml task files");
  return files;
}

// A --methods list ("ours,no-pc"); empty gives `fallback`. An unknown name is exit 2.
inline std::vector<std::string> parse_methods(const std::string& list,
                                              const std::vector<std::string>& fallback) {
  std::vector<std::string> out;
  for (size_t a = 0; a <= list.size();) {
    const size_t b = std::min(list.find(',', a), list.size());
    if (b > a) out.push_back(list.substr(a, b - a));
    a = b + 1;
  }
  if (out.empty()) out = fallback;
  for (const std::string& m : out)
    if (!find_method(m))
      throw InputError("--methods", 0, 0, "--methods", "unknown method '" + m + "'");
  return out;
}

}  // namespace shelfplan::cli
