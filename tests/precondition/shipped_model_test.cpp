// The shipped model (the default of every --model option) loads, fits the size budget and scores.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "optim/precondition/precondition_model.h"
#include "tests/precondition/synthetic_set.h"

namespace shelfplan::precondition {
namespace {

TEST(ShippedModel, LoadsAndScores) {
  const std::string path = default_model_path();
  PreconditionModel model;
  const ModelResult r = model.load(path);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LE(std::filesystem::file_size(path), 20u << 20);
  EXPECT_EQ(model.info().variant, ModelVariant::kFull);
  EXPECT_EQ(model.info().sizes, ModelSizes{});  // trained with the documented defaults
  const TrainingSet set = testing::synthetic_set(1, 8, 3);
  std::vector<HfvcParameter> params;
  for (const TrainingExample& e : set.examples) params.push_back(e.param);
  const ScoreResult s = model.score(set.scenes[0].state, params);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(s.p.size(), params.size());
  for (double p : s.p) EXPECT_TRUE(p >= 0 && p <= 1) << p;
}

}  // namespace
}  // namespace shelfplan::precondition
