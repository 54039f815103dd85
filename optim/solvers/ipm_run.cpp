#include "optim/solvers/ipm_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "optim/solvers/ipm_kkt.h"
#include "optim/solvers/ipm_polish.h"
#include "optim/solvers/ipm_problem.h"

namespace shelfplan {

std::string IpmSettings::apply(const std::map<std::string, std::string>& backend) {
  for (const auto& [key, value] : backend) {
    double* field = key == "rho_init"     ? &rho_init
                    : key == "delta_init" ? &delta_init
                    : key == "rho_min"    ? &rho_min
                    : key == "delta_min"  ? &delta_min
                    : key == "mu_floor"   ? &mu_floor
                                          : nullptr;
    if (!field)
      return "shelfplan-ipm: unknown backend option '" + key +
             "' (known: rho_init, delta_init, rho_min, delta_min, mu_floor)";
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != 0 || !(v >= 0) || !std::isfinite(v))
      return "shelfplan-ipm: backend option " + key + "=" + value + " is not a non-negative number";
    *field = v;
  }
  return "";
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Eigen::VectorXd;

double elapsed_s(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The iterate of the scaled problem and the proximal centres (ξ, λ, ν) of PIQP's method of
// multipliers.
struct Iterate {
  VectorXd x, y;  // y: multipliers of the equality KKT rows (unused entries 0)
  VectorXd s, z;  // per side: slack and multiplier
};

struct Direction {
  VectorXd dx, dy, ds, dz;
};

class IpmRun {
 public:
  IpmRun(const QuadraticProgram& qp, const SolverOptions& options, const IpmSettings& settings)
      : qp_(qp), o_(options), p_(build_ipm_problem(qp)), kkt_(p_.s.P, p_.A) {
    n_ = qp.num_variables();
    mk_ = static_cast<int>(p_.A.rows());
    ns_ = static_cast<int>(p_.sides.size());
    settings_ = settings;
    rho_ = settings_.rho_init;
    delta_ = settings_.delta_init;
  }

  SolverResult run() {
    const auto start = std::chrono::steady_clock::now();
    SolverResult result;
    if (!initial_point()) return fail(result, "the initial KKT system could not be factorised");
    if (o_.verbose)
      std::fprintf(stderr, "ipm scaling: c %.2e  D [%.2e, %.2e]  E [%.2e, %.2e]  %d sides\n",
                   p_.s.c, p_.s.D.minCoeff(), p_.s.D.maxCoeff(),
                   mk_ > 0 && p_.s.E.size() > 0 ? p_.s.E.minCoeff() : 1.0,
                   mk_ > 0 && p_.s.E.size() > 0 ? p_.s.E.maxCoeff() : 1.0, ns_);
    const int max_iter = std::max(1, o_.max_iterations);
    int infeasible_count = 0, unbounded_count = 0;
    for (int iter = 0;; ++iter) {
      result.iterations = iter;
      unscale(result);
      const QpResiduals res = compute_residuals(qp_, result.x, &result.y, &result.z);
      const double mu = ns_ > 0 ? it_.s.dot(it_.z) / ns_ : 0;
      if (o_.verbose)
        std::fprintf(stderr,
                     "ipm %3d  primal %.2e  dual %.2e  gap %.2e  mu %.2e  rho %.1e  delta %.1e\n",
                     iter, res.primal, res.dual, res.gap, mu, rho_, delta_);
      if (res.primal <= o_.tolerance && res.dual <= o_.tolerance && res.gap <= o_.tolerance) {
        result.status = SolverStatus::kSolved;
        result.message = "shelfplan-ipm: optimal (" + std::to_string(iter) + " iterations)";
        return result;
      }
      // Past the point where rounding dominates, iterates wander; the best one is kept and a
      // run without progress for kStallIterations stops early.
      const double score = std::max({res.primal, res.dual, res.gap});
      // Only the tail counts: complementarity at its floor, residuals no longer halving.
      const bool at_floor = ns_ == 0 || mu <= 10 * settings_.mu_floor * o_.tolerance * p_.s.c / ns_;
      if (score < 0.5 * progress_score_ || !at_floor) {
        progress_score_ = score;
        last_progress_ = iter;
      }
      if (score < best_score_ || best_.x.size() == 0) {
        best_score_ = score;
        best_ = result;
        best_it_ = it_;
        polished_best_ = false;
      }
      // A tail that stopped halving: the active set is usually settled, so solve on it.
      if (iter - last_progress_ == kPolishAfter && polish_best() && best_score_ <= o_.tolerance) {
        result.x = best_.x;
        result.y = best_.y;
        result.z = best_.z;
        result.status = SolverStatus::kSolved;
        result.message = "shelfplan-ipm: optimal (polished on the active set after " +
                         std::to_string(iter) + " iterations)";
        return result;
      }
      if (iter >= max_iter)
        return finish(result, SolverStatus::kIterationLimit, "iteration limit reached");
      if (elapsed_s(start) > o_.time_limit_s)
        return finish(result, SolverStatus::kTimeLimit, "time limit reached");
      if (iter - last_progress_ > kStallIterations)
        return finish(result, SolverStatus::kNumericalError,
                      "stalled: no progress in " + std::to_string(kStallIterations) +
                          " iterations (best max residual " + std::to_string(best_score_) + ")");

      residuals();
      if (!factorize()) return fail(result, "the KKT system could not be factorised");
      // Predictor (affine scaling) step, then Mehrotra's corrector with centring σμ.
      VectorXd rc = it_.s.cwiseProduct(it_.z);
      Direction aff = direction(rc);
      double alpha = step_length(aff);
      double sigma = 0;
      if (ns_ > 0) {
        const double mu_aff = (it_.s + alpha * aff.ds).dot(it_.z + alpha * aff.dz) / ns_;
        sigma = std::clamp(std::pow(mu_aff / std::max(mu, 1e-300), 3), 0.0, 1.0);
        // Complementarity below what the tolerance needs (the unscaled gap is about
        // Σ sᵢzᵢ / c) only drives s/z to extremes that ruin the conditioning of K.
        const double mu_floor = settings_.mu_floor * o_.tolerance * p_.s.c / ns_;
        rc += aff.ds.cwiseProduct(aff.dz) - VectorXd::Constant(ns_, std::max(sigma * mu, mu_floor));
      }
      const Direction d = ns_ > 0 ? direction(rc) : aff;
      alpha = std::min(1.0, 0.995 * step_length(d));
      if (o_.verbose) std::fprintf(stderr, "         alpha %.3f  sigma %.2e\n", alpha, sigma);
      if (!(alpha > 0) || !std::isfinite(alpha)) return fail(result, "the step length vanished");

      if (primal_infeasibility_certificate(d)) {
        if (++infeasible_count >= 3) {
          result.status = SolverStatus::kInfeasible;
          result.message =
              "shelfplan-ipm: primal infeasible (the dual steps form a Farkas certificate: "
              "Aᵀδy + δz ≈ 0 with a negative support value)";
          return result;
        }
      } else {
        infeasible_count = 0;
      }
      if (dual_infeasibility_certificate(d)) {
        if (++unbounded_count >= 3) {
          result.status = SolverStatus::kUnbounded;
          result.message =
              "shelfplan-ipm: unbounded (the primal steps form a recession direction δx: "
              "Pδx ≈ 0, qᵀδx < 0, Aδx and δx within the recession cones of the constraints)";
          return result;
        }
      } else {
        unbounded_count = 0;
      }

      it_.x += alpha * d.dx;
      it_.y += alpha * d.dy;
      it_.s += alpha * d.ds;
      it_.z += alpha * d.dz;
      // Proximal centres follow the iterate; the regularisation shrinks with the progress.
      xi_ = it_.x;
      lambda_ = it_.y;
      nu_ = it_.z;
      rho_ = std::max(settings_.rho_min, (1 - alpha) * rho_);
      delta_ = std::max(settings_.delta_min, (1 - alpha) * delta_);
    }
  }

 private:
  SolverResult& fail(SolverResult& r, const std::string& why) {
    return finish(r, SolverStatus::kNumericalError, why);
  }

  // A run that ends unsolved reports its best iterate. When that iterate meets what the
  // caller accepts (SolverOptions::accept_tolerance, e.g. bench-solvers asks for a tenth of
  // its criterion) it is a solution by the same unscaled residuals, and says so.
  SolverResult& finish(SolverResult& r, SolverStatus status, const std::string& why) {
    if (polish_best() && best_score_ <= o_.tolerance) {
      r.x = best_.x;
      r.y = best_.y;
      r.z = best_.z;
      r.has_duals = true;
      r.status = SolverStatus::kSolved;
      r.message = "shelfplan-ipm: optimal (polished on the active set; the iteration had " +
                  std::string(status == SolverStatus::kNumericalError ? "stopped: " : "hit: ") +
                  why + ")";
      return r;
    }
    if (best_.x.size() == n_) {
      r.x = best_.x;
      r.y = best_.y;
      r.z = best_.z;
      r.has_duals = true;
    }
    const double accept = acceptance_tolerance(o_);
    if (best_.x.size() == n_ && best_score_ <= accept && accept > o_.tolerance) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "optimal within the accepted tolerance %.3g (max residual %.3g; the "
                    "requested %.3g was not reached: ",
                    accept, best_score_, o_.tolerance);
      r.status = SolverStatus::kSolved;
      r.message = "shelfplan-ipm: " + std::string(buf) + why + ")";
      return r;
    }
    r.status = status;
    r.message = "shelfplan-ipm: " + why;
    return r;
  }

  // Mehrotra's starting point: the least-squares solution of the KKT system with unit
  // weights, then slacks and multipliers shifted into the interior.
  bool initial_point() {
    it_.s = VectorXd::Ones(ns_);
    it_.z = VectorXd::Ones(ns_);
    it_.x = VectorXd::Zero(n_);
    it_.y = VectorXd::Zero(mk_);
    w_ = VectorXd::Ones(ns_);
    if (!factorize_with(w_)) return false;
    VectorXd rhs(n_ + mk_);
    rhs.head(n_) = -p_.s.q;
    rhs.tail(mk_).setZero();
    VectorXd W = VectorXd::Zero(mk_);
    for (const IpmSide& sd : p_.sides) {
      if (sd.bound) {
        rhs(sd.index) += sd.sigma * sd.h;
      } else {
        rhs(n_ + sd.index) += sd.sigma * sd.h;
        W(sd.index) += 1;
      }
    }
    for (int r = 0; r < mk_; ++r) rhs(n_ + r) = p_.eq[r] ? p_.b(r) : rhs(n_ + r) / W(r);
    const VectorXd sol = kkt_.solve(rhs);
    it_.x = sol.head(n_);
    for (int r = 0; r < mk_; ++r) it_.y(r) = p_.eq[r] ? sol(n_ + r) : 0;
    const VectorXd Ax = p_.A * it_.x;
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      it_.s(k) = sd.h - sd.sigma * (sd.bound ? it_.x(sd.index) : Ax(sd.index));
      it_.z(k) = -it_.s(k);
    }
    if (ns_ > 0) {
      const double ds = std::max(-1.5 * it_.s.minCoeff(), 0.0);
      const double dz = std::max(-1.5 * it_.z.minCoeff(), 0.0);
      VectorXd s = it_.s.array() + ds, z = it_.z.array() + dz;
      const double prod = s.dot(z);
      const double ds2 = 0.5 * prod / std::max(z.sum(), 1e-300);
      const double dz2 = 0.5 * prod / std::max(s.sum(), 1e-300);
      it_.s = (s.array() + ds2).max(1e-2);
      it_.z = (z.array() + dz2).max(1e-2);
    }
    xi_ = it_.x;
    lambda_ = it_.y;
    nu_ = it_.z;
    return true;
  }

  // Residuals of the proximal KKT conditions at the iterate (scaled problem).
  void residuals() {
    Ax_ = p_.A * it_.x;
    VectorXd ycomb = it_.y, zb = VectorXd::Zero(n_);
    for (int r = 0; r < mk_; ++r)
      if (!p_.eq[r]) ycomb(r) = 0;
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      (sd.bound ? zb(sd.index) : ycomb(sd.index)) += sd.sigma * it_.z(k);
    }
    rd_ = p_.s.P * it_.x + p_.s.q + p_.A.transpose() * ycomb + zb + rho_ * (it_.x - xi_);
    re_ = VectorXd::Zero(mk_);
    for (int r = 0; r < mk_; ++r)
      if (p_.eq[r]) re_(r) = Ax_(r) - p_.b(r) + delta_ * (lambda_(r) - it_.y(r));
    rk_.resize(ns_);
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      const double v = sd.bound ? it_.x(sd.index) : Ax_(sd.index);
      rk_(k) = sd.sigma * v - sd.h + it_.s(k) + delta_ * (nu_(k) - it_.z(k));
    }
  }

  bool factorize_with(const VectorXd& w) {
    VectorXd dx = VectorXd::Constant(n_, rho_), W = VectorXd::Zero(mk_), dy(mk_);
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      (sd.bound ? dx(sd.index) : W(sd.index)) += w(k);
    }
    for (int r = 0; r < mk_; ++r) dy(r) = p_.eq[r] ? delta_ : 1 / W(r);
    W_ = W;
    return kkt_.factorize(dx, dy);
  }

  // Factorises at the current iterate, raising the regularisation when the pivots show the
  // matrix is numerically not quasi-definite.
  bool factorize() {
    for (int attempt = 0; attempt < 8; ++attempt) {
      w_.resize(ns_);
      for (int k = 0; k < ns_; ++k) w_(k) = 1 / (it_.s(k) / it_.z(k) + delta_);
      if (factorize_with(w_)) return true;
      rho_ *= 100;
      delta_ *= 100;
      residuals();  // the proximal terms carry the regularisation
    }
    return false;
  }

  // The Newton direction of the regularised KKT conditions with complementarity residual rc,
  // refined against the full (not condensed) Newton system: condensing the slacks multiplies
  // errors in dx by the weights w = 1/(s/z + δ), up to 1/δ near the solution, so the
  // condensed solve alone leaves dual residuals far above the tolerance.
  Direction direction(const VectorXd& rc) const {
    Direction d = newton_solve(rd_, re_, rk_, rc);
    double err = newton_error(d, rc);
    for (int step = 0; step < kRefinementSteps && err > 1e-15; ++step) {
      VectorXd e1, e2, e3, e4;
      newton_residual(d, rc, e1, e2, e3, e4);
      const Direction c = newton_solve(e1, e2, e3, e4);
      Direction next = d;
      next.dx += c.dx;
      next.dy += c.dy;
      next.ds += c.ds;
      next.dz += c.dz;
      const double next_err = newton_error(next, rc);
      if (o_.verbose)
        std::fprintf(stderr, "           refine %d: %.2e -> %.2e\n", step, err, next_err);
      // Refinement stalls or diverges once the factorisation has lost all digits.
      if (!(next_err < 0.5 * err)) break;
      d = std::move(next);
      err = next_err;
    }
    return d;
  }

  double newton_error(const Direction& d, const VectorXd& rc) const {
    VectorXd e1, e2, e3, e4;
    newton_residual(d, rc, e1, e2, e3, e4);
    return std::max({e1.lpNorm<Eigen::Infinity>(), e2.lpNorm<Eigen::Infinity>(),
                     e3.lpNorm<Eigen::Infinity>(), e4.lpNorm<Eigen::Infinity>()});
  }

  // Residuals of the full Newton system at direction d (zero for an exact solve).
  void newton_residual(const Direction& d, const VectorXd& rc, VectorXd& e1, VectorXd& e2,
                       VectorXd& e3, VectorXd& e4) const {
    VectorXd yk, zb;
    combine(d.dy, d.dz, yk, zb);
    e1 = p_.s.P * d.dx + rho_ * d.dx + p_.A.transpose() * yk + zb + rd_;
    const VectorXd Adx = p_.A * d.dx;
    e2 = VectorXd::Zero(mk_);
    for (int r = 0; r < mk_; ++r)
      if (p_.eq[r]) e2(r) = Adx(r) - delta_ * d.dy(r) + re_(r);
    e3.resize(ns_);
    e4.resize(ns_);
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      const double g = sd.sigma * (sd.bound ? d.dx(sd.index) : Adx(sd.index));
      e3(k) = g + d.ds(k) - delta_ * d.dz(k) + rk_(k);
      e4(k) = it_.z(k) * d.ds(k) + it_.s(k) * d.dz(k) + rc(k);
    }
  }

  // −M⁻¹(rd, re, rk, rc) for the Newton matrix M at the iterate, through the condensed KKT
  // factorisation.
  Direction newton_solve(const VectorXd& rd, const VectorXd& re, const VectorXd& rk,
                         const VectorXd& rc) const {
    VectorXd rhat(ns_), rhs(n_ + mk_);
    rhs.head(n_) = -rd;
    rhs.tail(mk_) = -re;
    VectorXd t = VectorXd::Zero(mk_);
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      rhat(k) = rk(k) - rc(k) / it_.z(k);
      if (sd.bound)
        rhs(sd.index) -= sd.sigma * w_(k) * rhat(k);
      else
        t(sd.index) += sd.sigma * w_(k) * rhat(k);
    }
    for (int r = 0; r < mk_; ++r)
      if (!p_.eq[r]) rhs(n_ + r) = -t(r) / W_(r);
    const VectorXd sol = kkt_.solve(rhs);
    Direction d;
    d.dx = sol.head(n_);
    d.dy = sol.tail(mk_);
    for (int r = 0; r < mk_; ++r)
      if (!p_.eq[r]) d.dy(r) = 0;
    const VectorXd Adx = p_.A * d.dx;
    d.dz.resize(ns_);
    d.ds.resize(ns_);
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      const double g = sd.sigma * (sd.bound ? d.dx(sd.index) : Adx(sd.index));
      d.dz(k) = w_(k) * (g + rhat(k));
      d.ds(k) = -(rc(k) + it_.s(k) * d.dz(k)) / it_.z(k);
    }
    return d;
  }

  double step_length(const Direction& d) const {
    double a = 1;
    for (int k = 0; k < ns_; ++k) {
      if (d.ds(k) < 0) a = std::min(a, -it_.s(k) / d.ds(k));
      if (d.dz(k) < 0) a = std::min(a, -it_.z(k) / d.dz(k));
    }
    return a;
  }

  // Combined multipliers of the KKT rows and bounds from per-side multipliers (plus the
  // equality-row multipliers y).
  void combine(const VectorXd& y, const VectorXd& z, VectorXd& yk, VectorXd& zb) const {
    yk = y;
    for (int r = 0; r < mk_; ++r)
      if (!p_.eq[r]) yk(r) = 0;
    zb = VectorXd::Zero(n_);
    for (int k = 0; k < ns_; ++k) {
      const IpmSide& sd = p_.sides[k];
      (sd.bound ? zb(sd.index) : yk(sd.index)) += sd.sigma * z(k);
    }
  }

  // Support value σ_[lo,hi](v) = hi·v⁺ + lo·v⁻ where components below `noise` are ignored;
  // +inf when a component pushes against an infinite side.
  static double support(double lo, double hi, double v, double noise) {
    if (v > noise) return std::isfinite(hi) ? hi * v : kInf;
    if (v < -noise) return std::isfinite(lo) ? lo * v : kInf;
    return 0;
  }

  // The dual step (δy, δz) as a Farkas certificate of primal infeasibility (scaled problem):
  // Aᵀδy + δz ≈ 0 and a negative support value over the constraint sets.
  bool primal_infeasibility_certificate(const Direction& d) const {
    if (ns_ == 0 && mk_ == 0) return false;
    VectorXd yk, zb;
    combine(d.dy, d.dz, yk, zb);
    const double norm = std::max(yk.lpNorm<Eigen::Infinity>(), zb.lpNorm<Eigen::Infinity>());
    if (!(norm > 0) || !std::isfinite(norm)) return false;
    const double eps = kCertificateTol * norm;
    if ((p_.A.transpose() * yk + zb).lpNorm<Eigen::Infinity>() > eps) return false;
    double sup = 0;
    for (int r = 0; r < mk_; ++r) {
      const int row = p_.origin[r];
      const bool fixed = row < 0;
      const double lo = p_.eq[r] ? p_.b(r) : (fixed ? 0 : p_.s.l(r));
      const double hi = p_.eq[r] ? p_.b(r) : (fixed ? 0 : p_.s.u(r));
      sup += support(lo, hi, yk(r), eps);
    }
    for (int j = 0; j < n_; ++j)
      if (p_.s.lb(j) != p_.s.ub(j)) sup += support(p_.s.lb(j), p_.s.ub(j), zb(j), eps);
    return sup < -eps;
  }

  // The primal step δx as a recession direction along which the objective decreases without
  // bound: Pδx ≈ 0, qᵀδx < 0, and δx keeps every constraint satisfied.
  bool dual_infeasibility_certificate(const Direction& d) const {
    const double norm = d.dx.lpNorm<Eigen::Infinity>();
    if (!(norm > 0) || !std::isfinite(norm)) return false;
    const double eps = kCertificateTol * norm;
    if ((p_.s.P * d.dx).lpNorm<Eigen::Infinity>() > eps) return false;
    if (p_.s.q.dot(d.dx) > -eps) return false;
    const VectorXd Adx = p_.A * d.dx;
    for (int r = 0; r < mk_; ++r) {
      const double v = Adx(r);
      if (p_.eq[r] && std::abs(v) > eps) return false;
      if (!p_.eq[r] &&
          ((std::isfinite(p_.s.u(r)) && v > eps) || (std::isfinite(p_.s.l(r)) && v < -eps)))
        return false;
    }
    for (int j = 0; j < n_; ++j) {
      const double v = d.dx(j);
      if ((std::isfinite(p_.s.ub(j)) && v > eps) || (std::isfinite(p_.s.lb(j)) && v < -eps))
        return false;
    }
    return true;
  }

  // Polishes the best iterate once (ipm_polish.h); keeps the polished point when shelfplan's
  // residuals of it are better. True when it was kept.
  bool polish_best() {
    if (polished_best_ || best_it_.x.size() != n_) return false;
    polished_best_ = true;
    bool kept = false;
    for (const PolishedPoint& pt : polish_ipm_point(p_, best_it_.s, best_it_.z)) {
      if (o_.verbose) std::fprintf(stderr, "ipm polish: %s\n", pt.note.c_str());
      if (!pt.ok) continue;
      SolverResult r;
      unscale_from(pt.x, pt.yk, pt.zb, r);
      const QpResiduals res = compute_residuals(qp_, r.x, &r.y, &r.z);
      const double score = std::max({res.primal, res.dual, res.gap});
      if (o_.verbose)
        std::fprintf(stderr, "ipm polish: primal %.2e  dual %.2e  gap %.2e (best was %.2e)\n",
                     res.primal, res.dual, res.gap, best_score_);
      if (!(score < best_score_)) continue;
      best_score_ = score;
      best_.x = r.x;
      best_.y = r.y;
      best_.z = r.z;
      kept = true;
    }
    return kept;
  }

  // x, y, z of the original problem from the scaled iterate.
  void unscale(SolverResult& r) const {
    VectorXd yk, zb;
    combine(it_.y, it_.z, yk, zb);
    unscale_from(it_.x, yk, zb, r);
  }

  // The same from scaled x and combined multipliers per KKT row (yk) and bound (zb).
  void unscale_from(const VectorXd& x, const VectorXd& yk, const VectorXd& zb,
                    SolverResult& r) const {
    const ScaledQp& s = p_.s;
    r.x = s.D.cwiseProduct(x);
    r.y = VectorXd::Zero(qp_.num_constraints());
    r.z = zb.cwiseQuotient(s.D) / s.c;
    for (int k = 0; k < mk_; ++k) {
      const int row = p_.origin[k];
      if (row >= 0)
        r.y(row) = s.E(k) * yk(k) / s.c;
      else
        r.z(-1 - row) += yk(k) / (s.D(-1 - row) * s.c);
    }
    r.has_duals = true;
  }

  static constexpr double kCertificateTol = 1e-8;
  static constexpr int kRefinementSteps = 3;
  static constexpr int kStallIterations = 60;
  static constexpr int kPolishAfter = 8;  // iterations without halving before a polish
  SolverResult best_;
  Iterate best_it_;
  bool polished_best_ = false;
  double best_score_ = kInf, progress_score_ = kInf;
  int last_progress_ = 0;

  const QuadraticProgram& qp_;
  const SolverOptions& o_;
  IpmProblem p_;
  IpmKkt kkt_;
  int n_ = 0, mk_ = 0, ns_ = 0;
  Iterate it_;
  VectorXd xi_, lambda_, nu_;
  IpmSettings settings_;
  double rho_, delta_;
  VectorXd w_, W_;              // per-side weights 1/(s/z + δ), their sums per KKT row
  VectorXd Ax_, rd_, re_, rk_;  // residuals at the iterate
};

}  // namespace

SolverResult run_interior_point(const QuadraticProgram& qp, const SolverOptions& options,
                                const IpmSettings& settings) {
  return IpmRun(qp, options, settings).run();
}

}  // namespace shelfplan
