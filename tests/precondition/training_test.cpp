// Training and scoring of the precondition network on a tiny synthetic set.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "optim/precondition/features.h"
#include "optim/precondition/trainer.h"
#include "tests/precondition/synthetic_set.h"
#include "tests/scratch_path.h"

namespace shelfplan::precondition {
namespace {

TrainOptions tiny_options(ModelVariant variant, int epochs, uint64_t seed) {
  TrainOptions o;
  o.variant = variant;
  o.sizes = testing::tiny_sizes();
  o.epochs = epochs;
  o.batch_size = 8;
  o.learning_rate = 3e-3;
  o.seed = seed;
  o.threads = 1;
  return o;
}

std::vector<HfvcParameter> params_of_scene(const TrainingSet& set, uint32_t scene) {
  std::vector<HfvcParameter> out;
  for (const TrainingExample& e : set.examples)
    if (e.scene == scene) out.push_back(e.param);
  return out;
}

TEST(PreconditionTraining, TinyModelOverfitsTinySet) {
  const TrainingSet set = testing::synthetic_set(4, 8, 1);
  PreconditionModel model;
  const TrainResult r = train_model(set, set, tiny_options(ModelVariant::kFull, 60, 3), &model);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.epochs.back().train_loss, 0.5 * r.epochs.front().train_loss);
  EXPECT_EQ(r.epochs[r.best_epoch - 1].validation_accuracy, 1.0);
  size_t correct = 0;
  for (uint32_t s = 0; s < set.scenes.size(); ++s) {
    const ScoreResult sr = model.score(set.scenes[s].state, params_of_scene(set, s));
    ASSERT_TRUE(sr.ok()) << sr.message;
    size_t k = 0;
    for (const TrainingExample& e : set.examples)
      if (e.scene == s) correct += (sr.p[k++] >= model.info().threshold) == e.label;
  }
  EXPECT_EQ(correct, set.examples.size());
}

// ModelSizes::joint_cloud: the object branch's cloud is the object's points and the
// environment's, grouped together; the model learns the set and scores the same after a save,
// batched or one by one.
TEST(PreconditionTraining, JointCloudModelLearnsAndScoresConsistently) {
  const TrainingSet set = testing::synthetic_set(4, 8, 1);
  TrainOptions o = tiny_options(ModelVariant::kFull, 60, 3);
  o.sizes.joint_cloud = true;
  const EncodedState e = encode_state(set.scenes[1].state, o.sizes, 7);
  ASSERT_EQ(e.object.points, o.sizes.object_points + o.sizes.environment_points);
  int object_rows = 0;
  const int columns = kPositionFeatures + kSegmentFeatures;
  for (int i = 0; i < e.object.points; ++i)
    object_rows += e.object.features[i * columns + kPositionFeatures +
                                     static_cast<int>(SegmentLabel::kObject)] == 1.0f;
  EXPECT_EQ(object_rows, o.sizes.object_points);
  // The centres are object points (the shelf would take most of them), and some groups reach
  // the floor or the wall the box stands on or against.
  int mixed_groups = 0;
  const auto is_object = [&](int i) {
    return e.object.features[i * columns + kPositionFeatures +
                             static_cast<int>(SegmentLabel::kObject)] == 1.0f;
  };
  for (int m = 0; m < e.object.centers; ++m) {
    bool centre_on_object = false, reaches_environment = false;
    for (int i = 0; i < e.object.points; ++i) {
      bool same = true;
      for (int a = 0; a < 3; ++a)
        same = same && e.object.features[i * columns + a] == e.object.center_position[3 * m + a];
      centre_on_object = centre_on_object || (same && is_object(i));
    }
    for (int k = 0; k < e.object.neighbours; ++k)
      reaches_environment =
          reaches_environment || !is_object(e.object.neighbour[m * e.object.neighbours + k]);
    EXPECT_TRUE(centre_on_object) << "centre " << m;
    mixed_groups += reaches_environment;
  }
  EXPECT_GT(mixed_groups, 0);
  PreconditionModel model;
  const TrainResult r = train_model(set, set, o, &model);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.epochs[r.best_epoch - 1].validation_accuracy, 1.0);
  const std::string path = scratch_path("joint.spm");
  ASSERT_TRUE(model.save(path).ok());
  PreconditionModel loaded;
  ASSERT_TRUE(loaded.load(path).ok());
  EXPECT_TRUE(loaded.info().sizes.joint_cloud);
  const auto params = params_of_scene(set, 1);
  const ScoreResult all = loaded.score(set.scenes[1].state, params);
  const ScoreResult before = model.score(set.scenes[1].state, params);
  ASSERT_TRUE(all.ok() && before.ok());
  EXPECT_EQ(all.p, before.p);
  for (size_t i = 0; i < params.size(); ++i)
    EXPECT_NEAR(loaded.score(set.scenes[1].state, {params[i]}).p.at(0), all.p[i], 1e-5);
  std::filesystem::remove(path);
  o.variant = ModelVariant::kDyn;
  EXPECT_EQ(train_model(set, set, o, &model).status, TrainStatus::kBadInput);
}

TEST(PreconditionTraining, CosineScheduleFallsFromTheRateToItsFraction) {
  TrainOptions o = tiny_options(ModelVariant::kFull, 11, 1);
  o.lr_schedule = LearningRateSchedule::kCosine;
  o.final_lr_fraction = 0.1;
  EXPECT_DOUBLE_EQ(epoch_learning_rate(o, 1), o.learning_rate);
  EXPECT_NEAR(epoch_learning_rate(o, 6), 0.55 * o.learning_rate, 1e-12);  // half way
  EXPECT_NEAR(epoch_learning_rate(o, 11), 0.1 * o.learning_rate, 1e-12);
  for (int e = 2; e <= 11; ++e)
    EXPECT_LT(epoch_learning_rate(o, e), epoch_learning_rate(o, e - 1)) << "epoch " << e;
  o.lr_schedule = LearningRateSchedule::kConstant;
  EXPECT_DOUBLE_EQ(epoch_learning_rate(o, 11), o.learning_rate);
  for (LearningRateSchedule s : {LearningRateSchedule::kConstant, LearningRateSchedule::kCosine})
    EXPECT_EQ(parse_lr_schedule(to_string(s)), s);
  EXPECT_FALSE(parse_lr_schedule("linear"));
}

TEST(PreconditionTraining, TheScheduleReachesTheOptimiser) {
  // Same seed: epoch 1 runs at the same rate under both schedules, later epochs do not.
  const TrainingSet set = testing::synthetic_set(4, 8, 1);
  TrainOptions constant = tiny_options(ModelVariant::kFull, 3, 5);
  TrainOptions cosine = constant;
  cosine.lr_schedule = LearningRateSchedule::kCosine;
  PreconditionModel a, b;
  const TrainResult ra = train_model(set, set, constant, &a);
  const TrainResult rb = train_model(set, set, cosine, &b);
  ASSERT_TRUE(ra.ok() && rb.ok()) << ra.message << rb.message;
  EXPECT_EQ(ra.epochs[0].train_loss, rb.epochs[0].train_loss);
  EXPECT_NE(ra.epochs[2].train_loss, rb.epochs[2].train_loss);
}

TEST(PreconditionTraining, BatchedAndOneByOneScoresAgree) {
  const TrainingSet set = testing::synthetic_set(2, 12, 2);
  PreconditionModel model;
  ASSERT_TRUE(train_model(set, set, tiny_options(ModelVariant::kDyn, 2, 1), &model).ok());
  const std::vector<HfvcParameter> params = params_of_scene(set, 0);
  const ScoreResult all = model.score(set.scenes[0].state, params);
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all.p.size(), params.size());
  ASSERT_EQ(all.reached.size(), params.size());
  for (size_t i = 0; i < params.size(); ++i) {
    const ScoreResult one = model.score(set.scenes[0].state, {params[i]});
    ASSERT_TRUE(one.ok());
    EXPECT_NEAR(one.p[0], all.p[i], 1e-5);
    EXPECT_LT((one.reached[0].matrix() - all.reached[i].matrix()).norm(), 1e-5);
  }
}

TEST(PreconditionTraining, SaveLoadGivesIdenticalScores) {
  const TrainingSet set = testing::synthetic_set(2, 6, 4);
  PreconditionModel model;
  ASSERT_TRUE(train_model(set, set, tiny_options(ModelVariant::kFull, 2, 5), &model).ok());
  const std::string path = scratch_path("roundtrip.spm");
  ASSERT_TRUE(model.save(path).ok());
  PreconditionModel loaded;
  const ModelResult lr = loaded.load(path);
  ASSERT_TRUE(lr.ok()) << lr.message;
  EXPECT_EQ(loaded.info().variant, ModelVariant::kFull);
  EXPECT_EQ(loaded.info().sizes, model.info().sizes);
  EXPECT_EQ(loaded.info().threshold, model.info().threshold);
  const auto params = params_of_scene(set, 1);
  const ScoreResult a = model.score(set.scenes[1].state, params);
  const ScoreResult b = loaded.score(set.scenes[1].state, params);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.p, b.p);
  std::filesystem::remove(path);
}

TEST(PreconditionTraining, SeededTrainingIsReproducible) {
  const TrainingSet set = testing::synthetic_set(3, 6, 6);
  PreconditionModel a, b, c;
  const TrainResult ra = train_model(set, set, tiny_options(ModelVariant::kFull, 3, 11), &a);
  const TrainResult rb = train_model(set, set, tiny_options(ModelVariant::kFull, 3, 11), &b);
  const TrainResult rc = train_model(set, set, tiny_options(ModelVariant::kFull, 3, 12), &c);
  ASSERT_TRUE(ra.ok() && rb.ok() && rc.ok());
  EXPECT_EQ(ra.epochs.back().train_loss, rb.epochs.back().train_loss);
  const auto params = params_of_scene(set, 0);
  const ScoreResult pa = a.score(set.scenes[0].state, params);
  const ScoreResult pb = b.score(set.scenes[0].state, params);
  const ScoreResult pc = c.score(set.scenes[0].state, params);
  EXPECT_EQ(pa.p, pb.p);
  EXPECT_NE(pa.p, pc.p);  // another seed is another model
}

TEST(PreconditionTraining, DynLearnsTheReachedPose) {
  const TrainingSet set = testing::synthetic_set(4, 8, 7);
  PreconditionModel model;
  TrainOptions o = tiny_options(ModelVariant::kDyn, 40, 2);
  const TrainResult r = train_model(set, set, o, &model);
  ASSERT_TRUE(r.ok()) << r.message;
  // Every positive falls 1 cm short of its subgoal: the head must do better than the subgoal.
  EXPECT_LT(r.epochs[r.best_epoch - 1].validation_add_m, 0.006);
}

TEST(PreconditionTraining, NoParamsIgnoresTheParameter) {
  const TrainingSet set = testing::synthetic_set(2, 6, 8);
  PreconditionModel model;
  ASSERT_TRUE(train_model(set, set, tiny_options(ModelVariant::kNoParams, 2, 1), &model).ok());
  const ScoreResult r = model.score(set.scenes[0].state, params_of_scene(set, 0));
  ASSERT_TRUE(r.ok());
  for (double p : r.p) EXPECT_DOUBLE_EQ(p, r.p[0]);
}

TEST(PreconditionTraining, ScoreRejectsBadInput) {
  const TrainingSet set = testing::synthetic_set(1, 2, 9);
  PreconditionModel unloaded;
  EXPECT_EQ(unloaded.score(set.scenes[0].state, {set.examples[0].param}).status,
            ModelStatus::kNotLoaded);
  PreconditionModel model;
  ASSERT_TRUE(train_model(set, set, tiny_options(ModelVariant::kFull, 1, 1), &model).ok());
  StateCloud empty = set.scenes[0].state;
  empty.object_points.clear();
  EXPECT_EQ(model.score(empty, {set.examples[0].param}).status, ModelStatus::kBadInput);
  StateCloud mismatched = set.scenes[0].state;
  mismatched.environment_segments.pop_back();
  EXPECT_EQ(model.score(mismatched, {set.examples[0].param}).status, ModelStatus::kBadInput);
}

}  // namespace
}  // namespace shelfplan::precondition
