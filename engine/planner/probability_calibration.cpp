#include "engine/planner/probability_calibration.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {
namespace {

// The model's p is a sigmoid output in (0, 1); clamped so that 0 and 1 keep finite logits.
double logit(double p) {
  const double q = std::clamp(p, 1e-6, 1 - 1e-6);
  return std::log(q / (1 - q));
}

double sigmoid(double z) { return 1 / (1 + std::exp(-z)); }

double mean_log_loss(const std::vector<double>& p, const std::vector<bool>& y,
                     const ProbabilityCalibration& c) {
  double sum = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double q = std::clamp(c(p[i]), 1e-12, 1 - 1e-12);
    sum -= y[i] ? std::log(q) : std::log(1 - q);
  }
  return p.empty() ? 0 : sum / static_cast<double>(p.size());
}

}  // namespace

double ProbabilityCalibration::operator()(double p) const {
  if (identity()) return p;
  return sigmoid(scale * logit(p) + offset);
}

const char* to_string(CalibrationStatus s) {
  switch (s) {
    case CalibrationStatus::kOk:
      return "ok";
    case CalibrationStatus::kTooFewSamples:
      return "too_few_samples";
    case CalibrationStatus::kOneOutcomeOnly:
      return "one_outcome_only";
    case CalibrationStatus::kNotConverged:
      return "not_converged";
  }
  return "?";
}

CalibrationFit fit_calibration(const std::vector<double>& p, const std::vector<bool>& y,
                               const CalibrationFitOptions& o) {
  CalibrationFit fit;
  fit.samples = static_cast<int>(std::min(p.size(), y.size()));
  for (int i = 0; i < fit.samples; ++i) fit.positives += y[static_cast<size_t>(i)];
  fit.log_loss_before = mean_log_loss(p, y, {});
  fit.log_loss_after = fit.log_loss_before;
  if (fit.samples < o.min_samples) {
    fit.status = CalibrationStatus::kTooFewSamples;
    fit.message = std::to_string(fit.samples) + " outcomes, at least " +
                  std::to_string(o.min_samples) + " needed";
    return fit;
  }
  if (fit.positives == 0 || fit.positives == fit.samples) {
    fit.status = CalibrationStatus::kOneOutcomeOnly;
    fit.message = "every outcome is " + std::string(fit.positives ? "satisfied" : "unsatisfied");
    return fit;
  }
  // Newton on the penalised negative log-likelihood in w = (scale, offset), features (logit p, 1).
  const double n = fit.samples, lambda = o.prior_weight * n;
  double a = 1, b = 0;
  for (fit.iterations = 1; fit.iterations <= o.max_iterations; ++fit.iterations) {
    double ga = lambda * (a - 1), gb = lambda * b;  // gradient
    double haa = lambda, hab = 0, hbb = lambda;     // Hessian
    for (int i = 0; i < fit.samples; ++i) {
      const double x = logit(p[static_cast<size_t>(i)]);
      const double q = sigmoid(a * x + b);
      const double r = q - (y[static_cast<size_t>(i)] ? 1.0 : 0.0), w = q * (1 - q);
      ga += r * x;
      gb += r;
      haa += w * x * x;
      hab += w * x;
      hbb += w;
    }
    const double det = haa * hbb - hab * hab;
    const double da = (hbb * ga - hab * gb) / det, db = (haa * gb - hab * ga) / det;
    a -= da;
    b -= db;
    if (std::abs(da) + std::abs(db) < o.tolerance) break;
  }
  if (fit.iterations > o.max_iterations || !std::isfinite(a) || !std::isfinite(b)) {
    fit.status = CalibrationStatus::kNotConverged;
    fit.message =
        "Newton's method did not converge in " + std::to_string(o.max_iterations) + " iterations";
    return fit;
  }
  fit.calibration = {a, b};
  fit.log_loss_after = mean_log_loss(p, y, fit.calibration);
  return fit;
}

}  // namespace shelfplan
