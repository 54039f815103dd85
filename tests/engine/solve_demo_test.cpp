// End to end: `solve` of problems/tasks/demo.yaml (perceive with the three virtual cameras,
// plan over the generated skill parameters, execute in Bullet, perceive again) reaches the goal
// on the simulator's ground truth. ~15 s.
#include <gtest/gtest.h>

#include "engine/planner/action_generator.h"
#include "engine/planner/replanning_loop.h"
#include "engine/planner/skill_action_generator.h"
#include "engine/task_problem.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

// no-pc on the demo task with its seed and solver, at most `max_actions` actions.
SolveOptions demo_options(const TaskProblem& task, int max_actions) {
  SolveOptions options;
  options.method = "no-pc";
  options.max_actions = max_actions;
  options.seed = task.seed;
  options.skill.hfvc.solver = task.solver;
  return options;
}

TEST(SolveDemo, ReachesTheGoal) {
  const TaskProblem task = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  const SolveOptions options = demo_options(task, 3);
  const SolveResult r = solve_task(task, *make_skill_action_generator(task), options);
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.message;
  EXPECT_TRUE(r.success);
  EXPECT_GE(r.plan_length, 1);
  EXPECT_LE(r.final_error.position, 0.015);
  EXPECT_LE(r.final_error.rotation, 10 * M_PI / 180);
  ASSERT_FALSE(r.plans.empty());
  EXPECT_LE(r.plans[0].expansions, 10);
  EXPECT_NE(r.message.find("goal"), std::string::npos) << r.message;
}

// With the limit at the number of actions the demo needs, the loop stops on the limit before it
// perceives again; the verdict is the true pose's, and the message says both.
TEST(SolveDemo, ALastAllowedActionThatReachesTheGoalIsReportedAsSuch) {
  const TaskProblem task = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  SolveOptions options = demo_options(task, 3);
  const SolveResult first = solve_task(task, *make_skill_action_generator(task), options);
  ASSERT_TRUE(first.success) << first.message;
  options.max_actions = first.plan_length;
  const SolveResult r = solve_task(task, *make_skill_action_generator(task), options);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.plan_length, first.plan_length);
  EXPECT_EQ(r.message, "action limit of " + std::to_string(first.plan_length) +
                           " reached; the object ends within the goal tolerance");
}

// The real successor function's first HFVC actions, aimed at the goal (so the planner finds a
// one-step plan) through the middle of the object's bottom face: the hand would have to come up
// through the floor, so the skill finds no approach and the arm never moves.
class BottomContactGenerator : public ActionGenerator {
 public:
  explicit BottomContactGenerator(const TaskProblem& task)
      : real_(make_skill_action_generator(task)) {}
  std::vector<Action> generate(const PlanningState& state, const Pose& goal,
                               const SkillMask& skills) const override {
    std::vector<Action> out;
    for (Action a : real_->generate(state, goal, {true, false})) {
      if (a.kind != SkillKind::kHfvc) continue;
      const Eigen::Vector3d down = state.pose.linear().transpose() * -Eigen::Vector3d::UnitZ();
      a.hfvc.contact_normal = down;
      a.hfvc.contact_point = state.primitive.half_extents().cwiseProduct(down);
      a.subgoal = a.hfvc.subgoal = goal;
      out.push_back(a);
      if (out.size() == 3) break;
    }
    (void)skills;
    return out;
  }

 private:
  std::unique_ptr<ActionGenerator> real_;
};

TEST(SolveLoop, ActionsRefusedBeforeMovingAreNotExecutedActions) {
  const TaskProblem task = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  SolveOptions options;
  options.method = "no-pc";
  options.max_actions = 2;
  options.max_unexecuted = 3;
  options.seed = task.seed;
  options.skill.hfvc.solver = task.solver;
  const BottomContactGenerator generator(task);
  const SolveResult r = solve_task(task, generator, options);
  ASSERT_FALSE(r.actions.empty()) << r.message;
  for (const ActionRecord& a : r.actions) {
    EXPECT_FALSE(a.executed()) << a.outcome.message;
    EXPECT_NE(a.outcome.status, ExecutionStatus::kCompleted);
    EXPECT_LT((a.outcome.reached_pose.translation() - task.start.translation()).norm(), 1e-3);
  }
  EXPECT_EQ(r.plan_length, 0);
  EXPECT_EQ(r.unexecuted, static_cast<int>(r.actions.size()));
  EXPECT_LE(r.unexecuted, 3);
  ASSERT_FALSE(r.plans.empty());
  EXPECT_EQ(r.plans[0].status, PlanStatus::kFound);
  EXPECT_FALSE(r.success);

  // The loop before: every attempt counted against max_actions.
  options.max_unexecuted = 0;
  const SolveResult old = solve_task(task, generator, options);
  EXPECT_EQ(old.unexecuted, 0);
  EXPECT_EQ(old.plan_length, static_cast<int>(old.actions.size()));
  EXPECT_LE(old.plan_length, 2);
}

TEST(SolveDemo, UnknownMethodIsASetupError) {
  const TaskProblem task = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  SolveOptions options;
  options.method = "no-such-method";
  const SolveResult r = solve_task(task, *make_skill_action_generator(task), options);
  EXPECT_EQ(r.status, SolveStatus::kSetupError);
  EXPECT_NE(r.message.find("no-such-method"), std::string::npos);
}

}  // namespace
}  // namespace shelfplan
