// The `dyn` method's wiring: the transition model reads the reached pose from a dyn-variant
// model (a tiny one trained here on tiny synthetic data, never a shipped model), pick-and-place
// keeps its placement, and a missing or non-dyn model file is a setup error naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "engine/planner/model_input.h"
#include "engine/planner/replanning_loop.h"
#include "engine/planner/scorer.h"
#include "engine/planner/skill_action_generator.h"
#include "engine/planner/transition_model.h"
#include "engine/task_problem.h"
#include "optim/precondition/trainer.h"
#include "shelfplan/source_dir.h"
#include "tests/precondition/synthetic_set.h"
#include "tests/scratch_path.h"

namespace shelfplan {
namespace {

using namespace precondition;

// Trained once per test process (about a second with the tiny sizes).
std::string tiny_model(ModelVariant variant) {
  const std::string path = scratch_path("planner_dyn_" + std::string(to_string(variant)) + ".spm");
  if (std::filesystem::exists(path)) return path;
  const TrainingSet set = precondition::testing::synthetic_set(2, 8, 11);
  TrainOptions o;
  o.variant = variant;
  o.sizes = precondition::testing::tiny_sizes();
  o.epochs = 2;
  o.batch_size = 8;
  o.seed = 5;
  PreconditionModel model;
  const TrainResult r = train_model(set, set, o, &model);
  EXPECT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(model.save(path).ok());
  return path;
}

PlanningState state_of(const StateCloud& c) {
  PlanningState s;
  s.primitive = Primitive::cuboid(0.06, 0.08, 0.1);
  s.pose = c.object_pose;
  for (const Eigen::Vector3f& p : c.object_points) s.object_points.push_back(p.cast<double>());
  for (const Eigen::Vector3f& p : c.environment_points)
    s.environment_points.push_back(p.cast<double>());
  s.environment_labels = c.environment_segments;
  return s;
}

std::vector<Action> actions_at(const Pose& pose) {
  std::vector<Action> out;
  for (int k = 0; k < 3; ++k) {
    Action a;
    a.kind = SkillKind::kHfvc;
    a.subgoal = pose;
    a.subgoal.translation().x() -= 0.03 + 0.02 * k;
    a.hfvc.subgoal = a.subgoal;
    a.hfvc.contact_point = Eigen::Vector3d(0.03, 0.01 * k, 0);
    a.hfvc.contact_normal = Eigen::Vector3d(1, 0, 0);
    out.push_back(a);
  }
  Action pp;
  pp.kind = SkillKind::kPickPlace;
  pp.subgoal = pose;
  pp.subgoal.translation().y() += 0.1;
  out.insert(out.begin() + 1, pp);
  return out;
}

TEST(PlannerDyn, TransitionIsTheModelsReachedPose) {
  const std::string path = tiny_model(ModelVariant::kDyn);
  std::string error;
  const std::unique_ptr<TransitionModel> dyn = make_transition_model("dyn", {path}, &error);
  ASSERT_TRUE(dyn) << error;
  EXPECT_EQ(dyn->name(), "dyn");
  std::mt19937_64 rng(3);
  const PlanningState state = state_of(precondition::testing::synthetic_state(rng, 0.05));
  const std::vector<Action> actions = actions_at(state.pose);
  const TransitionResult t = dyn->predict(state, actions);
  ASSERT_TRUE(t.ok) << t.message;
  ASSERT_EQ(t.poses.size(), actions.size());
  // The same model scored directly: HFVC actions get its reached poses, in order.
  PreconditionModel model;
  ASSERT_TRUE(model.load(path).ok());
  std::vector<size_t> index;
  const precondition::ScoreResult s =
      model.score(model_state_cloud(state), model_hfvc_parameters(actions, &index));
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(index, (std::vector<size_t>{0, 2, 3}));
  bool moved = false;
  for (size_t k = 0; k < index.size(); ++k) {
    EXPECT_LT((t.poses[index[k]].matrix() - s.reached[k].matrix()).norm(), 1e-12);
    moved =
        moved ||
        (t.poses[index[k]].translation() - actions[index[k]].subgoal.translation()).norm() > 1e-6;
  }
  EXPECT_TRUE(moved) << "every reached pose equals its subgoal: the dyn head is not used";
  // Pick-and-place is not modelled: the placement.
  EXPECT_TRUE(t.poses[1].isApprox(actions[1].subgoal));
}

TEST(PlannerDyn, MissingOrNonDynModelIsAnErrorNamingTheFile) {
  std::string error;
  const std::string missing = scratch_path("no_such_dyn_model.spm");
  EXPECT_FALSE(make_transition_model("dyn", {missing}, &error));
  EXPECT_NE(error.find(missing), std::string::npos) << error;
  const std::string full = tiny_model(ModelVariant::kFull);
  error.clear();
  EXPECT_FALSE(make_transition_model("dyn", {full}, &error));
  EXPECT_NE(error.find(full), std::string::npos) << error;
  EXPECT_NE(error.find("--variant dyn"), std::string::npos) << error;
}

TEST(PlannerDyn, MethodLoadsItsModelFromTheDynOption) {
  const TaskProblem task = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  SolveOptions o;
  o.method = "dyn";
  EXPECT_EQ(method_model_file(*find_method("dyn"), o), default_dyn_model_path());
  EXPECT_EQ(std::filesystem::path(default_dyn_model_path()).filename(), "hfvc_dyn.spm");
  o.model_path = tiny_model(ModelVariant::kDyn);  // --model is not dyn's option
  o.dyn_model_path = scratch_path("absent_dyn.spm");
  const SolveResult r = solve_task(task, *make_skill_action_generator(task), o);
  EXPECT_EQ(r.status, SolveStatus::kSetupError);
  EXPECT_NE(r.message.find(o.dyn_model_path), std::string::npos) << r.message;
  o.dyn_model_path = tiny_model(ModelVariant::kDyn);
  const MethodSetup setup = make_method_setup(task, o);
  ASSERT_TRUE(setup.ok()) << setup.error;
  EXPECT_EQ(setup.transition->name(), "dyn");
  EXPECT_EQ(setup.scorer->name(), "learned");
}

// --p-calibration reaches the learned scorer: its HFVC p are the model's through the Platt
// map, pick-and-place keeps p = 1.
TEST(PlannerDyn, LearnedScorerAppliesTheCalibrationToHfvcOnly) {
  ScorerConfig config;
  config.model_path = tiny_model(ModelVariant::kFull);
  std::string error;
  const std::unique_ptr<Scorer> own = make_scorer("learned", config, &error);
  ASSERT_TRUE(own) << error;
  config.calibration = {0.5, 1.0};
  const std::unique_ptr<Scorer> calibrated = make_scorer("learned", config, &error);
  ASSERT_TRUE(calibrated) << error;
  std::mt19937_64 rng(5);
  const PlanningState state = state_of(precondition::testing::synthetic_state(rng, 0.05));
  const std::vector<Action> actions = actions_at(state.pose);
  const shelfplan::ScoreResult a = own->score(state, actions),
                               b = calibrated->score(state, actions);
  ASSERT_TRUE(a.ok && b.ok) << a.message << b.message;
  for (size_t i = 0; i < actions.size(); ++i) {
    if (actions[i].kind == SkillKind::kPickPlace) {
      EXPECT_EQ(b.p[i], 1.0);
      continue;
    }
    const double z = std::log(a.p[i] / (1 - a.p[i]));
    EXPECT_NEAR(b.p[i], 1 / (1 + std::exp(-(0.5 * z + 1.0))), 1e-9);
  }
}

}  // namespace
}  // namespace shelfplan
