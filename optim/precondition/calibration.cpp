// Platt scaling (no torch): Newton's method on two parameters.
#include <cmath>

#include "optim/precondition/trainer.h"

namespace shelfplan::precondition {

void fit_platt(const std::vector<double>& logits, const std::vector<bool>& labels, double* a,
               double* b) {
  *a = 1.0;
  *b = 0.0;
  if (logits.empty()) return;
  // Platt's smoothed targets keep the optimum finite on separable data.
  double pos = 0;
  for (bool y : labels) pos += y;
  const double neg = static_cast<double>(labels.size()) - pos;
  const double t_pos = (pos + 1) / (pos + 2), t_neg = 1 / (neg + 2);
  double A = 1.0, B = 0.0;
  for (int it = 0; it < 100; ++it) {
    double g0 = 0, g1 = 0, h00 = 1e-9, h01 = 0, h11 = 1e-9;
    for (size_t i = 0; i < logits.size(); ++i) {
      const double z = A * logits[i] + B;
      const double p = 1 / (1 + std::exp(-z));
      const double r = p - (labels[i] ? t_pos : t_neg);
      const double w = p * (1 - p);
      g0 += r * logits[i];
      g1 += r;
      h00 += w * logits[i] * logits[i];
      h01 += w * logits[i];
      h11 += w;
    }
    const double det = h00 * h11 - h01 * h01;
    if (!(std::abs(det) > 1e-18)) break;
    const double dA = (h11 * g0 - h01 * g1) / det, dB = (h00 * g1 - h01 * g0) / det;
    A -= dA;
    B -= dB;
    if (std::abs(dA) + std::abs(dB) < 1e-10) break;
  }
  if (std::isfinite(A) && std::isfinite(B) && A > 0) *a = A, *b = B;
}

}  // namespace shelfplan::precondition
