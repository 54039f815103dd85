// The Platt fit recovers the scale and offset that generated the outcomes, keeps a calibrated
// model as it is, and refuses data it cannot fit with a status, not a number.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/planner/probability_calibration.h"

namespace shelfplan {
namespace {

// Outcomes drawn with probability sigmoid(a * logit(p) + b) for p uniform in (0.02, 0.98).
void draw(double a, double b, int n, std::vector<double>* p, std::vector<bool>* y) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  const ProbabilityCalibration truth{a, b};
  for (int i = 0; i < n; ++i) {
    p->push_back(u(rng));
    y->push_back(std::bernoulli_distribution(truth(p->back()))(rng));
  }
}

TEST(ProbabilityCalibration, IdentityLeavesPAndTheMapIsMonotone) {
  const ProbabilityCalibration id;
  EXPECT_TRUE(id.identity());
  EXPECT_DOUBLE_EQ(id(0.37), 0.37);
  const ProbabilityCalibration c{0.8, 0.6};
  EXPECT_GT(c(0.5), 0.5);  // a positive offset raises every p
  for (double p = 0.05; p < 0.95; p += 0.1) EXPECT_LT(c(p), c(p + 0.05));
  EXPECT_TRUE(std::isfinite(c(0.0)) && std::isfinite(c(1.0)));
}

// The fit on 20,000 outcomes drawn with scale a and offset b.
CalibrationFit fit_drawn(double a, double b) {
  std::vector<double> p;
  std::vector<bool> y;
  draw(a, b, 20000, &p, &y);
  return fit_calibration(p, y);
}

TEST(ProbabilityCalibration, FitRecoversTheGeneratingScaleAndOffset) {
  const CalibrationFit fit = fit_drawn(0.8, 0.6);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_NEAR(fit.calibration.scale, 0.8, 0.05);
  EXPECT_NEAR(fit.calibration.offset, 0.6, 0.05);
  EXPECT_LT(fit.log_loss_after, fit.log_loss_before);
}

TEST(ProbabilityCalibration, AlreadyCalibratedStaysNearTheIdentity) {
  const CalibrationFit fit = fit_drawn(1.0, 0.0);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_NEAR(fit.calibration.scale, 1.0, 0.05);
  EXPECT_NEAR(fit.calibration.offset, 0.0, 0.05);
  EXPECT_NEAR(fit.log_loss_after, fit.log_loss_before, 1e-3);
}

TEST(ProbabilityCalibration, TooFewOrOneSidedOutcomesAreStatuses) {
  EXPECT_EQ(fit_calibration({0.2, 0.4}, {true, false}).status, CalibrationStatus::kTooFewSamples);
  const std::vector<double> p(50, 0.3);
  EXPECT_EQ(fit_calibration(p, std::vector<bool>(50, true)).status,
            CalibrationStatus::kOneOutcomeOnly);
  // Perfectly separated outcomes: the prior keeps the fit finite.
  std::vector<double> q;
  std::vector<bool> y;
  for (int i = 0; i < 40; ++i) {
    q.push_back(i < 20 ? 0.2 : 0.6);
    y.push_back(i >= 20);
  }
  const CalibrationFit fit = fit_calibration(q, y);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_TRUE(std::isfinite(fit.calibration.scale) && std::isfinite(fit.calibration.offset));
  EXPECT_LT(fit.calibration(0.2), 0.5);
  EXPECT_GT(fit.calibration(0.6), 0.5);
}

}  // namespace
}  // namespace shelfplan
