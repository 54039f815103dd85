#pragma once
// Platt recalibration of a model's probabilities, p' = sigmoid(scale * logit(p) + offset), and
// its fit on observed outcomes. The learned precondition model is trained on uniformly drawn
// parameters; the actions a planner chooses are a different population (subgoals towards the
// goal, contacts the search prefers), on which it was underconfident: of the HFVC actions `ours`
// executed on the 100-task suite, those predicted 0.6-0.7 were satisfied 84 % of the time
// (docs/planning.md, 2026-12-23). `shelfplan calibrate` fits scale and offset on the run records
// of a calibration suite; `--p-calibration` applies them.
#include <string>
#include <vector>

namespace shelfplan {

struct ProbabilityCalibration {
  double scale = 1, offset = 0;  // identity by default
  bool identity() const { return scale == 1 && offset == 0; }
  double operator()(double p) const;
};

enum class CalibrationStatus { kOk, kTooFewSamples, kOneOutcomeOnly, kNotConverged };
const char* to_string(CalibrationStatus s);  // "ok", "too_few_samples", ...

struct CalibrationFitOptions {
  int min_samples = 20;  // fewer outcomes give no fit
  int max_iterations = 100;
  double tolerance = 1e-10;  // on the Newton step
  // A weak Gaussian prior towards the identity (scale 1, offset 0), in log-loss units per
  // sample: keeps the fit finite when the outcomes separate perfectly.
  double prior_weight = 1e-3;
};

struct CalibrationFit {
  CalibrationStatus status = CalibrationStatus::kOk;
  std::string message;
  ProbabilityCalibration calibration;
  int samples = 0, positives = 0;
  double log_loss_before = 0, log_loss_after = 0;  // mean negative log-likelihood (nats)
  int iterations = 0;
  bool ok() const { return status == CalibrationStatus::kOk; }
};

// Maximum-likelihood scale and offset (Newton's method on the logistic log-likelihood in
// logit(p)) for outcomes y (true = satisfied) of actions predicted p.
CalibrationFit fit_calibration(const std::vector<double>& p, const std::vector<bool>& y,
                               const CalibrationFitOptions& options = {});

}  // namespace shelfplan
