#include "optim/hfvc/force_direction.h"

#include <cmath>

namespace shelfplan {

ForceDirection compute_force_direction(const Vector6d& v_h, const Vector6d& n_h,
                                       double parallel_tolerance) {
  ForceDirection out;
  Vector6d basis[6];
  int count = 0;
  const double speed = v_h.norm();
  const Vector6d n = n_h.normalized();
  const Vector6d v_hat = speed > 1e-12 ? Vector6d(v_h / speed) : Vector6d::Zero();
  const Vector6d projected = n - n.dot(v_hat) * v_hat;
  // ‖projected‖ = sin(angle between n_h and the line of v_h).
  if (projected.norm() > std::sin(parallel_tolerance)) {
    basis[count++] = projected.normalized();
    out.n_f = 1;
  }
  if (speed > 1e-12) basis[count++] = v_hat;
  // Complete greedily with the unit axis that keeps most of its length after removing the
  // span so far: well conditioned and deterministic.
  bool used[6] = {false, false, false, false, false, false};
  while (count < 6) {
    int best = -1;
    double best_norm = -1;
    Vector6d best_r = Vector6d::Zero();
    for (int i = 0; i < 6; ++i) {
      if (used[i]) continue;
      Vector6d r = Vector6d::Unit(i);
      for (int k = 0; k < count; ++k) r -= basis[k].dot(r) * basis[k];
      if (r.norm() > best_norm) {
        best_norm = r.norm();
        best = i;
        best_r = r;
      }
    }
    used[best] = true;
    // Second pass of Gram–Schmidt for orthogonality to round-off.
    for (int k = 0; k < count; ++k) best_r -= basis[k].dot(best_r) * basis[k];
    basis[count++] = best_r.normalized();
  }
  for (int k = 0; k < 6; ++k) out.T.row(k) = basis[k].transpose();
  return out;
}

}  // namespace shelfplan
