#pragma once
// Random feasible strictly convex QPs with a known optimum, built backwards from the KKT
// conditions: choose x*, the active set and the multipliers first (y > 0 on active upper sides,
// y < 0 on active lower sides, any sign on equalities, 0 on inactive rows), then place l, u, lb,
// ub around Ax* and x* accordingly and set q = −(Px* + Aᵀy + z). P = BᵀB + μI with μ ≥ 0.2, so
// x* is the unique optimum and f* = ½x*ᵀPx* + qᵀx*. Rows and bounds mix every kind the format
// has: equalities, one- and two-sided inequalities (active and inactive), fixed variables,
// active and inactive bounds, free variables.
#include <Eigen/Core>

#include <random>

#include "optim/quadratic_program.h"

namespace shelfplan::testing {

struct KnownOptimumQp {
  QpData data;
  Eigen::VectorXd x_star, y_star, z_star;
  double f_star = 0;
};

inline KnownOptimumQp make_known_optimum_qp(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.2, 2);
  std::uniform_int_distribution<int> dim(2, 12), kind(0, 5);
  auto rnd = [&](double lo, double hi) { return lo + (hi - lo) * 0.5 * (u(rng) + 1); };
  const int n = dim(rng);
  const int m = std::uniform_int_distribution<int>(0, n + 3)(rng);
  KnownOptimumQp k;
  QpData& d = k.data;
  d.name = "known_optimum_" + std::to_string(seed);
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = u(rng);
  d.P = B.transpose() * B + rnd(0.2, 1.0) * Eigen::MatrixXd::Identity(n, n);
  k.x_star.resize(n);
  for (int j = 0; j < n; ++j) k.x_star(j) = 3 * u(rng);
  d.A.resize(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) d.A(i, j) = u(rng);
  d.l.resize(m);
  d.u.resize(m);
  k.y_star = Eigen::VectorXd::Zero(m);
  // Keep the active constraints (rows and bounds) at most n - 1 so that they stay linearly
  // independent for random data (LICQ): the multipliers are then unique too.
  int active = 0;
  const Eigen::VectorXd ax = d.A * k.x_star;
  for (int i = 0; i < m; ++i) {
    const int t = active < n - 1 ? kind(rng) : 4 + kind(rng) % 2;
    const double v = ax(i);
    switch (t) {
      case 0:  // equality, multiplier of either sign
        d.l(i) = d.u(i) = v;
        k.y_star(i) = u(rng);
        ++active;
        break;
      case 1:  // active upper side of a range
        d.l(i) = v - rnd(0.5, 3);
        d.u(i) = v;
        k.y_star(i) = pos(rng);
        ++active;
        break;
      case 2:  // active one-sided lower row
        d.l(i) = v;
        d.u(i) = kInf;
        k.y_star(i) = -pos(rng);
        ++active;
        break;
      case 3:  // active one-sided upper row
        d.l(i) = -kInf;
        d.u(i) = v;
        k.y_star(i) = pos(rng);
        ++active;
        break;
      case 4:  // inactive range
        d.l(i) = v - rnd(0.1, 2);
        d.u(i) = v + rnd(0.1, 2);
        break;
      default:  // inactive one-sided
        d.l(i) = v - rnd(0.1, 2);
        d.u(i) = kInf;
        break;
    }
  }
  d.lb = Eigen::VectorXd::Constant(n, -kInf);
  d.ub = Eigen::VectorXd::Constant(n, kInf);
  k.z_star = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    const double x = k.x_star(j);
    const int t = active < n - 1 ? kind(rng) : 4 + kind(rng) % 2;
    switch (t) {
      case 0:  // fixed variable (lb = ub)
        d.lb(j) = d.ub(j) = x;
        k.z_star(j) = u(rng);
        ++active;
        break;
      case 1:  // at its lower bound
        d.lb(j) = x;
        d.ub(j) = x + rnd(0.5, 3);
        k.z_star(j) = -pos(rng);
        ++active;
        break;
      case 2:  // at its upper bound
        d.ub(j) = x;
        k.z_star(j) = pos(rng);
        ++active;
        break;
      case 3:  // inactive box
        d.lb(j) = x - rnd(0.1, 2);
        d.ub(j) = x + rnd(0.1, 2);
        break;
      case 4:  // inactive lower bound only
        d.lb(j) = x - rnd(0.1, 2);
        break;
      default:  // free
        break;
    }
  }
  d.q = -(d.P * k.x_star + d.A.transpose() * k.y_star + k.z_star);
  k.f_star = 0.5 * k.x_star.dot(d.P * k.x_star) + d.q.dot(k.x_star);
  return k;
}

}  // namespace shelfplan::testing
