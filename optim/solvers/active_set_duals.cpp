#include "optim/solvers/active_set_duals.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "optim/solver.h"

namespace shelfplan {
namespace {

enum class Kind { kRow, kBound, kCone };

// One candidate multiplier: its column in the stationarity system and where it goes.
struct Candidate {
  Kind kind;
  int index;
  double sign;  // +1: multiplier ≥ 0 in the benchmark convention, −1: ≤ 0, 0: free
};

bool near(double value, double bound, double tol) {
  return std::isfinite(bound) && std::abs(value - bound) <= tol * (1 + std::abs(bound));
}

}  // namespace

DualEstimate estimate_duals(const QuadraticProgram& qp, const Eigen::VectorXd& x,
                            double active_tol) {
  const int n = qp.num_variables(), m = qp.num_constraints();
  DualEstimate out;
  out.y = Eigen::VectorXd::Zero(m);
  out.z = Eigen::VectorXd::Zero(n);
  for (const SecondOrderCone& c : qp.cones())
    out.cone_duals.push_back(Eigen::VectorXd::Zero(c.G.rows() + 1));

  std::vector<Candidate> cand;
  std::vector<Eigen::VectorXd> cols;
  const Eigen::VectorXd Ax = qp.A() * x;
  for (int i = 0; i < m; ++i) {
    const double l = qp.l()(i), u = qp.u()(i);
    if (l == u) {
      cand.push_back({Kind::kRow, i, 0});
    } else if (near(Ax(i), u, active_tol)) {
      cand.push_back({Kind::kRow, i, 1});
    } else if (near(Ax(i), l, active_tol)) {
      cand.push_back({Kind::kRow, i, -1});
    } else {
      continue;
    }
    cols.push_back(qp.A().row(i).transpose());
  }
  for (int j = 0; j < n; ++j) {
    const double lb = qp.lb()(j), ub = qp.ub()(j);
    double sign;
    if (lb == ub)
      sign = 0;
    else if (near(x(j), ub, active_tol))
      sign = 1;
    else if (near(x(j), lb, active_tol))
      sign = -1;
    else
      continue;
    cand.push_back({Kind::kBound, j, sign});
    cols.push_back(Eigen::VectorXd::Unit(n, j));
  }
  // An active cone off its apex has the dual direction fixed by x: w = −s (Gx+h)/‖Gx+h‖,
  // s ≥ 0, entering the stationarity as −s (c − Gᵀ(Gx+h)/‖Gx+h‖).
  for (size_t k = 0; k < qp.cones().size(); ++k) {
    const SecondOrderCone& c = qp.cones()[k];
    const double t = c.c.dot(x) + c.d;
    const Eigen::VectorXd r = c.G * x + c.h;
    const double rn = r.norm();
    if (rn <= 0 || rn < t - active_tol * (1 + std::abs(t))) continue;
    cand.push_back({Kind::kCone, static_cast<int>(k), 1});
    cols.push_back(-(c.c - c.G.transpose() * r / rn));
  }
  if (cand.empty()) return out;

  const Eigen::VectorXd g = qp.P() * x + qp.q();
  // Least squares min ‖B v + g‖, dropping the most wrongly signed multiplier until the signs
  // agree (each pass removes one column, so this ends).
  std::vector<bool> keep(cand.size(), true);
  Eigen::VectorXd v_full = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cand.size()));
  for (size_t pass = 0; pass <= cand.size(); ++pass) {
    std::vector<int> idx;
    for (size_t k = 0; k < cand.size(); ++k)
      if (keep[k]) idx.push_back(static_cast<int>(k));
    v_full.setZero();
    if (idx.empty()) break;
    Eigen::MatrixXd B(n, static_cast<Eigen::Index>(idx.size()));
    for (size_t c = 0; c < idx.size(); ++c) B.col(static_cast<Eigen::Index>(c)) = cols[idx[c]];
    const Eigen::VectorXd v = B.completeOrthogonalDecomposition().solve(-g);
    int worst = -1;
    double worst_value = 0;
    for (size_t c = 0; c < idx.size(); ++c) {
      const double signed_value = cand[idx[c]].sign * v(static_cast<Eigen::Index>(c));
      v_full(idx[c]) = v(static_cast<Eigen::Index>(c));
      if (cand[idx[c]].sign != 0 && signed_value < worst_value) {
        worst_value = signed_value;
        worst = idx[c];
      }
    }
    if (worst < 0) break;
    keep[worst] = false;
  }
  for (size_t k = 0; k < cand.size(); ++k) {
    const double v = v_full(static_cast<Eigen::Index>(k));
    switch (cand[k].kind) {
      case Kind::kRow:
        out.y(cand[k].index) = v;
        break;
      case Kind::kBound:
        out.z(cand[k].index) = v;
        break;
      case Kind::kCone: {
        const SecondOrderCone& c = qp.cones()[cand[k].index];
        const Eigen::VectorXd r = c.G * x + c.h;
        Eigen::VectorXd& sw = out.cone_duals[cand[k].index];
        sw(0) = v;
        sw.tail(c.G.rows()) = -v * r / r.norm();
        break;
      }
    }
  }
  return out;
}

DualEstimate best_dual_estimate(const QuadraticProgram& qp, const Eigen::VectorXd& x,
                                double active_tol) {
  DualEstimate best = estimate_duals(qp, x, active_tol);
  auto score = [&](const DualEstimate& d) {
    const QpResiduals r = compute_residuals(qp, x, &d.y, &d.z, &d.cone_duals);
    return std::max(r.dual, r.gap);
  };
  double best_score = score(best);
  for (double tol : {1e-6, 1e-5, 1e-4}) {
    if (tol <= active_tol) continue;
    DualEstimate d = estimate_duals(qp, x, tol);
    const double sc = score(d);
    if (sc < best_score) {
      best_score = sc;
      best = std::move(d);
    }
  }
  return best;
}

}  // namespace shelfplan
