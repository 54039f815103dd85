// End to end: `solve` of problems/tasks/demo.yaml (perceive with the three virtual cameras,
// plan over the generated skill parameters, execute in Bullet, perceive again) reaches the goal
// on the simulator's ground truth. ~15 s.
#include <gtest/gtest.h>

#include "engine/planner/replanning_loop.h"
#include "engine/planner/skill_action_generator.h"
#include "engine/task_problem.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

TEST(SolveDemo, ReachesTheGoal) {
  const TaskProblem task = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  SolveOptions options;
  options.method = "no-pc";
  options.max_actions = 3;
  options.seed = task.seed;
  options.skill.hfvc.solver = task.solver;
  const SolveResult r = solve_task(task, *make_skill_action_generator(task), options);
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.message;
  EXPECT_TRUE(r.success);
  EXPECT_GE(r.plan_length, 1);
  EXPECT_LE(r.final_error.position, 0.015);
  EXPECT_LE(r.final_error.rotation, 10 * M_PI / 180);
  ASSERT_FALSE(r.plans.empty());
  EXPECT_LE(r.plans[0].expansions, 10);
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
