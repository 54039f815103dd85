#pragma once
// The closed loop of `shelfplan solve`: perceive (three virtual cameras + perception), plan,
// execute the plan's first action in the Bullet simulator, perceive again, replan, until the
// perceived object passes the goal test or a limit on actions or time is hit. Success is judged
// on the simulator's ground-truth pose with the same symmetry-aware goal test.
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
  std::string model_path;     // learned scorer / dyn transition model
  int max_actions = 10;       // executed actions before giving up
  double time_limit_s = 900;  // wall clock for the whole loop (checked between actions)
  double softmax_temperature = 0.1;
  uint64_t seed = 0;
  bool record_logs = false;  // keep each execution's log (for --png)
  SkillOptions skill;        // execution (HFVC solver, gains, ...)
};

struct ActionRecord {
  int round = 0;
  Action action;
  double p = 1;  // predicted
  Pose predicted = Pose::Identity();
  Pose before = Pose::Identity();  // ground truth before and after
  Outcome outcome;
  ExecutionLog log;  // only with record_logs
};

struct PlanRecord {
  int round = 0;
  PlanStatus status = PlanStatus::kNoPlan;
  std::string message;
  int expansions = 0;
  long generated = 0, kept = 0;
  int length = 0;
  double best_p = 0, first_p = 0, time_s = 0;
  double perception_position_error_mm = 0, perception_rotation_error_deg = 0;
};

enum class SolveStatus { kSolved, kNotSolved, kSetupError };
const char* to_string(SolveStatus s);  // "solved", "not_solved", "setup_error"

struct SolveResult {
  SolveStatus status = SolveStatus::kNotSolved;
  std::string message;  // why the loop stopped
  bool success = false;
  double plan_time_s = 0;   // all planning calls
  double total_time_s = 0;  // wall clock of the whole loop
  int plan_length = 0;      // actions executed
  PoseError final_error;    // ground truth vs goal, symmetry-aware
  Pose final_pose = Pose::Identity();
  std::vector<PlanRecord> plans;
  std::vector<ActionRecord> actions;
};

using SolveProgress = std::function<void(const std::string&)>;

// Never throws for planner, skill or perception failures (they end the loop with a message);
// a setup problem (unknown method, scorer that cannot be built) is status kSetupError.
SolveResult solve_task(const TaskProblem& task, const ActionGenerator& generator,
                       const SolveOptions& options, const SolveProgress& progress = {});

// Execute one action in `world` from its current state.
Outcome execute_action(World& world, const Action& action, const SkillOptions& options,
                       ExecutionLog* log = nullptr);

}  // namespace shelfplan
