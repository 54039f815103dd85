#include "optim/solvers/goldfarb_idnani_solver.h"

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace shelfplan {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// One constraint nᵀx (= or ≥) b and where its multiplier goes back to.
struct Constraint {
  int source;   // row of A (≥ 0) or −1 − j for the bound of variable j
  double sign;  // multiplier u ≥ 0 of nᵀx ≥ b maps to y or z = sign · u
};

// The Goldfarb–Idnani state: J = L⁻ᵀQ and the upper triangular R with the active normals
// N = Q [R; 0] in the factorisation of the paper.
class GiState {
 public:
  GiState(const Eigen::MatrixXd& J, int n)
      : J_(J), R_(Eigen::MatrixXd::Zero(n, n)), essential_(n), workspace_(n), n_(n) {}

  int size() const { return iq_; }
  const Eigen::MatrixXd& J() const { return J_; }

  // z = J₂ d₂ (primal step direction), r = R⁻¹ d₁ (dual step direction) for d = Jᵀ n⁺.
  // For a bound, n⁺ = ±e_unit and d is a row of J (O(n) instead of O(n²)).
  void directions(const Eigen::VectorXd& np, Eigen::VectorXd& d, Eigen::VectorXd& z,
                  Eigen::VectorXd& r, int unit = -1) const {
    if (unit >= 0)
      d.noalias() = np(unit) * J_.row(unit).transpose();
    else
      d.noalias() = J_.transpose() * np;
    z.noalias() = J_.rightCols(n_ - iq_) * d.tail(n_ - iq_);
    r = R_.topLeftCorner(iq_, iq_).triangularView<Eigen::Upper>().solve(d.head(iq_));
  }

  // Adds the normal whose d = Jᵀn was just computed. False when it is linearly dependent on
  // the active normals. d₂ is mapped to a multiple of e₁ by Goldfarb–Idnani's sequence of
  // Givens rotations of the trailing n − q columns of J while there are few of them, and by
  // one Householder reflection (a rank-1 update that vectorises) above kGivensMax: measured
  // (tests/bench/solvers_bench.cpp) 1.6× faster at n = 60, but slower than Givens on the
  // 16–25-variable HFVC QPs.
  bool add(Eigen::VectorXd& d, double norm_np) {
    const int k = n_ - iq_;
    if (k > 1 && k <= kGivensMax) {
      for (int j = n_ - 1; j > iq_; --j) {
        const double a = d(j - 1), b = d(j);
        if (b == 0) continue;
        const double h = std::sqrt(a * a + b * b), c = a / h, s = b / h;
        d(j - 1) = h;
        d(j) = 0;
        rotate_columns(j - 1, j, c, s);
      }
    } else if (k > 1) {
      double tau = 0, beta = 0;
      auto tail = d.tail(k);
      auto essential = essential_.head(k - 1);
      tail.makeHouseholder(essential, tau, beta);
      J_.rightCols(k).applyHouseholderOnTheRight(essential, tau, workspace_.data());
      tail(0) = beta;
      tail.tail(k - 1).setZero();
    }
    if (std::abs(d(iq_)) <= 1e3 * kEps * std::max(1.0, norm_np)) return false;
    R_.col(iq_).head(iq_ + 1) = d.head(iq_ + 1);
    ++iq_;
    return true;
  }

  // Removes the active constraint at position k and restores the triangular R.
  void remove(int k) {
    for (int c = k; c < iq_ - 1; ++c) R_.col(c) = R_.col(c + 1);
    R_.col(iq_ - 1).setZero();
    --iq_;
    for (int j = k; j < iq_; ++j) {
      const double a = R_(j, j), b = R_(j + 1, j);
      if (b == 0) continue;
      // No hypot: the entries of R are far from overflow, and hypot dominated the profile.
      const double h = std::sqrt(a * a + b * b), c = a / h, s = b / h;
      for (int col = j; col < iq_; ++col) {
        const double r1 = R_(j, col), r2 = R_(j + 1, col);
        R_(j, col) = c * r1 + s * r2;
        R_(j + 1, col) = -s * r1 + c * r2;
      }
      R_(j + 1, j) = 0;
      rotate_columns(j, j + 1, c, s);
    }
  }

 private:
  void rotate_columns(int a, int b, double c, double s) {
    for (int i = 0; i < n_; ++i) {
      const double ja = J_(i, a), jb = J_(i, b);
      J_(i, a) = c * ja + s * jb;
      J_(i, b) = -s * ja + c * jb;
    }
  }

  Eigen::MatrixXd J_, R_;
  static constexpr int kGivensMax = 24;
  Eigen::VectorXd essential_, workspace_;  // Householder vector and scratch for add()
  int n_;
  int iq_ = 0;
};

class GoldfarbIdnaniSolver : public Solver {
 public:
  std::string name() const override { return "shelfplan-gi"; }
  std::string version() const override { return "1.0 (shelfplan's own implementation)"; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.linear_constraints = c.equality_constraints = c.bounds = true;
    c.duals = true;
    c.detects_infeasibility = true;
    c.detects_unboundedness = true;  // vacuous: with P ≻ 0 no accepted problem is unbounded
    c.accuracy = 1e-9;
    return c;
  }

  std::string unsupported_reason(const QuadraticProgram& qp) const override {
    if (std::string base = Solver::unsupported_reason(qp); !base.empty()) return base;
    if (!positive_definite(qp.P()))
      return "shelfplan-gi: P is not (numerically) positive definite; the Goldfarb–Idnani "
             "method needs a strictly convex objective";
    return "";
  }

 protected:
  SolverResult do_solve(const QuadraticProgram& qp, const SolverOptions& options) const override {
    const auto start = std::chrono::steady_clock::now();
    const int n = qp.num_variables(), m = qp.num_constraints();
    SolverResult result;
    result.y = Eigen::VectorXd::Zero(m);
    result.z = Eigen::VectorXd::Zero(n);

    // Equalities nᵀx = b and inequalities nᵀx ≥ b, as columns.
    std::vector<Constraint> eq_info, in_info;
    std::vector<double> eq_b, in_b;
    std::vector<Eigen::VectorXd> eq_n, in_n;
    for (int i = 0; i < m; ++i) {
      const double l = qp.l()(i), u = qp.u()(i);
      if (l == u) {
        eq_n.push_back(qp.A().row(i).transpose());
        eq_b.push_back(u);
        eq_info.push_back({i, -1});
        continue;
      }
      if (std::isfinite(u)) {
        in_n.push_back(-qp.A().row(i).transpose());
        in_b.push_back(-u);
        in_info.push_back({i, 1});
      }
      if (std::isfinite(l)) {
        in_n.push_back(qp.A().row(i).transpose());
        in_b.push_back(l);
        in_info.push_back({i, -1});
      }
    }
    for (int j = 0; j < n; ++j) {
      const double lb = qp.lb()(j), ub = qp.ub()(j);
      if (lb == ub) {
        eq_n.push_back(Eigen::VectorXd::Unit(n, j));
        eq_b.push_back(ub);
        eq_info.push_back({-1 - j, -1});
        continue;
      }
      if (std::isfinite(ub)) {
        in_n.push_back(-Eigen::VectorXd::Unit(n, j));
        in_b.push_back(-ub);
        in_info.push_back({-1 - j, 1});
      }
      if (std::isfinite(lb)) {
        in_n.push_back(Eigen::VectorXd::Unit(n, j));
        in_b.push_back(lb);
        in_info.push_back({-1 - j, -1});
      }
    }
    const int me = static_cast<int>(eq_n.size()), mi = static_cast<int>(in_n.size());
    Eigen::MatrixXd CI(n, mi);
    for (int k = 0; k < mi; ++k) CI.col(k) = in_n[k];
    const Eigen::Map<const Eigen::VectorXd> bi(in_b.data(), mi);

    const Eigen::LLT<Eigen::MatrixXd> llt(qp.P());
    // J = L⁻ᵀ, the unconstrained minimiser x = −P⁻¹q.
    const Eigen::MatrixXd Linv_T = llt.matrixU().solve(Eigen::MatrixXd::Identity(n, n));
    GiState state(Linv_T, n);
    Eigen::VectorXd x = -llt.solve(qp.q());
    // Active set: positions 0..me'−1 are equalities; `active[k]` indexes eq (−1 − e) or in (i).
    std::vector<int> active;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n + 1);
    Eigen::VectorXd d(n), z(n), r;
    const double tol = options.tolerance;
    int iterations = 0;

    for (int e = 0; e < me; ++e) {
      const Eigen::VectorXd& np = eq_n[e];
      state.directions(np, d, z, r, eq_info[e].source < 0 ? -1 - eq_info[e].source : -1);
      const double zn = z.dot(np);
      const double s = np.dot(x) - eq_b[e];
      if (std::abs(zn) <= 1e3 * kEps * (1 + np.squaredNorm())) {
        // Dependent on the equalities already active: consistent or not.
        if (std::abs(s) <= tol * (1 + std::abs(eq_b[e]))) continue;
        result.status = SolverStatus::kInfeasible;
        result.message = "shelfplan-gi: the equality constraints are inconsistent";
        return result;
      }
      const double t = -s / zn;
      x += t * z;
      u.head(state.size()) -= t * r;
      if (!state.add(d, np.norm())) continue;
      u(state.size() - 1) = t;
      active.push_back(-1 - e);
      ++iterations;
    }
    const int n_eq_active = state.size();

    std::vector<char> is_active(mi, 0);
    const int max_iter = std::max(1, options.max_iterations);
    while (true) {
      if (iterations >= max_iter) {
        result.status = SolverStatus::kIterationLimit;
        result.message = "shelfplan-gi: iteration limit reached";
        break;
      }
      if ((iterations & 15) == 15 && std::isfinite(options.time_limit_s) &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              options.time_limit_s) {
        result.status = SolverStatus::kTimeLimit;
        result.message = "shelfplan-gi: time limit reached";
        break;
      }
      // Step 1: the most violated inequality (scaled by its right-hand side).
      int p = -1;
      double worst = 0;
      if (mi > 0) {
        const Eigen::VectorXd s = CI.transpose() * x - bi;
        for (int k = 0; k < mi; ++k) {
          if (is_active[k]) continue;
          const double v = s(k) / (1 + std::abs(bi(k)));
          if (v < -tol && v < worst) {
            worst = v;
            p = k;
          }
        }
      }
      if (p < 0) {
        result.status = SolverStatus::kSolved;
        result.message = "shelfplan-gi: optimal (Goldfarb–Idnani, " + std::to_string(state.size()) +
                         " active constraints)";
        break;
      }
      const Eigen::VectorXd np = CI.col(p);
      const int unit = in_info[p].source < 0 ? -1 - in_info[p].source : -1;
      double u_plus = 0;
      bool infeasible = false;
      // Step 2: partial steps that drop constraints, until p can be added.
      while (true) {
        ++iterations;
        state.directions(np, d, z, r, unit);
        const int q = state.size();
        double t1 = kInf;
        int drop = -1;
        for (int k = n_eq_active; k < q; ++k) {
          if (r(k) > kEps * 1e2 && u(k) / r(k) < t1) {
            t1 = u(k) / r(k);
            drop = k;
          }
        }
        const double zn = z.dot(np);
        const double s_p = np.dot(x) - bi(p);
        const double t2 = std::abs(zn) > 1e3 * kEps * (1 + np.squaredNorm()) ? -s_p / zn : kInf;
        const double t = std::min(t1, t2);
        if (!std::isfinite(t)) {
          infeasible = true;
          break;
        }
        if (std::isfinite(t2)) x += t * z;
        u.head(q) -= t * r;
        u_plus += t;
        if (t == t2) {
          if (state.add(d, np.norm())) {
            u(state.size() - 1) = u_plus;
            active.push_back(p);
            is_active[p] = 1;
          }
          break;
        }
        // Partial step: drop the constraint whose multiplier reached zero.
        is_active[active[drop]] = 0;
        active.erase(active.begin() + drop);
        for (int k = drop; k < q - 1; ++k) u(k) = u(k + 1);
        u(q - 1) = 0;
        state.remove(drop);
        if (iterations >= max_iter) break;
      }
      if (infeasible) {
        result.status = SolverStatus::kInfeasible;
        result.message =
            "shelfplan-gi: infeasible (no primal or dual step can satisfy a "
            "violated constraint)";
        break;
      }
    }
    result.iterations = iterations;
    if (result.status == SolverStatus::kInfeasible) return result;
    result.x = x;
    for (size_t k = 0; k < active.size(); ++k) {
      const int a = active[k];
      const Constraint& c = a < 0 ? eq_info[-1 - a] : in_info[a];
      const double v = c.sign * u(static_cast<Eigen::Index>(k));
      if (c.source >= 0)
        result.y(c.source) += v;
      else
        result.z(-1 - c.source) += v;
    }
    result.has_duals = true;
    return result;
  }

 private:
  static bool positive_definite(const Eigen::MatrixXd& P) {
    if (P.rows() == 0) return false;
    const Eigen::LLT<Eigen::MatrixXd> llt(P);
    if (llt.info() != Eigen::Success) return false;
    const Eigen::VectorXd diag = llt.matrixLLT().diagonal();
    return diag.minCoeff() > 1e-7 * diag.maxCoeff();
  }
};

}  // namespace

const Solver& goldfarb_idnani_solver() {
  static const GoldfarbIdnaniSolver solver;
  return solver;
}

}  // namespace shelfplan
