#pragma once
// The closed loop of `shelfplan solve`: perceive (three virtual cameras + perception), plan,
// execute the plan's first action in the Bullet simulator, perceive again, replan, until the
// perceived object passes the goal test or a limit on actions or time is hit. Success is judged
// on the simulator's ground-truth pose with the same symmetry-aware goal test.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/planner/action_generator.h"
#include "engine/planner/method.h"
#include "engine/planner/planner.h"
#include "engine/task_problem.h"
#include "sim/outcome.h"
#include "sim/skill_options.h"

namespace shelfplan {

struct SolveOptions {
  std::string method = "ours";
  std::string planner = "rta-star";
  std::string model_path;      // learned scorer (empty: the shipped model)
  std::string dyn_model_path;  // method dyn, scorer and transition (empty: models/hfvc_dyn.spm)
  int max_actions = 10;        // executed actions before giving up
  // Attempts the skill refused before the simulator ran a step (no approach, HFVC synthesis
  // failing at the start pose): the arm never moved, so they are not executed actions and do
  // not count against max_actions; this caps them separately (0 = count them as actions, the
  // loop before 2026-12-21).
  int max_unexecuted = 10;
  double time_limit_s = 900;  // wall clock for the whole loop (checked between actions)
  double softmax_temperature = 0.1;
  FailureCost failure_cost = FailureCost::kReference;         // PlannerOptions::failure_cost
  double min_probability = PlannerOptions{}.min_probability;  // PlannerOptions::min_probability
  // PlannerOptions::stable_pose_penalty
  double stable_pose_penalty = PlannerOptions{}.stable_pose_penalty;
  ProbabilityCalibration calibration;  // ScorerConfig::calibration (learned scorer)
  double failure_penalty = PlannerOptions{}.failure_penalty;  // PlannerOptions::failure_penalty
  // PlannerOptions::commit_when_depth_limited
  bool commit_when_depth_limited = PlannerOptions{}.commit_when_depth_limited;
  // PlannerOptions::keep_unlikely_when_nothing_else
  bool keep_unlikely_when_nothing_else = PlannerOptions{}.keep_unlikely_when_nothing_else;
  bool goal_successors_first = PlannerOptions{}.goal_successors_first;  // PlannerOptions'
  uint64_t seed = 0;
  bool record_logs = false;  // keep each execution's log (for --png)
  // Do not re-plan an action that was just executed from the same (perceived) pose without
  // moving the object (engine/planner/failed_attempts.h); false = the reference's loop.
  bool avoid_failed_attempts = true;
  // RTA*'s learning across the loop (engine/planner/cost_to_go_memory.h): every state the loop
  // plans from keeps the search's second-best f, which later searches use when they reach it
  // again; false = plan from every state as if it were new.
  bool remember_cost_to_go = true;
  // With remember_cost_to_go, also store the value of every node the search expanded
  // (PlanResult::expanded_values, LSS-LRTA*), not only the start's: real-time A* alone learns
  // one state per action, so a goal that no generated action reaches sent `ours` touring the
  // pick-and-place grid's fresh cells near it (docs/planning.md).
  bool remember_expanded_states = false;
  SkillOptions skill;  // execution (HFVC solver, gains, ...)
};

struct ActionRecord {
  int round = 0;
  Action action;
  double p = 1;  // predicted
  Pose predicted = Pose::Identity();
  Pose before = Pose::Identity();  // ground truth before and after
  Outcome outcome;
  ExecutionLog log;  // only with record_logs
  // The skill ran in the simulator: false when it refused before the first step (no approach
  // found, HFVC synthesis failing at the start pose), so nothing moved.
  bool executed() const { return outcome.steps > 0; }
};

struct PlanRecord {
  int round = 0;
  PlanStatus status = PlanStatus::kNoPlan;
  std::string message;
  int expansions = 0;
  long generated = 0, kept = 0;
  long excluded = 0;  // start actions left out as already tried from this pose
  int length = 0;
  double best_p = 0, first_p = 0, time_s = 0;
  double perception_position_error_mm = 0, perception_rotation_error_deg = 0;
  long remembered = 0;  // successors valued by the loop's remembered cost-to-go (RTA*)
  long unscored = 0;    // PlanResult::unscored (a goal successor ended the search first)
};

enum class SolveStatus { kSolved, kNotSolved, kSetupError };
const char* to_string(SolveStatus s);  // "solved", "not_solved", "setup_error"

struct SolveResult {
  SolveStatus status = SolveStatus::kNotSolved;
  std::string message;  // why the loop stopped
  bool success = false;
  double plan_time_s = 0;   // all planning calls
  double total_time_s = 0;  // wall clock of the whole loop
  int plan_length = 0;      // actions executed (the simulator ran; see executed())
  int unexecuted = 0;       // attempts refused before the arm moved (SolveOptions::max_unexecuted)
  PoseError final_error;    // ground truth vs goal, symmetry-aware
  Pose final_pose = Pose::Identity();
  std::vector<PlanRecord> plans;
  std::vector<ActionRecord> actions;
};

using SolveProgress = std::function<void(const std::string&)>;

// The model file `method` loads with these options ("" when it needs none): dyn reads its
// preconditions and reached poses from one dyn-variant model (the reference's Dyn).
std::string method_model_file(const Method& method, const SolveOptions& options);

// What a method plans with, built once per task and used for every planning call (solve_task,
// `shelfplan bench-planner`).
struct MethodSetup {
  const Method* method = nullptr;
  std::unique_ptr<Planner> planner;
  std::unique_ptr<Scorer> scorer;
  std::unique_ptr<TransitionModel> transition;
  PlannerOptions planner_options;  // the task's budget and limits; seed set per call
  std::string error;               // why it could not be built (unknown name, missing model)
  bool ok() const { return error.empty(); }
};
MethodSetup make_method_setup(const TaskProblem& task, const SolveOptions& options);

// The seeds of round `round` of solve_task (perception noise, the planner's softmax pruning).
inline uint64_t perception_seed(uint64_t seed, int round) { return seed + 7919 * round; }
inline uint64_t planning_seed(uint64_t seed, int round) { return seed + 104729 * round; }

// The planning problem at a perceived state: the task's goal in the perceived primitive's axes,
// the method's scorer, transition model and skills.
PlanningProblem planning_problem(const MethodSetup& setup, const TaskProblem& task,
                                 const PlanningState& seen, const ActionGenerator& generator);

// Never throws for planner, skill or perception failures (they end the loop with a message);
// a setup problem (unknown method, scorer that cannot be built) is status kSetupError.
SolveResult solve_task(const TaskProblem& task, const ActionGenerator& generator,
                       const SolveOptions& options, const SolveProgress& progress = {});

// Execute one action in `world` from its current state.
Outcome execute_action(World& world, const Action& action, const SkillOptions& options,
                       ExecutionLog* log = nullptr);

}  // namespace shelfplan
