#include "optim/hfvc/force_qp.h"

#include <cmath>

namespace shelfplan {
namespace {

Vector6d column(const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  return point_row(p, d).transpose();
}

// Shared by the plain and the elastic QP; `elastic` adds 12 slacks on the balance rows.
QpData build(const ForceQpProblem& pr, const ForceQpOptions& o, bool elastic,
             ForceQpLayout* layout) {
  const ContactState& s = *pr.state;
  ForceQpLayout& L = *layout;
  L = ForceQpLayout{};
  int n = 0;
  int cone_contacts = 0;
  for (ContactMode m : s.env_modes) {
    L.env.push_back(n);
    if (m == ContactMode::kSticking) {
      n += 3;
      ++cone_contacts;
    } else {
      n += 1;
    }
  }
  L.hand = n;
  n += 3 * static_cast<int>(s.hand.size());
  cone_contacts += static_cast<int>(s.hand.size());
  L.eta = n;
  n += 6;
  L.weights = n;
  const int K = static_cast<int>(pr.generators.size());
  n += K;
  if (elastic) {
    L.slack = n;
    n += 12;
  }
  L.num_variables = n;

  // The elastic QP is always linear, so that every backend decides it reliably (squared or
  // norm cone constraints are degenerate at zero force, which an infeasible problem is full
  // of): the same pyramid for the pyramid model, and for second-order cones the circumscribed
  // pyramid, a relaxation, so that slack in it proves the cone problem infeasible too.
  const bool pyramid = o.cone_model == ConeModel::kPyramid || elastic;
  const bool outer = elastic && o.cone_model == ConeModel::kSecondOrder;
  const int sides = outer ? o.elastic_outer_sides : pyramid ? o.pyramid_sides : 0;
  const bool bounded = K > 0 && std::isfinite(o.max_acceleration);
  const bool bound_linear = K > 0 && std::isfinite(o.max_linear_acceleration);
  const bool bound_angular = K > 0 && std::isfinite(o.max_angular_acceleration);
  const int part_rows = 3 * ((bound_linear ? 1 : 0) + (bound_angular ? 1 : 0));
  const int m = 12 + (pyramid ? sides * cone_contacts : 0) + part_rows + (bounded ? 1 : 0);
  // The cost is ½‖λ − λ^des‖² (same minimiser as ‖λ − λ^des‖²): P = I on the forces, which is
  // exactly the initial Hessian of quasi-Newton backends such as SLSQP, so they converge in a
  // few iterations instead of learning a factor of 2.
  const double cost_scale = 0.5 * (elastic ? o.elastic_weight : 1.0);
  const double fd = o.desired_normal_force;

  QpData qp;
  qp.name = elastic ? "hfvc_force_elastic" : "hfvc_force";
  qp.P = Eigen::MatrixXd::Zero(n, n);
  qp.q = Eigen::VectorXd::Zero(n);
  qp.A = Eigen::MatrixXd::Zero(m, n);
  qp.l = Eigen::VectorXd::Zero(m);
  qp.u = Eigen::VectorXd::Zero(m);
  qp.lb = Eigen::VectorXd::Constant(n, -kInf);
  qp.ub = Eigen::VectorXd::Constant(n, kInf);

  // Object balance: Σ J_λᵀλ − M·Σ w_k g_k = −F_gravity (rows 0–5).
  qp.l.head<6>() = -pr.gravity_wrench;
  qp.u.head<6>() = -pr.gravity_wrench;
  int cone_row = 12;
  // Inscribed pyramid: facets at μ·λ_n·cos(π/N) from the axis; circumscribed: at μ·λ_n.
  const double mu_cos = outer ? 1.0 : std::cos(M_PI / std::max(sides, 1));
  auto add_cone = [&](int first, double mu) {
    // first = normal component, first+1/first+2 = tangents.
    if (pyramid) {
      for (int k = 0; k < sides; ++k) {
        const double th = (2 * k + 1) * M_PI / sides;
        qp.A(cone_row, first + 1) = std::cos(th);
        qp.A(cone_row, first + 2) = std::sin(th);
        qp.A(cone_row, first) = -mu * mu_cos;
        qp.l(cone_row) = -kInf;
        qp.u(cone_row) = 0;
        ++cone_row;
      }
    } else {
      SecondOrderCone c;
      c.G = Eigen::MatrixXd::Zero(2, n);
      c.G(0, first + 1) = 1;
      c.G(1, first + 2) = 1;
      c.h = Eigen::VectorXd::Zero(2);
      c.c = Eigen::VectorXd::Zero(n);
      c.c(first) = mu;
      qp.cones.push_back(std::move(c));
    }
  };

  for (size_t i = 0; i < s.env.size(); ++i) {
    const ContactFrame& f = s.env[i];
    const int j = L.env[i];
    qp.lb(j) = 0;
    if (s.env_modes[i] == ContactMode::kSticking) {
      qp.A.block<6, 1>(0, j) = column(f.point, f.normal);
      qp.A.block<6, 1>(0, j + 1) = column(f.point, f.t1);
      qp.A.block<6, 1>(0, j + 2) = column(f.point, f.t2);
      for (int k = 0; k < 3; ++k) qp.P(j + k, j + k) = 2 * cost_scale;
      qp.q(j) = -2 * fd * cost_scale;
      add_cone(j, pr.env_friction);
    } else {
      const Eigen::Vector3d d = f.normal - pr.env_friction * pr.slip[i];
      qp.A.block<6, 1>(0, j) = column(f.point, d);
      // ‖λ_n·d − f_d·n‖² = λ_n²‖d‖² − 2 f_d λ_n (d·n = 1) + f_d².
      qp.P(j, j) = 2 * d.squaredNorm() * cost_scale;
      qp.q(j) = -2 * fd * cost_scale;
    }
    qp.r += fd * fd * cost_scale;
  }
  for (size_t k = 0; k < s.hand.size(); ++k) {
    const ContactFrame& f = s.hand[k];
    const int j = L.hand + 3 * static_cast<int>(k);
    const Eigen::Vector3d& q = s.hand_local[k];
    const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                     Eigen::Vector3d::UnitY()};
    qp.A.block<6, 1>(0, j) = column(f.point, f.normal);
    qp.A.block<6, 1>(0, j + 1) = column(f.point, f.t1);
    qp.A.block<6, 1>(0, j + 2) = column(f.point, f.t2);
    // Hand balance rows 6–11: Tᵀη − J_hᵀλ_h = 0, the wrench the hand passes to the object,
    // expressed in H about its origin.
    for (int c = 0; c < 3; ++c) {
      qp.A.block<6, 1>(6, j + c) = -column(q, axes[c]);
      qp.P(j + c, j + c) = 2 * cost_scale;
    }
    qp.lb(j) = 0;
    add_cone(j, pr.hand_friction);
  }
  qp.A.block<6, 6>(6, L.eta) = pr.T.transpose();
  // Tiny curvature on η and w makes P positive definite (what dual active-set backends need);
  // η is pinned by the hand balance, so its term only weighs the hand wrench by ε more. In the
  // elastic QP both use the elastic weight, so they cannot buy slack.
  const double eta_reg = elastic ? o.elastic_weight : o.eta_regularisation;
  const double w_reg = elastic ? o.elastic_weight : o.weight_regularisation;
  for (int k = 0; k < 6; ++k) qp.P(L.eta + k, L.eta + k) = eta_reg;
  for (int k = 0; k < K; ++k) {
    qp.A.block<6, 1>(0, L.weights + k) = -pr.inertia * pr.generators[k];
    qp.lb(L.weights + k) = 0;
    qp.P(L.weights + k, L.weights + k) = w_reg;
  }
  // Rows after the cones: −bound ≤ (Σ w_k g_k)_i ≤ bound per bounded component.
  int part_row = cone_row;
  auto bound_part = [&](int first, double bound) {
    for (int i = first; i < first + 3; ++i, ++part_row) {
      for (int k = 0; k < K; ++k) qp.A(part_row, L.weights + k) = pr.generators[k](i);
      qp.l(part_row) = -bound;
      qp.u(part_row) = bound;
    }
  };
  if (bound_linear) bound_part(0, o.max_linear_acceleration);
  if (bound_angular) bound_part(3, o.max_angular_acceleration);
  if (bounded) {  // the last row: Σ w_k ≤ max_acceleration
    qp.A.block(m - 1, L.weights, 1, K).setOnes();
    qp.l(m - 1) = -kInf;
    qp.u(m - 1) = o.max_acceleration;
  }
  if (elastic) {
    qp.A.block(0, L.slack, 12, 12).setIdentity();
    for (int k = 0; k < 12; ++k) qp.P(L.slack + k, L.slack + k) = 1;  // ½‖s‖²
  }
  return qp;
}

}  // namespace

const char* to_string(ConeModel model) {
  return model == ConeModel::kSecondOrder ? "soc" : "pyramid";
}

std::vector<Vector6d> acceleration_generators(const Vector6d& v_o,
                                              const Eigen::MatrixXd& motion_basis,
                                              const ForceQpOptions& options) {
  std::vector<Vector6d> out;
  const double speed = v_o.norm();
  if (options.quasi_static || speed < 1e-12) return out;
  const Vector6d v_hat = v_o / speed;
  if (options.acceleration_half_angle <= 0) return {v_hat};
  // Orthonormal directions of the mode-keeping motions, orthogonal to v̂ (Gram–Schmidt with a
  // second pass; columns that vanish are the direction of v̂ itself).
  std::vector<Vector6d> dirs;
  for (Eigen::Index c = 0; c < motion_basis.cols(); ++c) {
    Vector6d e = motion_basis.col(c);
    for (int pass = 0; pass < 2; ++pass) {
      e -= e.dot(v_hat) * v_hat;
      for (const Vector6d& d : dirs) e -= e.dot(d) * d;
    }
    if (e.norm() > 1e-6) dirs.push_back(e.normalized());
  }
  if (dirs.empty()) return {v_hat};
  const double t = std::tan(options.acceleration_half_angle);
  for (const Vector6d& d : dirs) {
    out.push_back((v_hat + t * d).normalized());
    out.push_back((v_hat - t * d).normalized());
  }
  return out;
}

QpData build_force_qp(const ForceQpProblem& problem, const ForceQpOptions& options,
                      ForceQpLayout* layout) {
  return build(problem, options, false, layout);
}

QpData build_elastic_force_qp(const ForceQpProblem& problem, const ForceQpOptions& options,
                              ForceQpLayout* layout) {
  return build(problem, options, true, layout);
}

Eigen::VectorXd force_qp_start(const ForceQpProblem& pr, const ForceQpOptions& o,
                               const ForceQpLayout& L) {
  const ContactState& s = *pr.state;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(L.num_variables);
  const double fn = o.desired_normal_force > 0 ? o.desired_normal_force : 1.0;
  for (size_t i = 0; i < s.env.size(); ++i) x(L.env[i]) = fn;
  Vector6d w = Vector6d::Zero();
  for (size_t k = 0; k < s.hand.size(); ++k) {
    x(L.hand + 3 * static_cast<int>(k)) = fn;
    const Eigen::Vector3d f(0, 0, fn);
    w.head<3>() += f;
    w.tail<3>() += s.hand_local[k].cross(f);
  }
  x.segment<6>(L.eta) = pr.T * w;  // Tᵀη = w with T orthonormal
  return x;
}

ForceSolution decode_force_solution(const ForceQpProblem& pr, const ForceQpLayout& L,
                                    const Eigen::VectorXd& x) {
  const ContactState& s = *pr.state;
  ForceSolution out;
  for (size_t i = 0; i < s.env.size(); ++i) {
    const ContactFrame& f = s.env[i];
    const int j = L.env[i];
    if (s.env_modes[i] == ContactMode::kSticking)
      out.env_force.push_back(x(j) * f.normal + x(j + 1) * f.t1 + x(j + 2) * f.t2);
    else
      out.env_force.push_back(x(j) * (f.normal - pr.env_friction * pr.slip[i]));
  }
  for (size_t k = 0; k < s.hand.size(); ++k) {
    const int j = L.hand + 3 * static_cast<int>(k);
    out.hand_force.emplace_back(x(j + 1), x(j + 2), x(j));
  }
  out.eta = x.segment<6>(L.eta);
  const int K = static_cast<int>(pr.generators.size());
  out.weights = x.segment(L.weights, K);
  for (int k = 0; k < K; ++k) out.acceleration += out.weights(k) * pr.generators[k];
  if (L.slack >= 0) out.max_slack = x.segment(L.slack, 12).lpNorm<Eigen::Infinity>();
  return out;
}

}  // namespace shelfplan
