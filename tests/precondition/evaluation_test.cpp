// eval-model's metrics (optim/precondition/evaluation.h) on examples counted by hand.
#include <gtest/gtest.h>

#include "optim/precondition/evaluation.h"

namespace shelfplan::precondition {
namespace {

std::vector<ScoredExample> examples(const std::vector<std::pair<double, bool>>& v) {
  std::vector<ScoredExample> out;
  for (const auto& [p, label] : v) {
    ScoredExample x;
    x.p = p;
    x.label = label;
    x.type = "top_slide";
    out.push_back(x);
  }
  return out;
}

// p:      0.9 0.8 0.6 0.4 0.3 0.2 0.1 0.05
// label:   1   1   0   1   0   0   0   0
std::vector<ScoredExample> hand_counted() {
  return examples({{0.9, true},
                   {0.8, true},
                   {0.6, false},
                   {0.4, true},
                   {0.3, false},
                   {0.2, false},
                   {0.1, false},
                   {0.05, false}});
}

TEST(PreconditionEvaluation, HandCountedMetricsCalibrationAndAuc) {
  const auto xs = hand_counted();
  const BinaryMetrics m = binary_metrics(xs, 0.5);
  EXPECT_EQ(m.tp, 2u);
  EXPECT_EQ(m.fp, 1u);
  EXPECT_EQ(m.fn, 1u);
  EXPECT_EQ(m.tn, 4u);
  EXPECT_DOUBLE_EQ(m.accuracy, 6.0 / 8);
  EXPECT_DOUBLE_EQ(m.precision, 2.0 / 3);
  EXPECT_DOUBLE_EQ(m.recall, 2.0 / 3);
  EXPECT_DOUBLE_EQ(m.tnr, 4.0 / 5);
  const Evaluation e = evaluate(xs, 0.5);
  // Of the 3 x 5 positive-negative pairs only (0.4, 0.6) is ordered wrongly.
  EXPECT_NEAR(e.auc, 14.0 / 15, 1e-9);
  // Two bins: [0, 0.5) has p 0.4 0.3 0.2 0.1 0.05 (mean 0.21, rate 1/5); [0.5, 1) has 0.9 0.8
  // 0.6 (mean 0.7667, rate 2/3).
  const double ece = expected_calibration_error(xs, 2);
  EXPECT_NEAR(ece, 5.0 / 8 * std::abs(0.21 - 0.2) + 3.0 / 8 * std::abs(2.3 / 3 - 2.0 / 3), 1e-9);
}

// Reweighted to the sample's own balance nothing changes but the threshold, which is 0.5;
// reweighted to more positives the threshold falls and precision rises, as the counts say.
TEST(PreconditionEvaluation, ReweightingToAnotherBalance) {
  const auto xs = hand_counted();
  const ReweightedMetrics same = reweighted_metrics(xs, 3.0 / 8);
  EXPECT_NEAR(same.threshold, 0.5, 1e-12);
  EXPECT_NEAR(same.precision, 2.0 / 3, 1e-12);
  EXPECT_NEAR(same.accuracy, 6.0 / 8, 1e-12);
  // Half positives: w1 = 0.5 / (3/8) = 4/3, w0 = 0.5 / (5/8) = 4/5, threshold 0.8 / (0.8 + 4/3)
  // = 0.375: predicted 0.9 0.8 0.6 0.4 -> tp 3, fp 1; precision 4 / (4 + 0.8), recall 1,
  // tnr 4/5, accuracy 0.5 * 1 + 0.5 * 0.8.
  const ReweightedMetrics half = reweighted_metrics(xs, 0.5);
  EXPECT_NEAR(half.threshold, 0.375, 1e-12);
  EXPECT_NEAR(half.recall, 1.0, 1e-12);
  EXPECT_NEAR(half.tnr, 0.8, 1e-12);
  EXPECT_NEAR(half.precision, 4.0 / 4.8, 1e-12);
  EXPECT_NEAR(half.accuracy, 0.9, 1e-12);
}

// The outcome table splits the examples by how their runs ended: here the completed ones keep
// the positives, and the model's one false positive (p 0.6) is the no-approach run it missed.
TEST(PreconditionEvaluation, BreakdownByOutcome) {
  auto xs = hand_counted();
  const char* outcomes[] = {"completed",
                            "completed",
                            "no_approach",
                            "completed",
                            "fault: robot_shelf_collision",
                            "no_approach",
                            "completed",
                            "fault: robot_shelf_collision"};
  for (size_t i = 0; i < xs.size(); ++i) xs[i].outcome = outcomes[i];
  const Evaluation e = evaluate(xs, 0.5);
  ASSERT_EQ(e.by_outcome.size(), 3u);
  const BinaryMetrics& completed = e.by_outcome.at("completed");
  EXPECT_EQ(completed.examples, 4u);
  EXPECT_EQ(completed.positives, 3u);
  EXPECT_EQ(completed.tp, 2u);
  EXPECT_EQ(completed.fn, 1u);
  EXPECT_EQ(completed.tn, 1u);
  const BinaryMetrics& no_approach = e.by_outcome.at("no_approach");
  EXPECT_EQ(no_approach.examples, 2u);
  EXPECT_EQ(no_approach.fp, 1u);
  EXPECT_DOUBLE_EQ(no_approach.tnr, 0.5);
  EXPECT_DOUBLE_EQ(e.by_outcome.at("fault: robot_shelf_collision").tnr, 1.0);
  // Examples without an outcome (tests building sets by hand) add no row.
  EXPECT_TRUE(evaluate(hand_counted(), 0.5).by_outcome.empty());
}

}  // namespace
}  // namespace shelfplan::precondition
