// label-noise's statistics (engine/data/label_repeatability.h) on labels worked out by hand.
#include <gtest/gtest.h>

#include "engine/data/label_repeatability.h"

namespace shelfplan {
namespace {

// Four executions, R = 2 repeats each:
//   first 1, repeats 1 1  (q = 1)
//   first 1, repeats 0 1  (q = 0.5)
//   first 0, repeats 1 0  (q = 0.5)
//   first 0, repeats 0 0  (q = 0)
TEST(LabelRepeatability, HandCountedFlipsOracleAndIrreducibleError) {
  const std::vector<bool> first = {true, true, false, false};
  const std::vector<int> rs = {2, 1, 1, 0};
  const RepeatabilitySegment s = repeatability_segment("all", first, rs, 2);
  EXPECT_EQ(s.executions, 4u);
  EXPECT_EQ(s.first_satisfied, 2u);
  EXPECT_EQ(s.mixed, 2u);
  EXPECT_DOUBLE_EQ(s.flip_given_satisfied, 1.0 / 4);    // 1 of the 4 repeats of positives
  EXPECT_DOUBLE_EQ(s.flip_given_unsatisfied, 1.0 / 4);  // 1 of the 4 repeats of negatives
  // s(m - s) / (m(m - 1)) with m = 3: 0, 2/6, 2/6, 0.
  EXPECT_DOUBLE_EQ(s.pq, (2.0 / 6 + 2.0 / 6) / 4);
  // q of positives {1, 0.5} against negatives {0.5, 0}: wins 1 + 1 + 0.5 (tie) + 1 of 4.
  EXPECT_DOUBLE_EQ(s.auc, 3.5 / 4);
  ASSERT_EQ(s.oracle.size(), 2u);
  // k = 1: predicts rows 0-2 satisfied: tp 2, fp 1, fn 0.
  EXPECT_DOUBLE_EQ(s.oracle[0].precision, 2.0 / 3);
  EXPECT_DOUBLE_EQ(s.oracle[0].recall, 1.0);
  EXPECT_DOUBLE_EQ(s.oracle[0].accuracy, 3.0 / 4);
  // k = 2: only row 0: tp 1, fp 0, fn 1.
  EXPECT_DOUBLE_EQ(s.oracle[1].precision, 1.0);
  EXPECT_DOUBLE_EQ(s.oracle[1].recall, 0.5);
  EXPECT_DOUBLE_EQ(s.oracle[1].accuracy, 3.0 / 4);
}

// Labels that never change: no flips, no irreducible error, a perfect oracle.
TEST(LabelRepeatability, DeterministicLabelsGiveAPerfectOracle) {
  Dataset d;
  d.scenes.resize(1);
  d.scenes[0].object = "sugar_box";
  for (int i = 0; i < 6; ++i) {
    ExecutionRecord e;
    e.skill = i == 5 ? "pick_place" : "hfvc";
    e.type = i % 2 ? "top_slide" : "side_push";
    e.label = i < 3;
    e.repeat_labels.assign(3, e.label);
    d.executions.push_back(e);
  }
  LabelRepeatabilityBuilder b;
  std::string error;
  ASSERT_TRUE(b.add(d, &error)) << error;
  const LabelRepeatability r = b.finish();
  EXPECT_EQ(r.repeats, 3);
  ASSERT_EQ(r.panels.front().first, "all");
  const RepeatabilitySegment& all = r.panels.front().second.at(0);
  EXPECT_EQ(all.executions, 5u) << "the pick-and-place execution is not HFVC";
  EXPECT_EQ(all.mixed, 0u);
  EXPECT_EQ(all.pq, 0);
  EXPECT_EQ(all.auc, 1);
  for (const OraclePoint& o : all.oracle) {
    EXPECT_EQ(o.precision, 1);
    EXPECT_EQ(o.recall, 1);
  }
  EXPECT_NE(label_repeatability_table(r).find("side_push"), std::string::npos);
}

TEST(LabelRepeatability, DataWithoutRepeatsOrWithAnotherCountIsRefused) {
  Dataset d;
  d.scenes.resize(1);
  ExecutionRecord e;
  e.skill = "hfvc";
  d.executions.push_back(e);
  LabelRepeatabilityBuilder b;
  std::string error;
  EXPECT_FALSE(b.add(d, &error));
  EXPECT_NE(error.find("--repeats"), std::string::npos) << error;
  d.executions[0].repeat_labels = {1, 0};
  ASSERT_TRUE(b.add(d, &error)) << error;
  d.executions[0].repeat_labels = {1, 0, 1};
  EXPECT_FALSE(b.add(d, &error));
  EXPECT_NE(error.find("3 repeats"), std::string::npos) << error;
}

}  // namespace
}  // namespace shelfplan
