#pragma once
// Planners over skill actions (appendix C of the reference). A planner takes a start state, a
// goal test, a successor function, a scorer and a transition model, and returns a plan with a
// status and a reason, never an exception. Registry by name (like OMPL's planners): a new
// planner is one file plus one line in planner.cpp.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/planner/action.h"
#include "engine/planner/action_generator.h"
#include "engine/planner/cost_to_go_memory.h"
#include "engine/planner/failed_attempts.h"
#include "engine/planner/goal_test.h"
#include "engine/planner/planning_state.h"
#include "engine/planner/scorer.h"
#include "engine/planner/transition_model.h"

namespace shelfplan {

// What the heuristic charges for an action that may fail (appendix C: h = p D(T, T_goal) +
// (1 - p) 1, "a penalty of 1 if the skill fails").
enum class FailureCost {
  kReference,  // (1 - p) * 1, the reference's
  // (1 - p) * (D(parent, goal) + D(parent, child)): a failed action leaves the object where it
  // was, with the same motion still to do. Not the reference's; parameter-free, and a move
  // away from the goal can no longer win on p alone (docs/planning.md, 2026-12-21).
  kStayPut,
  // (1 - p) * max(X, D(parent, goal)), X the failure penalty: the reference's charge, but never
  // less than the distance the object still has from where a failure leaves it. Far from the
  // goal (D > X: a large turn, a topple still to do) the reference's charge makes the least
  // likely action the cheapest, so `ours` executed the same p = 0.1-0.2 slide over and over
  // (suite100 task_058, 2026-12-25); near the goal it is the reference's.
  kStayFloor,
};
constexpr FailureCost kFailureCosts[] = {FailureCost::kReference, FailureCost::kStayPut,
                                         FailureCost::kStayFloor};
const char* to_string(FailureCost c);  // "reference", "stay-put", "stay-floor"
bool parse_failure_cost(const std::string& s, FailureCost* out);  // false for unknown names

struct PlannerOptions {
  double budget_s = 30;     // wall-clock budget per planning call
  int max_expansions = 10;  // nodes expanded per call
  int max_depth = 3;        // actions per plan
  // Softmax temperature of the per-subgoal pruning: weights exp(p / T). With T = 0.1 a
  // parameter at p = 0.9 is e^2 = 7.4 times likelier than one at p = 0.7.
  double softmax_temperature = 0.1;
  FailureCost failure_cost = FailureCost::kReference;
  uint64_t seed = 0;
  // A successor the transition model leaves where its parent is (a placement on the spot the
  // object already occupies, a dyn prediction of no motion) cannot make progress, yet it costs
  // nothing and keeps the parent's heuristic, so with the budget exhausted it can be the best
  // open node: the 2026-12-21 evaluation executed such pick-and-places (put back where they
  // were picked) up to 9 times in a row. Successors closer than this to their parent are dropped.
  double min_motion = 0.005;               // m (within both: motionless)
  double min_rotation = 3.0 * M_PI / 180;  // rad
  // An action the scorer gives less than this is no successor. The reference's failure cost
  // charges a hopeless action only 1, less than the distance of every likely move when the goal
  // is far, so `ours` executed top and side pivots at p = 0.00-0.01 up to eight times in a row
  // (docs/planning.md, 2026-12-22); the shipped model's held-out positives below p = 0.2 are
  // 1-13 %. 0 keeps every action (the reference).
  double min_probability = 0.05;
  // At the start node only: when the floor would leave no successor at all (the loop would
  // stop there, not solved), keep the start's actions below it instead, and when nothing beyond
  // them reaches the goal commit to the best anyway. It changes only runs that would have ended
  // there: on the 140 suite tasks ours solved one more and lost none (docs/planning.md,
  // 2026-12-24). False: stop (no_plan), as before.
  bool keep_unlikely_when_nothing_else = true;
  // When every node within max_depth has been expanded and none reaches the goal, return the
  // path to the best node (status depth_limited) instead of nothing (no_plan), as real-time
  // search commits to a first action whenever it has one. It can only add solved tasks (the
  // loop would stop there otherwise): on 2026-12-24 ours +5 (seed-3 suite 50 -> 54 %, suite100
  // +1) and no-pc +1 of 240 tasks, none lost (docs/planning.md), so it is on since; the price
  // is that an unreachable goal costs the loop all its actions instead of ending no_plan.
  bool commit_when_depth_limited = true;
  // Added to the heuristic per 90 deg topple still between a state and the goal's stable pose
  // (GoalTest::stable_pose_changes), on both branches: h = p * (D(child, goal) + c * k(child))
  // + (1 - p) * (fail + c * k(parent)). D counts the rotation but not that only a topple or a
  // pick-and-place into another stable pose can do it, so with c = 0 (the reference) slides in
  // the wrong stable pose ranked before every pick-and-place towards the goal's face. Not the
  // reference's; on the 100-task suite c = 1 took ours from 19 to 24 % (different stable pose
  // 4 -> 14 %) and no-pc from 28 to 29 %, c = 2 the same, c = 0.5 nothing (docs/planning.md).
  double stable_pose_penalty = 1;
  // The reference's (1 - p) * 1: what the heuristic charges for the failure of an action
  // (FailureCost::kReference). Its scale against D (metres + 0.5 rad) decides how many likely
  // moves one unlikely action is worth.
  double failure_penalty = 1;
  // Expensive scorers only (Scorer::score_after_pruning: est-primitive simulates every
  // survivor): an expansion scores its survivors that reach the goal first, and when one of
  // them is a successor (p >= the floor, not motionless) the search ends at this expansion
  // (`found`) whatever the others would score, so they are not scored. The plan is the same;
  // this call's RTA* values are then written from the goal successors alone. False: every
  // survivor is scored, as before 2026-12-24.
  bool goal_successors_first = true;
};

enum class PlanStatus {
  kFound,            // a path whose last predicted pose passes the goal test
  kNoPlan,           // the search space was exhausted (no successors / depth limit everywhere)
  kBudgetExhausted,  // expansions or time used up first; steps = path to the best open node
  kDepthLimited,     // every node within max_depth expanded, none reaches the goal; steps = path
                     // to the best node (only with PlannerOptions::commit_when_depth_limited)
  kError,            // the scorer or transition model failed (message says why)
};
// "found", "no_plan", "budget_exhausted", "depth_limited", "error"
const char* to_string(PlanStatus s);

struct PlannedStep {
  Action action;
  double p = 1;                       // predicted precondition probability
  Pose predicted = Pose::Identity();  // the transition model's pose after the action
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPlan;
  std::string message;
  std::vector<PlannedStep> steps;  // empty when the start already passes the goal test
  int expansions = 0;
  long generated = 0;   // actions produced by the successor function
  long scored = 0;      // actions given to the scorer
  long kept = 0;        // successors after pruning
  int reused = 0;       // expansions at a pose already expanded: the successors were reused
  long excluded = 0;    // start actions left out as already tried (PlanningProblem::tried_at_start)
  long motionless = 0;  // successors dropped because they leave the object where it is
  long unlikely = 0;    // successors dropped because p < PlannerOptions::min_probability
  // Survivors left unscored because a successor at the goal ended the search first
  // (PlannerOptions::goal_successors_first).
  long unscored = 0;
  double best_p = 0;  // largest p among the root's successors
  // The start's successors are all below PlannerOptions::min_probability and were kept anyway
  // (keep_unlikely_when_nothing_else).
  bool start_below_floor = false;
  // RTA*'s value of the start: the second-best f over the root's successors, each successor
  // valued by the smallest f generated below it (the best one's when it is the only one);
  // empty when the root had none. The loop stores it in its CostToGoMemory.
  std::optional<double> start_value;
  // The value of every expanded node but the start (its predicted pose): its best successor's
  // d + h, with expanded successors valued the same way (LSS-LRTA*). The loop may store these
  // too (SolveOptions::remember_expanded_states).
  std::vector<std::pair<Pose, double>> expanded_values;
  long remembered = 0;  // successors whose heuristic used a remembered cost-to-go
  double time_s = 0;
};

struct PlanningProblem {
  PlanningState start;
  GoalTest goal;
  const ActionGenerator* generator = nullptr;
  Scorer* scorer = nullptr;
  const TransitionModel* transition = nullptr;
  SkillMask skills;  // the method's skills (only-pick-place: no HFVC)
  // Actions already executed from this very state without moving the object (the loop's
  // FailedAttempts): the start node does not offer them again.
  std::vector<AttemptSignature> tried_at_start;
  // Cost-to-go learned at states the loop has left (RTA*): a successor at such a state uses
  // max(D(child, goal), remembered) as its distance in the heuristic. Null: none.
  const CostToGoMemory* visited = nullptr;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual PlanResult plan(const PlanningProblem& problem, const PlannerOptions& options) = 0;
};

std::unique_ptr<Planner> make_planner(const std::string& name);  // null for unknown names
std::vector<std::string> planner_names();

}  // namespace shelfplan
