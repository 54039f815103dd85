#include "sim/ik.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <utility>

namespace shelfplan {

const char* to_string(IkStatus s) {
  switch (s) {
    case IkStatus::kSolved:
      return "solved";
    case IkStatus::kNotReached:
      return "not_reached";
    case IkStatus::kRejected:
      return "rejected";
  }
  return "?";
}

namespace {

// Residual: position error (m), rotation error (angle-axis of R_target^T R, scaled to m),
// posture deviation. Analytic Jacobian from the geometric Jacobian (exact for the position,
// first order for the rotation, which is what the tolerance asks for anyway).
class PoseCost : public ceres::CostFunction {
 public:
  PoseCost(const RobotModel& model, const Pose& base, int link, const Pose& target,
           const Eigen::VectorXd& full, const Eigen::VectorXd& posture, const IkOptions& o)
      : model_(model),
        base_(base),
        link_(link),
        target_(target),
        full_(full),
        posture_(posture),
        o_(o) {
    set_num_residuals(6 + o.num_dofs);
    mutable_parameter_block_sizes()->push_back(o.num_dofs);
  }

  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    const int n = o_.num_dofs;
    Eigen::VectorXd q = full_;
    for (int i = 0; i < n; ++i) q[i] = params[0][i];
    const Pose T = model_.link_pose(base_, q, link_);
    Eigen::Map<Eigen::VectorXd> r(residuals, 6 + n);
    r.head<3>() = T.translation() - target_.translation();
    const Eigen::AngleAxisd aa(target_.linear().transpose() * T.linear());
    // World-frame rotation error vector.
    r.segment<3>(3) = o_.rotation_weight * (target_.linear() * (aa.angle() * aa.axis()));
    const double wp = o_.posture_weight;
    for (int i = 0; i < n; ++i) r[6 + i] = wp * (q[i] - posture_[i]);
    if (jacobians && jacobians[0]) {
      const Jacobian J = model_.jacobian(base_, q, link_);
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jr(
          jacobians[0], 6 + n, n);
      Jr.setZero();
      Jr.topRows<3>() = J.topRows<3>().leftCols(n);
      Jr.middleRows<3>(3) = o_.rotation_weight * J.bottomRows<3>().leftCols(n);
      for (int i = 0; i < n; ++i) Jr(6 + i, i) = wp;
    }
    return true;
  }

 private:
  const RobotModel& model_;
  Pose base_;
  int link_;
  Pose target_;
  Eigen::VectorXd full_, posture_;
  IkOptions o_;
};

// Position (m) and rotation (rad) error of `link` at q against `target`.
std::pair<double, double> pose_errors(const RobotModel& model, const Pose& base,
                                      const Eigen::VectorXd& q, int link, const Pose& target) {
  const Pose T = model.link_pose(base, q, link);
  return {(T.translation() - target.translation()).norm(),
          Eigen::AngleAxisd(target.linear().transpose() * T.linear()).angle()};
}

// Gives up on a start that is stuck in a local minimum away from the target: the pose error is
// still above IkOptions::stall_far_factor x the tolerance and has fallen by less than
// stall_min_decrease over the last stall_iterations iterations. Such starts are most of the
// unreachable ones and otherwise crawl to max_iterations; starts that converge never trigger it.
class StallGuard : public ceres::IterationCallback {
 public:
  StallGuard(const RobotModel& model, const Pose& base, int link, const Pose& target,
             const Eigen::VectorXd& full, const std::vector<double>& x, const IkOptions& o)
      : model_(model), base_(base), link_(link), target_(target), full_(full), x_(x), o_(o) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    Eigen::VectorXd q = full_;
    for (int i = 0; i < o_.num_dofs; ++i) q[i] = x_[static_cast<size_t>(i)];
    const auto [pe, re] = pose_errors(model_, base_, q, link_, target_);
    // One number comparable across position and rotation, in units of their tolerances.
    const double e = std::max(pe / o_.position_tolerance, re / o_.rotation_tolerance);
    history_.push_back(e);
    const size_t k = static_cast<size_t>(o_.stall_iterations);
    if (e <= o_.stall_far_factor || history_.size() <= k) return ceres::SOLVER_CONTINUE;
    const double before = history_[history_.size() - 1 - k];
    if (before - e >= o_.stall_min_decrease * before) return ceres::SOLVER_CONTINUE;
    stalled_ = true;
    return ceres::SOLVER_ABORT;
  }
  bool stalled() const { return stalled_; }

 private:
  const RobotModel& model_;
  Pose base_;
  int link_;
  Pose target_;
  const Eigen::VectorXd& full_;
  const std::vector<double>& x_;
  IkOptions o_;
  std::vector<double> history_;
  bool stalled_ = false;
};

// Damped least squares from q (in place). True when within tolerance.
bool local_ik(const RobotModel& model, const Pose& base, int link, const Pose& target,
              const IkOptions& o, Eigen::VectorXd* q, double* pe, double* re) {
  const int n = o.num_dofs;
  const Eigen::VectorXd lo = model.lower_limits(), hi = model.upper_limits();
  for (int it = 0; it <= 8; ++it) {
    const Pose T = model.link_pose(base, *q, link);
    Vector6d e;
    e.head<3>() = target.translation() - T.translation();
    const Eigen::AngleAxisd aa(target.linear() * T.linear().transpose());  // world frame
    e.tail<3>() = aa.angle() * aa.axis();
    *pe = e.head<3>().norm();
    *re = aa.angle();
    if (*pe <= o.position_tolerance && *re <= o.rotation_tolerance) return true;
    if (it == 8) break;
    const Eigen::MatrixXd J = model.jacobian(base, *q, link).leftCols(n);
    const Eigen::Matrix<double, 6, 6> A =
        J * J.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
    if (dq.cwiseAbs().maxCoeff() > 0.5) return false;  // far from the seed: not a local move
    for (int i = 0; i < n; ++i)
      (*q)[i] = std::clamp((*q)[i] + dq[i], lo[i] + o.limit_margin, hi[i] - o.limit_margin);
  }
  return false;
}

}  // namespace

IkResult solve_ik(const RobotModel& model, const Pose& base, int link, const Pose& target,
                  const Eigen::VectorXd& seed, const Eigen::VectorXd& posture, const IkOptions& o,
                  const std::function<bool(const Eigen::VectorXd&)>& accept) {
  const int n = o.num_dofs;
  const Eigen::VectorXd lo = model.lower_limits(), hi = model.upper_limits();
  std::mt19937_64 rng(o.random_seed);
  IkResult best;
  best.q = seed;
  double best_err = 1e18;
  bool any_reached = false;
  if (o.local_first) {
    Eigen::VectorXd q = seed;
    double pe = 0, re = 0;
    const bool inside = ((q.head(n) - lo.head(n)).array() >= o.limit_margin).all() &&
                        ((hi.head(n) - q.head(n)).array() >= o.limit_margin).all();
    if (inside && local_ik(model, base, link, target, o, &q, &pe, &re)) {
      any_reached = true;
      if (!accept || accept(q)) {
        best.status = IkStatus::kSolved;
        best.q = q;
        best.position_error = pe;
        best.rotation_error = re;
        best.message = "solved locally from the seed";
        return best;
      }
    }
  }
  // Starts already solved from: the same start gives the same answer (Ceres is deterministic
  // here), so a repeat, e.g. the posture when the caller seeds with the posture, is skipped.
  // Skipping draws nothing from `rng`: the random starts stay the same sequence.
  std::vector<std::vector<double>> tried;
  for (int s = 0; s < o.seeds; ++s) {
    Eigen::VectorXd q0 = seed;
    if (s == 1) q0.head(n) = posture.head(n);
    if (s >= 2)
      for (int i = 0; i < n; ++i)
        q0[i] = std::uniform_real_distribution<double>(lo[i] + o.limit_margin,
                                                       hi[i] - o.limit_margin)(rng);
    std::vector<double> x(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      x[static_cast<size_t>(i)] = std::clamp(q0[i], lo[i] + o.limit_margin, hi[i] - o.limit_margin);
    if (std::find(tried.begin(), tried.end(), x) != tried.end()) continue;
    tried.push_back(x);
    // Two passes: with the posture term (picks the solution near the posture), then without
    // it, so the posture never trades against the pose error.
    bool stalled = false;
    for (const double wp : {o.posture_weight, 0.0}) {
      if (stalled) break;  // the posture-free pass would start from the same local minimum
      IkOptions pass = o;
      pass.posture_weight = wp;
      ceres::Problem problem;
      problem.AddResidualBlock(new PoseCost(model, base, link, target, seed, posture, pass),
                               nullptr, x.data());
      for (int i = 0; i < n; ++i) {
        problem.SetParameterLowerBound(x.data(), i, lo[i] + o.limit_margin);
        problem.SetParameterUpperBound(x.data(), i, hi[i] - o.limit_margin);
      }
      ceres::Solver::Options so;
      so.linear_solver_type = ceres::DENSE_QR;
      so.max_num_iterations = o.max_iterations;
      so.function_tolerance = 1e-14;
      so.gradient_tolerance = 1e-14;
      so.parameter_tolerance = 1e-12;
      so.num_threads = 1;
      so.logging_type = ceres::SILENT;
      StallGuard guard(model, base, link, target, seed, x, o);
      if (o.abandon_stalled_starts) {
        so.update_state_every_iteration = true;
        so.callbacks.push_back(&guard);
      }
      ceres::Solver::Summary summary;
      ceres::Solve(so, &problem, &summary);
      stalled = guard.stalled();
      best.iterations += static_cast<int>(summary.iterations.size());
      best.stalled += stalled;
    }
    Eigen::VectorXd q = seed;
    for (int i = 0; i < n; ++i) q[i] = x[static_cast<size_t>(i)];
    const auto [pe, re] = pose_errors(model, base, q, link, target);
    best.seeds_tried = static_cast<int>(tried.size());
    const bool reached = pe <= o.position_tolerance && re <= o.rotation_tolerance;
    if (reached) {
      any_reached = true;
      if (!accept || accept(q)) {
        best.status = IkStatus::kSolved;
        best.q = q;
        best.position_error = pe;
        best.rotation_error = re;
        best.message = "solved from seed " + std::to_string(s);
        return best;
      }
    }
    const double err = pe + o.rotation_weight * re;
    if (err < best_err) {
      best_err = err;
      best.q = q;
      best.position_error = pe;
      best.rotation_error = re;
    }
  }
  best.status = any_reached ? IkStatus::kRejected : IkStatus::kNotReached;
  best.message = any_reached ? "every solution within tolerance was rejected (collision)"
                             : "target not reached within tolerance from any seed";
  return best;
}

}  // namespace shelfplan
