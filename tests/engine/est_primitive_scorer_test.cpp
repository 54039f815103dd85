// The est-primitive scorer: its what-ifs (a Bullet world rebuilt from the perceived primitive,
// transit and pick-and-place transfer teleported) must say what the full execution in the true
// world says where perception is good, and it must stop at the planner's deadline.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "engine/planner/goal_frame.h"
#include "engine/planner/perceive_state.h"
#include "engine/planner/replanning_loop.h"
#include "engine/planner/scorer.h"
#include "engine/planner/skill_action_generator.h"
#include "engine/task_problem.h"
#include "engine/task_world.h"
#include "shelfplan/source_dir.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

// A sugar box in the middle of a shelf without a top, its goal 20 cm to the side: graspable
// from above, so both skills have parameters (problems/tasks/middle_pick_place.yaml).
TaskProblem middle_task() {
  return load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/middle_pick_place.yaml");
}

ScorerConfig est_primitive_config(const TaskProblem& task) {
  ScorerConfig c;
  c.object = task.object;
  c.shelf = task.shelf;
  c.robot_base = robot_base_pose(task.robot);
  return c;
}

// The first `n` actions of each skill, in the generator's order.
std::vector<Action> first_of_each_skill(const std::vector<Action>& all, int n) {
  std::vector<Action> out;
  int hfvc = 0, pick_place = 0;
  for (const Action& a : all) {
    int& count = a.kind == SkillKind::kHfvc ? hfvc : pick_place;
    if (count < n) {
      out.push_back(a);
      ++count;
    }
  }
  return out;
}

struct Scored {
  TaskProblem task = middle_task();
  PerceivedState seen;
  std::vector<Action> actions;
};

Scored scored_setup() {
  Scored s;
  s.seen = perceive_state(s.task, s.task.start, 1);
  const Pose goal =
      goal_in_perceived_frame(s.task.object.primitive, s.task.goal, s.seen.state.primitive);
  s.actions =
      first_of_each_skill(make_skill_action_generator(s.task)->generate(s.seen.state, goal, {}), 3);
  return s;
}

TEST(EstPrimitiveScorer, WhatIfsAgreeWithTheFullExecutionInTheTrueWorld) {
  Scored s = scored_setup();
  ASSERT_TRUE(s.seen.ok) << s.seen.message;
  ASSERT_EQ(s.actions.size(), 6u);
  std::string error;
  const std::unique_ptr<Scorer> scorer =
      make_scorer("est-primitive", est_primitive_config(s.task), &error);
  ASSERT_TRUE(scorer) << error;
  EXPECT_TRUE(scorer->score_after_pruning());
  const ScoreResult r = scorer->score(s.seen.state, s.actions);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.p.size(), s.actions.size());
  int satisfied_pick_place = 0;
  for (size_t i = 0; i < s.actions.size(); ++i) {
    // The whole execution (transit and transfer simulated) from the true start.
    World truth(task_world_spec(s.task));
    const Outcome out = execute_action(truth, s.actions[i], SkillOptions{});
    EXPECT_TRUE(r.p[i] == 0.0 || r.p[i] == 1.0) << r.p[i];
    EXPECT_EQ(r.p[i], out.preconditions_satisfied ? 1.0 : 0.0)
        << s.actions[i].label << ": " << out.message;
    if (s.actions[i].kind == SkillKind::kPickPlace && out.preconditions_satisfied) {
      ++satisfied_pick_place;
      // A satisfied placement moved the box.
      EXPECT_GT((out.reached_pose.translation() - out.start_pose.translation()).norm(), 0.03);
    }
  }
  EXPECT_GE(satisfied_pick_place, 1);  // the box in the middle can be picked
}

TEST(EstPrimitiveScorer, StopsAtTheDeadlineAndCountsTheRestAsFailures) {
  Scored s = scored_setup();
  ASSERT_TRUE(s.seen.ok) << s.seen.message;
  std::string error;
  const std::unique_ptr<Scorer> scorer =
      make_scorer("est-primitive", est_primitive_config(s.task), &error);
  ASSERT_TRUE(scorer) << error;
  scorer->set_deadline(std::chrono::steady_clock::now() - std::chrono::seconds(1));
  const ScoreResult r = scorer->score(s.seen.state, s.actions);
  ASSERT_EQ(r.p.size(), s.actions.size());
  for (double p : r.p) EXPECT_EQ(p, 0.0);
  EXPECT_NE(r.message.find("simulating 0 of 6"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace shelfplan
