// Ensembles: sigmoid of the mean of the members' calibrated logits, one file, and the same
// checks on load as a single model.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "optim/precondition/trainer.h"
#include "tests/precondition/file_bytes.h"
#include "tests/precondition/synthetic_set.h"
#include "tests/scratch_path.h"

namespace shelfplan::precondition {
namespace {

PreconditionModel tiny_model(const TrainingSet& set, ModelVariant variant, uint64_t seed) {
  TrainOptions o;
  o.variant = variant;
  o.sizes = testing::tiny_sizes();
  o.epochs = 2;
  o.batch_size = 8;
  o.seed = seed;
  o.threads = 1;
  PreconditionModel m;
  EXPECT_TRUE(train_model(set, set, o, &m).ok());
  return m;
}

double logit(double p) { return std::log(p / (1 - p)); }

using testing::read_all;
using testing::write_all;

class EnsembleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    set_ = testing::synthetic_set(2, 6, 4);
    a_ = tiny_model(set_, ModelVariant::kFull, 1);
    b_ = tiny_model(set_, ModelVariant::kFull, 2);
    for (const TrainingExample& e : set_.examples)
      if (e.scene == 1) params_.push_back(e.param);
  }
  const StateCloud& state() const { return set_.scenes[1].state; }
  TrainingSet set_;
  PreconditionModel a_, b_;
  std::vector<HfvcParameter> params_;
};

TEST_F(EnsembleTest, ScoresTheMeanLogitOfItsMembersAndSurvivesSaveAndLoad) {
  const ScoreResult pa = a_.score(state(), params_), pb = b_.score(state(), params_);
  const double threshold = 0.5 * (a_.info().threshold + b_.info().threshold);
  ASSERT_NE(pa.p, pb.p);  // two seeds, two models
  std::vector<PreconditionModel> both;
  both.push_back(std::move(a_));
  both.push_back(std::move(b_));
  PreconditionModel e;
  ASSERT_TRUE(PreconditionModel::ensemble(std::move(both), &e).ok());
  EXPECT_EQ(e.members(), 2);
  EXPECT_DOUBLE_EQ(e.info().threshold, threshold);
  const ScoreResult pe = e.score(state(), params_);
  ASSERT_TRUE(pe.ok()) << pe.message;
  ASSERT_EQ(pe.p.size(), params_.size());
  for (size_t i = 0; i < params_.size(); ++i)
    EXPECT_NEAR(pe.p[i], 1 / (1 + std::exp(-0.5 * (logit(pa.p[i]) + logit(pb.p[i])))), 1e-9) << i;
  // One by one as in a batch.
  EXPECT_NEAR(e.score(state(), {params_[2]}).p.at(0), pe.p[2], 1e-5);
  const std::string path = scratch_path("ensemble.spm");
  ASSERT_TRUE(e.save(path).ok());
  PreconditionModel loaded;
  const ModelResult r = loaded.load(path);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(loaded.members(), 2);
  EXPECT_DOUBLE_EQ(loaded.info().threshold, threshold);
  EXPECT_EQ(loaded.score(state(), params_).p, pe.p);
  std::filesystem::remove(path);
}

TEST_F(EnsembleTest, MembersOfAnotherVariantAreRefused) {
  std::vector<PreconditionModel> mixed;
  mixed.push_back(std::move(a_));
  mixed.push_back(tiny_model(set_, ModelVariant::kNoParams, 3));
  PreconditionModel e;
  const ModelResult r = PreconditionModel::ensemble(std::move(mixed), &e);
  EXPECT_EQ(r.status, ModelStatus::kIncompatible);
  EXPECT_FALSE(e.loaded());
  // The same two written back to back by hand: refused on load, naming the file.
  const std::string full = scratch_path("member_full.spm"), none = scratch_path("member_np.spm");
  ASSERT_TRUE(b_.save(full).ok());
  ASSERT_TRUE(tiny_model(set_, ModelVariant::kNoParams, 4).save(none).ok());
  const std::string path = scratch_path("mixed.spm");
  write_all(path, read_all(full) + read_all(none));
  PreconditionModel loaded;
  const ModelResult lr = loaded.load(path);
  EXPECT_EQ(lr.status, ModelStatus::kIncompatible) << lr.message;
  EXPECT_NE(lr.message.find(path), std::string::npos);
  EXPECT_FALSE(loaded.loaded());
  for (const std::string& p : {full, none, path}) std::filesystem::remove(p);
}

TEST_F(EnsembleTest, ATruncatedOrAlteredMemberIsRejected) {
  const std::string one = scratch_path("member.spm"), path = scratch_path("bad_ensemble.spm");
  ASSERT_TRUE(a_.save(one).ok());
  const std::string bytes = read_all(one) + read_all(one);
  PreconditionModel m;
  write_all(path, bytes);
  ASSERT_TRUE(m.load(path).ok());  // two identical members are an ensemble too
  EXPECT_EQ(m.members(), 2);
  write_all(path, bytes.substr(0, bytes.size() - 3));
  EXPECT_EQ(m.load(path).status, ModelStatus::kTruncated);
  EXPECT_FALSE(m.loaded());
  std::string altered = bytes;
  altered[bytes.size() * 3 / 4] ^= 0x10;  // inside the second member
  write_all(path, altered);
  EXPECT_EQ(m.load(path).status, ModelStatus::kBadChecksum);
  write_all(path, bytes + "trailing junk");
  EXPECT_EQ(m.load(path).status, ModelStatus::kBadChecksum);
  for (const std::string& p : {one, path}) std::filesystem::remove(p);
}

TEST_F(EnsembleTest, ADynEnsembleAveragesTheReachedPoses) {
  // Two copies of one dyn model: the same p and the same reached poses as the model alone.
  const PreconditionModel dyn = tiny_model(set_, ModelVariant::kDyn, 5);
  const std::string one = scratch_path("dyn.spm"), two = scratch_path("dyn2.spm");
  ASSERT_TRUE(dyn.save(one).ok());
  write_all(two, read_all(one) + read_all(one));
  PreconditionModel e;
  ASSERT_TRUE(e.load(two).ok());
  ASSERT_EQ(e.members(), 2);
  const ScoreResult s = dyn.score(state(), params_), d = e.score(state(), params_);
  ASSERT_TRUE(s.ok() && d.ok());
  ASSERT_EQ(d.reached.size(), params_.size());
  for (size_t i = 0; i < params_.size(); ++i) {
    EXPECT_NEAR(d.p[i], s.p[i], 1e-9);
    EXPECT_TRUE(d.reached[i].isApprox(s.reached[i], 1e-6)) << i;
  }
  for (const std::string& p : {one, two}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace shelfplan::precondition
