#include "optim/solvers/ipm_polish.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace shelfplan {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Eigen::VectorXd;

constexpr double kRegularisation = 1e-9;  // of the reduced KKT matrix (scaled problem)
constexpr int kRefinementSteps = 12;
constexpr int kRounds = 4;          // active-set corrections
constexpr double kSignTol = 1e-12;  // a multiplier this far on the wrong side is wrong
constexpr double kViolationTol = 1e-12;

// Per KKT row: 0 inactive, ±1 active at the upper / lower side, 2 equality; per variable: 0
// free, ±1 at its upper / lower bound.
struct ActiveSet {
  std::vector<int> row, bound;
};

ActiveSet guess_active_set(const IpmProblem& p, const VectorXd& s, const VectorXd& z) {
  ActiveSet a;
  a.row.assign(p.A.rows(), 0);
  a.bound.assign(p.s.q.size(), 0);
  for (Eigen::Index r = 0; r < p.A.rows(); ++r)
    if (p.eq[r]) a.row[r] = 2;
  std::vector<double> row_z(p.A.rows(), 0), bound_z(p.s.q.size(), 0);
  for (size_t k = 0; k < p.sides.size(); ++k) {
    const IpmSide& sd = p.sides[k];
    if (!(z(k) > s(k))) continue;
    double& best = sd.bound ? bound_z[sd.index] : row_z[sd.index];
    if (z(k) <= best) continue;  // both sides look active: keep the stronger
    best = z(k);
    (sd.bound ? a.bound[sd.index] : a.row[sd.index]) = static_cast<int>(sd.sigma);
  }
  return a;
}

// The equality-constrained QP on the active set `a`; false when the solve is not finite.
bool solve_on(const IpmProblem& p, const ActiveSet& a, PolishedPoint& out) {
  const ScaledQp& s = p.s;
  const int n = static_cast<int>(s.q.size()), mk = static_cast<int>(p.A.rows());
  std::vector<int> fpos(n, -1), rpos(mk, -1);
  int nf = 0, nr = 0;
  VectorXd x_fixed = VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    if (a.bound[j] == 0)
      fpos[j] = nf++;
    else
      x_fixed(j) = a.bound[j] > 0 ? s.ub(j) : s.lb(j);
  }
  VectorXd target = VectorXd::Zero(mk);
  for (int r = 0; r < mk; ++r) {
    if (a.row[r] == 0) continue;
    rpos[r] = nr++;
    target(r) = a.row[r] == 2 ? p.b(r) : (a.row[r] > 0 ? s.u(r) : s.l(r));
  }
  const int dim = nf + nr;
  if (dim == 0) {
    out.note = "empty system";
    return false;
  }
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j) {
    if (fpos[j] < 0) continue;
    for (SpMat::InnerIterator it(s.P, j); it; ++it) {
      const int i = fpos[it.row()];
      if (i >= 0) t.emplace_back(i, fpos[j], it.value());
    }
    for (SpMat::InnerIterator it(p.A, j); it; ++it)
      if (rpos[it.row()] >= 0) {
        t.emplace_back(fpos[j], nf + rpos[it.row()], it.value());
        t.emplace_back(nf + rpos[it.row()], fpos[j], it.value());
      }
    t.emplace_back(fpos[j], fpos[j], kRegularisation);
  }
  for (int r = 0; r < nr; ++r) t.emplace_back(nf + r, nf + r, -kRegularisation);
  SpMat K(dim, dim);
  K.setFromTriplets(t.begin(), t.end());
  // LU rather than LDLᵀ: on degenerate active sets (more active rows than free variables)
  // the quasi-definite pivots of a simplicial LDLᵀ came out exactly zero.
  K.makeCompressed();
  Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> ldlt;
  ldlt.compute(K);
  if (ldlt.info() != Eigen::Success) {
    out.note = "LU failed (" + std::to_string(nf) + " free, " + std::to_string(nr) + " rows)";
    return false;
  }

  // Full-size views of a reduced vector, for products with the unregularised system.
  auto expand = [&](const VectorXd& v, VectorXd& x, VectorXd& y) {
    x = x_fixed;
    for (int j = 0; j < n; ++j)
      if (fpos[j] >= 0) x(j) = v(fpos[j]);
    y = VectorXd::Zero(mk);
    for (int r = 0; r < mk; ++r)
      if (rpos[r] >= 0) y(r) = v(nf + rpos[r]);
  };
  // Residual of [P_FF A_RFᵀ; A_RF 0]·v = rhs, written on the full vectors: the fixed part of x
  // moves into the right-hand side by construction.
  auto residual = [&](const VectorXd& v) {
    VectorXd x, y;
    expand(v, x, y);
    const VectorXd stat = s.P * x + s.q + p.A.transpose() * y;
    const VectorXd prim = p.A * x - target;
    VectorXd r(dim);
    for (int j = 0; j < n; ++j)
      if (fpos[j] >= 0) r(fpos[j]) = -stat(j);
    for (int k = 0; k < mk; ++k)
      if (rpos[k] >= 0) r(nf + rpos[k]) = -prim(k);
    return r;
  };
  VectorXd v = VectorXd::Zero(dim);
  VectorXd res = residual(v);
  for (int step = 0; step <= kRefinementSteps; ++step) {
    const VectorXd next = v + ldlt.solve(res);
    if (!next.allFinite()) {
      out.note = "non-finite solve";
      return false;
    }
    const VectorXd next_res = residual(next);
    const bool better = next_res.lpNorm<Eigen::Infinity>() < res.lpNorm<Eigen::Infinity>();
    if (step > 0 && !better) break;
    v = next;
    res = next_res;
    if (res.lpNorm<Eigen::Infinity>() < 1e-15) break;
  }
  VectorXd y;
  expand(v, out.x, y);
  out.yk = y;
  const VectorXd stat = s.P * out.x + s.q + p.A.transpose() * out.yk;
  out.zb = VectorXd::Zero(n);
  for (int j = 0; j < n; ++j)
    if (a.bound[j] != 0) out.zb(j) = -stat(j);
  out.ok = out.x.allFinite() && out.yk.allFinite() && out.zb.allFinite();
  out.note = std::to_string(nf) + " free, " + std::to_string(nr) + " active rows, KKT residual " +
             std::to_string(res.lpNorm<Eigen::Infinity>());
  return out.ok;
}

// Drops active sides whose multiplier has the wrong sign and adds violated inactive ones.
bool correct(const IpmProblem& p, const PolishedPoint& pt, ActiveSet& a) {
  const ScaledQp& s = p.s;
  bool changed = false;
  const VectorXd Ax = p.A * pt.x;
  for (Eigen::Index r = 0; r < p.A.rows(); ++r) {
    if (a.row[r] == 2) continue;
    if (a.row[r] != 0 && a.row[r] * pt.yk(r) < -kSignTol) {
      a.row[r] = 0;
      changed = true;
    } else if (a.row[r] == 0 && Ax(r) > s.u(r) + kViolationTol) {
      a.row[r] = 1;
      changed = true;
    } else if (a.row[r] == 0 && Ax(r) < s.l(r) - kViolationTol) {
      a.row[r] = -1;
      changed = true;
    }
  }
  for (Eigen::Index j = 0; j < pt.x.size(); ++j) {
    if (s.lb(j) == s.ub(j)) continue;  // a fixed variable is an equality row
    if (a.bound[j] != 0 && a.bound[j] * pt.zb(j) < -kSignTol) {
      a.bound[j] = 0;
      changed = true;
    } else if (a.bound[j] == 0 && pt.x(j) > s.ub(j) + kViolationTol) {
      a.bound[j] = 1;
      changed = true;
    } else if (a.bound[j] == 0 && pt.x(j) < s.lb(j) - kViolationTol) {
      a.bound[j] = -1;
      changed = true;
    }
  }
  return changed;
}

}  // namespace

std::vector<PolishedPoint> polish_ipm_point(const IpmProblem& p, const VectorXd& s,
                                            const VectorXd& z) {
  ActiveSet a = guess_active_set(p, s, z);
  std::vector<PolishedPoint> out;
  for (int round = 0; round < kRounds; ++round) {
    PolishedPoint pt;
    if (!solve_on(p, a, pt)) {
      if (out.empty()) out.push_back(pt);  // carries the note
      break;
    }
    pt.note += ", round " + std::to_string(round + 1);
    // Multipliers within kSignTol of the wrong side are rounding: project them to zero (a
    // positive y on a row with no upper side would make the duality gap infinite).
    PolishedPoint projected = pt;
    for (Eigen::Index r = 0; r < pt.yk.size(); ++r)
      if (a.row[r] == 1 || a.row[r] == -1)
        projected.yk(r) = a.row[r] * std::max(0.0, a.row[r] * pt.yk(r));
    for (Eigen::Index j = 0; j < pt.zb.size(); ++j)
      if (a.bound[j] != 0) projected.zb(j) = a.bound[j] * std::max(0.0, a.bound[j] * pt.zb(j));
    out.push_back(std::move(projected));
    if (!correct(p, pt, a)) break;
  }
  return out;
}

}  // namespace shelfplan
