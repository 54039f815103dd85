#pragma once
// Force QP (2) of HFVC synthesis, quasi-dynamic:
//   min ‖λ − λ^des‖²  over  x = [λ_e | λ_h | η | w]
//   s.t.  friction cones on sticking environment contacts and every hand point
//         (second-order cones, or inscribed pyramids with N ≥ 4 sides),
//         Σ J_λᵀλ + F_gravity = M_o·a,  a = Σ w_k g_k,  w ≥ 0   (object, body frame O)
//         Tᵀη = J_hᵀλ_h                                          (hand, frame H)
// λ_e: sticking contact 3 components (normal, t1, t2); sliding contact 1 component λ_n ≥ 0 with
// the force λ_n·(n − μ·ŝ) on the cone boundary opposing the slip ŝ. λ_h: 3 per hand point,
// (z_H, x_H, y_H). η = T·(hand wrench): η_f (n_f) is the force-control magnitude, the rest the
// passive reaction in the velocity-controlled directions. g_k generate a small polyhedral cone
// around v_o inside the motions that keep the environment modes (a cone that tips the
// acceleration out of a sticking contact would not be consistent with the mode). λ^des is a
// small normal force on every non-separating environment contact and 0 for the hand. The cost
// is built as ½‖λ − λ^des‖² (the same minimiser). η and w get tiny regularisers: η is pinned by
// Tᵀη = J_hᵀλ_h anyway, many weight vectors give the same a, and with them P is positive
// definite, which dual active-set backends need; the w term also prefers the quasi-static a.
#include <limits>
#include <vector>

#include "geometry/pose.h"
#include "optim/hfvc/contact_jacobian.h"
#include "optim/quadratic_program.h"

namespace shelfplan {

enum class ConeModel { kSecondOrder, kPyramid };
const char* to_string(ConeModel model);  // "soc", "pyramid"

struct ForceQpOptions {
  ConeModel cone_model = ConeModel::kPyramid;
  int pyramid_sides = 8;              // ≥ 4; inscribed, so it never exceeds the cone
  double desired_normal_force = 1.0;  // N, λ^des per non-separating env contact
  double acceleration_half_angle = 0.17453292519943295;  // rad (10°) of the cone around v_o
  bool quasi_static = false;                             // a = 0 (no generators)
  // Off by default (+inf): the quasi-dynamic model then admits any acceleration the forces
  // produce (a pivot on floor friction 0.1 was "ok" with α = 8.3 rad/s²). When finite, the row
  // Σ w_k ≤ max_acceleration bounds ‖a‖₂ of the 6-vector a = Σ w_k g_k (units m/s² and rad/s²
  // mixed; the g_k are unit and within acceleration_half_angle of v̂, so the bound is tight to
  // a factor cos(half angle)).
  double max_acceleration = std::numeric_limits<double>::infinity();
  // Per-part bounds, off by default: |a_i| ≤ max_linear_acceleration (m/s²) on each of the three
  // translational components of a in O, |a_i| ≤ max_angular_acceleration (rad/s²) on each
  // rotational one. Unlike the 6-vector bound they do not mix units, so the turn of a pivot can
  // be held near quasi-static without also holding a push's translation.
  double max_linear_acceleration = std::numeric_limits<double>::infinity();
  double max_angular_acceleration = std::numeric_limits<double>::infinity();
  double weight_regularisation = 1e-6;  // ½ε‖w‖² on the acceleration-cone weights
  double eta_regularisation = 1e-6;     // ½ε‖η‖² (η is pinned by Tᵀη = J_hᵀλ_h)
  double elastic_weight = 1e-8;         // weight of the original cost in the elastic QP
  int elastic_outer_sides = 16;         // circumscribed pyramid of the elastic QP (SOC)
};

// The data of one force QP.
struct ForceQpProblem {
  const ContactState* state = nullptr;
  std::vector<Eigen::Vector3d> slip;  // per env entry: unit slip direction (O) when sliding
  double env_friction = 0.5;
  double hand_friction = 0.5;
  Matrix6d T = Matrix6d::Identity();
  int n_f = 0;
  Matrix6d inertia = Matrix6d::Identity();
  Vector6d gravity_wrench = Vector6d::Zero();  // body wrench of gravity in O
  std::vector<Vector6d> generators;            // of the acceleration cone (empty: a = 0)
};

// Where each block of x lives.
struct ForceQpLayout {
  std::vector<int> env;  // offset of each env contact's first component
  int hand = 0;          // first hand component (3 per point)
  int eta = 0;           // 6 components
  int weights = 0;       // one per generator
  int slack = -1;        // elastic QP only: 12 slacks on the balance rows
  int num_variables = 0;
};

// Unit generators of {a = Σ w_k g_k, w ≥ 0}: v̂ ± tan(half_angle)·e_j normalised, for an
// orthonormal basis e_j of the part of `motion_basis` orthogonal to v̂. Empty when v_o = 0 or
// quasi_static.
std::vector<Vector6d> acceleration_generators(const Vector6d& v_o,
                                              const Eigen::MatrixXd& motion_basis,
                                              const ForceQpOptions& options);

QpData build_force_qp(const ForceQpProblem& problem, const ForceQpOptions& options,
                      ForceQpLayout* layout);
// The same with a slack s on each of the 12 balance rows and the cost ‖s‖² + ε·‖λ − λ^des‖²:
// always feasible; max|s| measures how far the force QP is from feasible. Its cones are always
// pyramids: the model's pyramid, or for second-order cones the circumscribed pyramid with
// elastic_outer_sides sides (a relaxation: slack in it proves the cone QP infeasible).
QpData build_elastic_force_qp(const ForceQpProblem& problem, const ForceQpOptions& options,
                              ForceQpLayout* layout);

// A starting point strictly inside every friction cone (λ_n = λ^des normal force, or 1 N on the
// hand, no friction), with η consistent with λ_h and no acceleration. Cone constraints written
// as ‖r‖² ≤ t² have no gradient at r = t = 0, where a start at x = 0 would put them.
Eigen::VectorXd force_qp_start(const ForceQpProblem& problem, const ForceQpOptions& options,
                               const ForceQpLayout& layout);

struct ForceSolution {
  std::vector<Eigen::Vector3d> env_force;    // per env entry, force on the object in O
  std::vector<Eigen::Vector3d> hand_force;   // per hand point, force on the object in H (x, y, z)
  Vector6d eta = Vector6d::Zero();           // [η_f; reaction in the T_v directions]
  Vector6d acceleration = Vector6d::Zero();  // a in O
  Eigen::VectorXd weights;
  double max_slack = 0;  // elastic QP only
};

ForceSolution decode_force_solution(const ForceQpProblem& problem, const ForceQpLayout& layout,
                                    const Eigen::VectorXd& x);

}  // namespace shelfplan
