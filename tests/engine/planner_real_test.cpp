// The planner with the real successor function (engine/skills generate_parameters at the
// perceived state) on cracker-box tasks: a goal one obvious step away (6 cm to the side, same
// stable pose), and one two steps away, for the steps towards it.
#include <gtest/gtest.h>

#include <string>

#include "engine/planner/goal_frame.h"
#include "engine/planner/perceive_state.h"
#include "engine/planner/planner.h"
#include "engine/planner/skill_action_generator.h"
#include "engine/task_problem.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

// A cracker box (0.8 scale) standing on the full shelf from `start` to `goal` (task-file text).
TaskProblem cracker_box_task(const std::string& start, const std::string& goal) {
  return parse_task_problem(R"(name: cracker-box
shelf:
  type: full
object:
  catalogue: cracker_box
  scale: [0.8, 0.8, 0.8]
start: )" + start + R"(
goal: )" + goal + R"(
solver: shelfplan-gi
seed: 3
)",
                            "cracker_box.yaml");
}

// One planning call of the no-pc planner (p = 1, subgoal transitions) from the perceived
// state to `goal` (perceived frame) with the task's real successor function.
PlanResult plan_no_pc(const TaskProblem& task, const PerceivedState& seen, const Pose& goal) {
  const std::unique_ptr<ActionGenerator> generator = make_skill_action_generator(task);
  std::string error;
  std::unique_ptr<Scorer> scorer = make_scorer("always", {}, &error);
  std::unique_ptr<TransitionModel> transition = make_transition_model("subgoal", {}, &error);
  PlanningProblem problem{seen.state,
                          GoalTest{seen.state.primitive, goal},
                          generator.get(),
                          scorer.get(),
                          transition.get(),
                          {},
                          {}};
  return make_planner("rta-star")->plan(problem, {});
}

TEST(PlannerWithSkills, FindsTheObviousOneStepPlan) {
  const TaskProblem task = cracker_box_task("{position: [0.0, 0.0], stable_pose: z-}",
                                            "{position: [0.0, -0.06], stable_pose: z-}");
  const PerceivedState seen = perceive_state(task, task.start, 1);
  ASSERT_TRUE(seen.ok) << seen.message;
  const Pose goal = goal_in_perceived_frame(task.object.primitive, task.goal, seen.state.primitive);
  const PlanResult r = plan_no_pc(task, seen, goal);
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.expansions, 1);
  EXPECT_GT(r.generated, r.kept);  // pruning: many parameters per subgoal
  // The step lands on the goal in the ground-truth frame too.
  const GoalTest truth{task.object.primitive, task.goal};
  EXPECT_TRUE((GoalTest{seen.state.primitive, goal}.reached(r.steps[0].predicted)));
  EXPECT_LT(truth.error(r.steps[0].predicted).position, 0.015);
}

// Goal-directed actions the successor function offers at the task's perceived start, for its
// goal as perceived or written with the perceived box upside down (a 180 deg flip about its x
// axis: the same shape at the same place): the goal as an HFVC subgoal and as a placement.
// Which of the two the perception's axis labels give is arbitrary, so both must work.
struct GoalDirected {
  int hfvc = 0, placements = 0;
  Pose goal;
};
GoalDirected goal_directed(const TaskProblem& task, const PerceivedState& seen, bool flip) {
  GoalDirected out;
  out.goal = goal_in_perceived_frame(task.object.primitive, task.goal, seen.state.primitive);
  if (flip) out.goal.linear() = out.goal.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
  for (const Action& a : make_skill_action_generator(task)->generate(seen.state, out.goal, {})) {
    if (a.label.rfind("hfvc goal", 0) == 0) ++out.hfvc;
    if (a.label.find(" extra0 ") != std::string::npos) ++out.placements;
  }
  return out;
}

TEST(PlannerWithSkills, AGoalWrittenUpsideDownIsTheSameGoal) {
  const TaskProblem task = cracker_box_task("{position: [0.0, 0.0], stable_pose: z-}",
                                            "{position: [0.0, -0.06], stable_pose: z-}");
  const PerceivedState seen = perceive_state(task, task.start, 1);
  ASSERT_TRUE(seen.ok) << seen.message;
  for (const bool flip : {false, true}) {
    const GoalDirected g = goal_directed(task, seen, flip);
    EXPECT_GT(g.hfvc, 0) << "flip " << flip;
    const PlanResult r = plan_no_pc(task, seen, g.goal);
    ASSERT_EQ(r.status, PlanStatus::kFound) << "flip " << flip << ": " << r.message;
    EXPECT_EQ(r.steps.size(), 1u);
    const GoalTest truth{task.object.primitive, task.goal};
    EXPECT_LT(truth.error(r.steps[0].predicted).position, 0.015);
  }
}

// A thin standing pudding box on a shelf with a back wall only, to be turned 30 deg: its
// grasps come from the front and above, and stay above when the goal is read the right way up.
TEST(PlannerWithSkills, AGoalWrittenUpsideDownIsStillAPlacement) {
  const TaskProblem task = parse_task_problem(R"(name: pudding-turn
shelf:
  type: back
object:
  catalogue: pudding_box
  scale: [0.65, 0.93, 1.1]
start: {position: [0.04, 0.02], yaw_deg: 90, stable_pose: y+}
goal: {position: [-0.06, -0.03], yaw_deg: 120, stable_pose: y+}
solver: shelfplan-gi
seed: 92
)",
                                              "pudding_turn.yaml");
  const PerceivedState seen = perceive_state(task, task.start, 1);
  ASSERT_TRUE(seen.ok) << seen.message;
  for (const bool flip : {false, true})
    EXPECT_GT(goal_directed(task, seen, flip).placements, 0) << "flip " << flip;
}

TEST(PlannerWithSkills, PickPlaceOnlyGeneratesNoHfvcAndTheSamePickPlace) {
  // only-pick-place: the generator is asked for pick-and-place only and spends nothing on
  // HFVC; its pick-and-place actions are those of the full call, in the same order.
  const TaskProblem task = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  const PerceivedState seen = perceive_state(task, task.start, 1);
  ASSERT_TRUE(seen.ok) << seen.message;
  const std::unique_ptr<ActionGenerator> generator = make_skill_action_generator(task);
  const Pose goal = goal_in_perceived_frame(task.object.primitive, task.goal, seen.state.primitive);
  const std::vector<Action> all = generator->generate(seen.state, goal, {});
  const std::vector<Action> pp = generator->generate(seen.state, goal, {false, true});
  std::vector<const Action*> expected;
  for (const Action& a : all)
    if (a.kind == SkillKind::kPickPlace) expected.push_back(&a);
  ASSERT_FALSE(expected.empty());
  ASSERT_LT(expected.size(), all.size());  // the full call has HFVC actions too
  ASSERT_EQ(pp.size(), expected.size());
  for (size_t i = 0; i < pp.size(); ++i) {
    EXPECT_EQ(pp[i].kind, SkillKind::kPickPlace);
    EXPECT_EQ(pp[i].grasp_index, expected[i]->grasp_index);
    EXPECT_TRUE(pp[i].subgoal.isApprox(expected[i]->subgoal, 0));
    EXPECT_EQ(subgoal_key(pp[i].subgoal), subgoal_key(expected[i]->subgoal));
  }
}

// A goal two steps away, diagonally and turned by 60 deg: besides the grid's axis-aligned steps
// the successor function offers HFVC actions one step (the object's extent) along the straight
// line to the goal, turned 30 deg towards its yaw, and the 30 deg turn in place.
TEST(PlannerWithSkills, OffersStepsTowardsAFarGoal) {
  const TaskProblem task =
      cracker_box_task("{position: [-0.12, -0.1], stable_pose: z-}",
                       "{position: [0.08, 0.05], yaw_deg: 60, stable_pose: z-}");
  const PerceivedState seen = perceive_state(task, task.start, 1);
  ASSERT_TRUE(seen.ok) << seen.message;
  const Pose& T = seen.state.pose;
  const Pose goal = goal_in_perceived_frame(task.object.primitive, task.goal, seen.state.primitive);
  const std::vector<Action> actions =
      make_skill_action_generator(task)->generate(seen.state, goal, {});
  Eigen::Vector3d lo, hi;
  world_bounds(seen.state.primitive, T, &lo, &hi);
  Eigen::Vector3d d = goal.translation() - T.translation();
  d.z() = 0;
  const Eigen::Vector3d step = T.translation() + (hi - lo).head<2>().maxCoeff() * d.normalized();
  const Eigen::Matrix3d turned =
      Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).matrix() * T.linear();
  int along = 0, in_place = 0;
  for (const Action& a : actions) {
    if (a.kind != SkillKind::kHfvc) continue;
    if (rotation_angle(a.subgoal.linear() * turned.transpose()) > 1e-3) continue;
    if ((a.subgoal.translation() - step).head<2>().norm() < 1e-3) ++along;
    if ((a.subgoal.translation() - T.translation()).head<2>().norm() < 1e-3) ++in_place;
  }
  EXPECT_GT(along, 0);
  EXPECT_GT(in_place, 0);
}

}  // namespace
}  // namespace shelfplan
