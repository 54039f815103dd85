#pragma once
// Physical checks of an HFVC command, computed in the WORLD frame from first principles
// (material-point velocities, Newton–Euler about the centroid), independently of both the
// object-frame QP assembly and the solver. They are the diagnostics of HfvcCommand.
#include <vector>

#include "geometry/pose.h"
#include "optim/hfvc/contact_jacobian.h"

namespace shelfplan {

struct HfvcCheckInput {
  const ContactState* state = nullptr;  // object-frame contacts at `current`
  Pose current = Pose::Identity();      // W_T_O
  Vector6d v_o = Vector6d::Zero();      // O body twist
  Vector6d v_h = Vector6d::Zero();      // H body twist
  Matrix6d T = Matrix6d::Identity();
  Vector6d eta = Vector6d::Zero();                // [η_f; reaction]
  std::vector<Eigen::Vector3d> env_force_world;   // per state.env entry
  std::vector<Eigen::Vector3d> hand_force_world;  // per state.hand entry
  Vector6d acceleration = Vector6d::Zero();       // O
  Eigen::VectorXd weights;                        // acceleration cone weights
  double mass = 0;
  Matrix6d inertia = Matrix6d::Identity();
  double gravity = 9.81;
  double env_friction = 0, hand_friction = 0;
};

// Largest world-frame velocity of a sticking material point, normal velocity of a sliding one,
// and relative velocity of the object and hand at each hand point.
double velocity_residual(const HfvcCheckInput& in);
// Newton–Euler residual of the object about its centroid, world frame (Coriolis ignored, as in
// the quasi-dynamic model).
double wrench_residual(const HfvcCheckInput& in);
// Tᵀη against the wrench the hand points pass to the object, in H about its origin.
double hand_residual(const HfvcCheckInput& in);
// Exact Coulomb cones (‖f_t‖ ≤ μ f_n, f_n ≥ 0); sliding contacts on the boundary with friction
// opposite to the slip of the material point; acceleration weights non-negative.
double max_cone_violation(const HfvcCheckInput& in);

}  // namespace shelfplan
