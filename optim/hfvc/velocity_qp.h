#pragma once
// Velocity QP (1) of HFVC synthesis:
//   min ‖W(v_o^des − v_o)‖² + ε‖v_h‖²   s.t.  N·[v_o; v_h] = 0
// over x = [v_o; v_h] (object body twist in O, hand body twist in H). W = diag(1,1,1,w,w,w)
// weighs rotation against translation (w in metres per radian; the reference uses 1). The
// small ε makes the problem strictly convex: a point contact leaves the hand's rotation free,
// and ε picks the hand twist with no rotation.
#include "geometry/pose.h"
#include "optim/quadratic_program.h"

namespace shelfplan {

struct VelocityQpOptions {
  double hand_regularisation = 1e-6;  // ε
  double angular_weight = 1.0;        // w (m/rad)
};

// v_o^des = log(T_O⁻¹·T_sg): the body twist that reaches the subgoal in unit time (one Euler
// step of the SE(3) exponential).
Vector6d desired_object_twist(const Pose& current, const Pose& subgoal);

// `rows` must be independent (independent_rows() of the velocity constraints).
QpData build_velocity_qp(const Eigen::MatrixXd& rows, const Vector6d& v_des,
                         const VelocityQpOptions& options = {});

}  // namespace shelfplan
