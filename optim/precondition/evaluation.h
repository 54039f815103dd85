#pragma once
// Evaluation of a precondition model on held-out examples (no torch): accuracy, precision,
// recall at the model's threshold, calibration (ECE, reliability bins), threshold curves
// (TPR vs TNR, precision vs recall) and breakdowns by D.2 parameter type and near-wall/middle
// (the reference's figures 10 and 11); for dyn, the ADD of the predicted reached pose against the
// subgoal's (figure 12 vs 9).
#include <map>
#include <string>
#include <vector>

#include "optim/precondition/precondition_model.h"
#include "optim/precondition/training_set.h"

namespace shelfplan::precondition {

struct ScoredExample {
  double p = 0;
  bool label = false;
  std::string type;
  bool near_wall = false;
  std::string outcome;  // TrainingExample::outcome
  // dyn, positives only: ADD of the predicted reached pose and of the subgoal to the reached pose.
  double add_predicted = -1, add_subgoal = -1;
};

struct BinaryMetrics {
  size_t examples = 0, positives = 0, tp = 0, fp = 0, tn = 0, fn = 0;
  double accuracy = 0, precision = 0, recall = 0, tnr = 0;
};
BinaryMetrics binary_metrics(const std::vector<ScoredExample>& xs, double threshold);

// The metrics as they would read on data with `prevalence` positives instead of the sample's own
// rate r (the reference's data had about 47 % satisfied, ours about 21 %, and precision moves
// with the balance, recall and TNR do not): positives weigh prevalence / r, negatives
// (1 - prevalence) / (1 - r), and the threshold is the Bayes rule's for the model's calibrated p
// under that prior shift, p / (1 - p) >= w0 / w1, i.e. p >= w0 / (w0 + w1).
struct ReweightedMetrics {
  double prevalence = 0, threshold = 0;
  double accuracy = 0, precision = 0, recall = 0, tnr = 0;
};
// Precondition: 0 < prevalence < 1 and `xs` has positives and negatives.
ReweightedMetrics reweighted_metrics(const std::vector<ScoredExample>& xs, double prevalence);

// Area under the TPR-vs-FPR curve: the probability that a random positive scores above a random
// negative, ties counting half (0 without both classes).
double roc_auc(const std::vector<ScoredExample>& xs);

struct ReliabilityBin {
  double lo = 0, hi = 0, mean_p = 0, positive_rate = 0;
  size_t count = 0;
};
// Expected calibration error over equal-width bins of p: sum_b (n_b / n) |mean_p - rate|.
double expected_calibration_error(const std::vector<ScoredExample>& xs, int bins,
                                  std::vector<ReliabilityBin>* out = nullptr);

struct CurvePoint {
  double threshold = 0, tpr = 0, tnr = 0, precision = 0, recall = 0;
};
std::vector<CurvePoint> threshold_curve(const std::vector<ScoredExample>& xs, int steps = 101);

struct Evaluation {
  double threshold = 0.5;
  BinaryMetrics overall;
  double ece = 0;
  double brier = 0;
  double auc = 0;  // area under the TPR-vs-FPR curve
  std::vector<ReliabilityBin> reliability;
  std::vector<CurvePoint> curve;
  std::map<std::string, BinaryMetrics> by_type, by_region;  // region: near_wall / middle
  // By how the execution ended: only `completed` has positives, so for the others the figure
  // that matters is the TNR (1 - TNR = the share the model calls satisfied).
  std::map<std::string, BinaryMetrics> by_outcome;
  // dyn only (positives): mean ADD in metres, and how many examples they average.
  double add_predicted_m = -1, add_subgoal_m = -1;
  size_t add_examples = 0;
};
Evaluation evaluate(const std::vector<ScoredExample>& xs, double threshold);

// Scores every example of `set` through the model's batched API (one call per scene).
// Returns false with a message if a call fails.
bool score_set(const PreconditionModel& model, const TrainingSet& set,
               std::vector<ScoredExample>* out, std::string* message);

}  // namespace shelfplan::precondition
