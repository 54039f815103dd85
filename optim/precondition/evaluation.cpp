#include "optim/precondition/evaluation.h"

#include <algorithm>
#include <cmath>

namespace shelfplan::precondition {
namespace {

double ratio(size_t a, size_t b) {
  return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
}

}  // namespace

BinaryMetrics binary_metrics(const std::vector<ScoredExample>& xs, double threshold) {
  BinaryMetrics m;
  for (const ScoredExample& x : xs) {
    const bool yes = x.p >= threshold;
    m.tp += yes && x.label;
    m.fp += yes && !x.label;
    m.tn += !yes && !x.label;
    m.fn += !yes && x.label;
  }
  m.examples = xs.size();
  m.positives = m.tp + m.fn;
  m.accuracy = ratio(m.tp + m.tn, m.examples);
  m.precision = ratio(m.tp, m.tp + m.fp);
  m.recall = ratio(m.tp, m.tp + m.fn);
  m.tnr = ratio(m.tn, m.tn + m.fp);
  return m;
}

ReweightedMetrics reweighted_metrics(const std::vector<ScoredExample>& xs, double prevalence) {
  size_t positives = 0;
  for (const ScoredExample& x : xs) positives += x.label;
  const double rate = ratio(positives, xs.size());
  const double w1 = prevalence / rate, w0 = (1 - prevalence) / (1 - rate);
  ReweightedMetrics r;
  r.prevalence = prevalence;
  r.threshold = w0 / (w0 + w1);
  const BinaryMetrics m = binary_metrics(xs, r.threshold);
  r.recall = m.recall;
  r.tnr = m.tnr;
  r.precision = w1 * m.tp + w0 * m.fp > 0 ? w1 * m.tp / (w1 * m.tp + w0 * m.fp) : 0;
  r.accuracy = prevalence * m.recall + (1 - prevalence) * m.tnr;
  return r;
}

double expected_calibration_error(const std::vector<ScoredExample>& xs, int bins,
                                  std::vector<ReliabilityBin>* out) {
  std::vector<ReliabilityBin> b(bins);
  for (int i = 0; i < bins; ++i) b[i].lo = double(i) / bins, b[i].hi = double(i + 1) / bins;
  for (const ScoredExample& x : xs) {
    const int i = std::clamp(static_cast<int>(x.p * bins), 0, bins - 1);
    b[i].count++;
    b[i].mean_p += x.p;
    b[i].positive_rate += x.label;
  }
  double ece = 0;
  for (ReliabilityBin& r : b) {
    if (!r.count) continue;
    r.mean_p /= r.count;
    r.positive_rate /= r.count;
    ece += ratio(r.count, xs.size()) * std::abs(r.mean_p - r.positive_rate);
  }
  if (out) *out = b;
  return ece;
}

std::vector<CurvePoint> threshold_curve(const std::vector<ScoredExample>& xs, int steps) {
  std::vector<CurvePoint> c;
  for (int k = 0; k < steps; ++k) {
    const double t = double(k) / (steps - 1);
    const BinaryMetrics m = binary_metrics(xs, t);
    // Precision is undefined with no predicted positive; report 1 (the usual PR-curve end).
    c.push_back({t, m.recall, m.tnr, m.tp + m.fp ? m.precision : 1.0, m.recall});
  }
  return c;
}

double roc_auc(const std::vector<ScoredExample>& xs) {
  // The probability that a random positive scores above a random negative (ties count half).
  std::vector<std::pair<double, bool>> s;
  for (const ScoredExample& x : xs) s.emplace_back(x.p, x.label);
  std::sort(s.begin(), s.end());
  double rank_sum = 0, pos = 0;
  for (size_t i = 0; i < s.size();) {
    size_t j = i;
    while (j < s.size() && s[j].first == s[i].first) ++j;
    const double mid = 0.5 * double(i + j + 1);  // 1-based mean rank of the tie group
    for (size_t k = i; k < j; ++k)
      if (s[k].second) rank_sum += mid, pos += 1;
    i = j;
  }
  const double neg = double(s.size()) - pos;
  return pos > 0 && neg > 0 ? (rank_sum - pos * (pos + 1) / 2) / (pos * neg) : 0;
}

Evaluation evaluate(const std::vector<ScoredExample>& xs, double threshold) {
  Evaluation e;
  e.threshold = threshold;
  e.overall = binary_metrics(xs, threshold);
  e.ece = expected_calibration_error(xs, 10, &e.reliability);
  e.curve = threshold_curve(xs);
  for (const ScoredExample& x : xs) e.brier += (x.p - x.label) * (x.p - x.label);
  e.brier /= std::max<size_t>(1, xs.size());
  e.auc = roc_auc(xs);
  std::map<std::string, std::vector<ScoredExample>> types, regions, outcomes;
  double add_p = 0, add_s = 0;
  for (const ScoredExample& x : xs) {
    types[x.type].push_back(x);
    regions[x.near_wall ? "near_wall" : "middle"].push_back(x);
    if (!x.outcome.empty()) outcomes[x.outcome].push_back(x);
    if (x.add_predicted >= 0) add_p += x.add_predicted, add_s += x.add_subgoal, e.add_examples++;
  }
  for (const auto& [k, v] : types) e.by_type[k] = binary_metrics(v, threshold);
  for (const auto& [k, v] : regions) e.by_region[k] = binary_metrics(v, threshold);
  for (const auto& [k, v] : outcomes) e.by_outcome[k] = binary_metrics(v, threshold);
  if (e.add_examples)
    e.add_predicted_m = add_p / e.add_examples, e.add_subgoal_m = add_s / e.add_examples;
  return e;
}

bool score_set(const PreconditionModel& model, const TrainingSet& set,
               std::vector<ScoredExample>* out, std::string* message) {
  out->assign(set.examples.size(), {});
  std::vector<std::vector<size_t>> groups(set.scenes.size());
  for (size_t i = 0; i < set.examples.size(); ++i) groups[set.examples[i].scene].push_back(i);
  for (size_t s = 0; s < set.scenes.size(); ++s) {
    if (groups[s].empty()) continue;
    const TrainingScene& scene = set.scenes[s];
    std::vector<HfvcParameter> params;
    for (size_t i : groups[s]) params.push_back(set.examples[i].param);
    const ScoreResult r = model.score(scene.state, params);
    if (!r.ok()) {
      *message = scene.source + ": " + r.message;
      return false;
    }
    // Model points for ADD: the object's observed points in its (perceived) frame.
    std::vector<Eigen::Vector3d> model_points;
    if (!r.reached.empty()) {
      const Pose inv = scene.state.object_pose.inverse();
      const size_t step = std::max<size_t>(1, scene.state.object_points.size() / 256);
      for (size_t k = 0; k < scene.state.object_points.size(); k += step)
        model_points.push_back(inv * scene.state.object_points[k].cast<double>());
    }
    for (size_t k = 0; k < groups[s].size(); ++k) {
      const TrainingExample& ex = set.examples[groups[s][k]];
      ScoredExample& x = (*out)[groups[s][k]];
      x.p = r.p[k];
      x.label = ex.label;
      x.type = ex.type;
      x.near_wall = scene.near_wall;
      x.outcome = ex.outcome;
      if (!r.reached.empty() && ex.label) {
        x.add_predicted = add_distance(r.reached[k], ex.reached, model_points);
        x.add_subgoal = add_distance(ex.param.subgoal, ex.reached, model_points);
      }
    }
  }
  return true;
}

}  // namespace shelfplan::precondition
