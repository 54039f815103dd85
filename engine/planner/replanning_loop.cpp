#include "engine/planner/replanning_loop.h"

#include <chrono>
#include <cstdio>

#include "engine/planner/goal_frame.h"
#include "engine/planner/perceive_state.h"
#include "engine/task_world.h"
#include "optim/precondition/precondition_model.h"
#include "sim/panda.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kNotSolved:
      return "not_solved";
    case SolveStatus::kSetupError:
      return "setup_error";
  }
  return "?";
}

Outcome execute_action(World& world, const Action& action, const SkillOptions& options,
                       ExecutionLog* log) {
  if (action.kind == SkillKind::kHfvc) return execute_hfvc(world, action.hfvc, options, log);
  return execute_pick_place(world, action.pick_place, options, {}, log);
}

std::string method_model_file(const Method& method, const SolveOptions& options) {
  if (method.transition == "dyn")
    return options.dyn_model_path.empty() ? default_dyn_model_path() : options.dyn_model_path;
  if (method.scorer == "learned")
    return options.model_path.empty() ? precondition::default_model_path() : options.model_path;
  return "";
}

MethodSetup make_method_setup(const TaskProblem& task, const SolveOptions& options) {
  MethodSetup s;
  s.method = find_method(options.method);
  s.planner = make_planner(options.planner);
  if (!s.method) {
    s.error = "unknown method '" + options.method + "'";
    return s;
  }
  if (!s.planner) {
    s.error = "unknown planner '" + options.planner + "'";
    return s;
  }
  ScorerConfig sc;
  sc.model_path = method_model_file(*s.method, options);
  sc.calibration = options.calibration;
  sc.object = task.object;
  sc.shelf = task.shelf;
  sc.robot_base = robot_base_pose(task.robot);
  sc.skill = options.skill;
  sc.seed = options.seed;
  // The transition model first: for dyn its message names the dyn model and its option.
  std::string error;
  if ((s.transition = make_transition_model(s.method->transition, {sc.model_path}, &error)))
    s.scorer = make_scorer(s.method->scorer, sc, &error);
  if (!s.transition || !s.scorer) {
    s.error = error.empty() ? "cannot build method " + options.method : error;
    return s;
  }
  s.planner_options.budget_s = task.planner.budget_s;
  s.planner_options.max_expansions = task.planner.max_expansions;
  s.planner_options.max_depth = task.planner.max_depth;
  s.planner_options.softmax_temperature = options.softmax_temperature;
  s.planner_options.failure_cost = options.failure_cost;
  s.planner_options.min_probability = options.min_probability;
  s.planner_options.stable_pose_penalty = options.stable_pose_penalty;
  s.planner_options.failure_penalty = options.failure_penalty;
  s.planner_options.commit_when_depth_limited = options.commit_when_depth_limited;
  s.planner_options.keep_unlikely_when_nothing_else = options.keep_unlikely_when_nothing_else;
  s.planner_options.goal_successors_first = options.goal_successors_first;
  return s;
}

PlanningProblem planning_problem(const MethodSetup& setup, const TaskProblem& task,
                                 const PlanningState& seen, const ActionGenerator& generator) {
  const Pose goal = goal_in_perceived_frame(task.object.primitive, task.goal, seen.primitive);
  return {seen,
          GoalTest{seen.primitive, goal, task.planner.goal_position_tolerance,
                   task.planner.goal_rotation_tolerance},
          &generator,
          setup.scorer.get(),
          setup.transition.get(),
          {setup.method->hfvc, setup.method->pick_place},
          {}};
}

SolveResult solve_task(const TaskProblem& task, const ActionGenerator& generator,
                       const SolveOptions& options, const SolveProgress& progress) {
  const Clock::time_point t0 = Clock::now();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  SolveResult result;
  MethodSetup setup = make_method_setup(task, options);
  if (!setup.ok()) {
    result.status = SolveStatus::kSetupError;
    result.message = setup.error;
    return result;
  }
  const Method* method = setup.method;
  PlannerOptions po = setup.planner_options;
  GoalTest truth_goal{task.object.primitive, task.goal, task.planner.goal_position_tolerance,
                      task.planner.goal_rotation_tolerance};

  World world(task_world_spec(task));
  FailedAttempts tried;
  CostToGoMemory visited(task.object.primitive);
  bool stopped_at_goal = false;  // the loop ended because perception saw the goal reached
  for (int round = 0;; ++round) {
    const Pose true_pose = world.object_pose();
    if (result.plan_length >= options.max_actions) {
      result.message = "action limit of " + std::to_string(options.max_actions) + " reached";
      break;
    }
    if (options.max_unexecuted > 0 && result.unexecuted >= options.max_unexecuted) {
      result.message = "limit of " + std::to_string(options.max_unexecuted) +
                       " actions the skills refused (no approach, synthesis) reached";
      break;
    }
    if (seconds_since(t0) > options.time_limit_s) {
      result.message = fmt("time limit of %.0f s reached", options.time_limit_s);
      break;
    }
    if (!method->replan && round > 0) {
      result.message = "open-loop plan executed (no-replan)";
      break;
    }
    say("round " + std::to_string(round) + ": perceive");
    const PerceivedState seen =
        perceive_state(task, true_pose, perception_seed(options.seed, round));
    if (!seen.ok) {
      result.message = seen.message;
      break;
    }
    say("  perceive  " + seen.message);
    PlanningProblem problem = planning_problem(setup, task, seen.state, generator);
    tried.observe(seen.state.pose);
    if (options.avoid_failed_attempts) problem.tried_at_start = tried.at_current_pose();
    if (options.remember_cost_to_go) problem.visited = &visited;
    if (problem.goal.reached(seen.state.pose)) {
      result.message = "the perceived object passes the goal test";
      stopped_at_goal = true;
      break;
    }
    po.seed = planning_seed(options.seed, round);
    const PlanResult plan = setup.planner->plan(problem, po);
    result.plan_time_s += plan.time_s;
    if (options.remember_cost_to_go && plan.start_value)
      visited.raise(seen.state.pose, *plan.start_value);
    if (options.remember_cost_to_go && options.remember_expanded_states)
      for (const auto& [pose, value] : plan.expanded_values) visited.raise(pose, value);
    PlanRecord pr{round,
                  plan.status,
                  plan.message,
                  plan.expansions,
                  plan.generated,
                  plan.kept,
                  plan.excluded,
                  static_cast<int>(plan.steps.size()),
                  plan.best_p,
                  plan.steps.empty() ? 0.0 : plan.steps[0].p,
                  plan.time_s,
                  seen.errors.position_mm,
                  seen.errors.rotation_deg,
                  plan.remembered,
                  plan.unscored};
    result.plans.push_back(pr);
    say(fmt("  plan      %.2f s, ", plan.time_s) + std::to_string(plan.expansions) +
        " nodes expanded, " + std::to_string(plan.generated) + " parameters, " +
        std::to_string(plan.kept) + " kept" +
        (plan.excluded ? ", " + std::to_string(plan.excluded) + " already tried here" : "") +
        (plan.remembered ? ", " + std::to_string(plan.remembered) + " at states left before" : "") +
        (plan.unscored
             ? ", " + std::to_string(plan.unscored) + " not scored (a goal successor first)"
             : "") +
        ", best p " + fmt("%.2f", plan.best_p) +
        (plan.start_below_floor ? " (all below the floor, kept)" : "") + ": " +
        to_string(plan.status) + " (" + plan.message + ")");
    if (plan.steps.empty()) {
      result.message = std::string("planner: ") + to_string(plan.status) + ": " + plan.message;
      break;
    }
    const size_t n = method->replan ? 1 : plan.steps.size();
    for (size_t k = 0; k < n && result.plan_length < options.max_actions; ++k) {
      const PlannedStep& step = plan.steps[k];
      // Open-loop steps were generated at the pose the previous one predicted.
      const Pose from = k == 0 ? seen.state.pose : plan.steps[k - 1].predicted;
      ActionRecord rec;
      rec.round = round;
      rec.action = step.action;
      rec.p = step.p;
      rec.predicted = step.predicted;
      rec.before = world.object_pose();
      // Every action starts from the ready posture, as every data-generation execution does:
      // after a fault the arm may be left pressed against the shelf.
      world.set_robot_configuration(panda_ready_posture());
      if (k == 0) tried.executing(step.action, from);
      say(std::string("  execute   ") + to_string(step.action.kind) + " " +
          to_string(step.action.type) + fmt(" (p %.2f)", step.p));
      // The parameter is written in the perceived object frame: the simulator's frame may
      // label the axes otherwise (engine/skills rebase_parameter keeps the world geometry).
      rec.outcome = execute_action(world, rebase_parameter(step.action, from, world.object_pose()),
                                   options.skill, options.record_logs ? &rec.log : nullptr);
      const PoseError e = truth_goal.error(world.object_pose());
      say(std::string("            ") + to_string(rec.outcome.status) +
          (rec.outcome.preconditions_satisfied ? ", preconditions satisfied"
                                               : ", preconditions not satisfied") +
          fmt("; to goal %.1f mm, %.1f deg", 1e3 * e.position, e.rotation * 180 / M_PI));
      if (rec.executed() || options.max_unexecuted <= 0)
        ++result.plan_length;
      else
        ++result.unexecuted;
      result.actions.push_back(std::move(rec));
    }
  }
  result.final_pose = world.object_pose();
  result.final_error = truth_goal.error(result.final_pose);
  result.success = truth_goal.reached(result.final_pose);
  result.status = result.success ? SolveStatus::kSolved : SolveStatus::kNotSolved;
  // The loop stops on what perception says; the verdict is the true pose's, so say when the
  // two differ (a last allowed action that reached the goal, a perceived pose that passes
  // where the true one does not).
  if (result.success && !stopped_at_goal)
    result.message += "; the object ends within the goal tolerance";
  if (!result.success && stopped_at_goal)
    result.message +=
        fmt("; the true pose does not (%.1f mm, %.1f deg)", 1e3 * result.final_error.position,
            result.final_error.rotation * 180 / M_PI);
  result.total_time_s = seconds_since(t0);
  return result;
}

}  // namespace shelfplan
