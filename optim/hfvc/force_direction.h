#pragma once
// Force direction of HFVC synthesis (maximum velocity control).
//
// Everything here lives in the 6-D space of hand body twists [v; ω] and hand wrenches [f; τ],
// both in the hand frame H (origin at the contact point, z into the object). Their Euclidean
// pairing is the power f·v + τ·ω, so "T_f orthogonal to v_h" means the controlled force does no
// work along the commanded motion and the force and velocity loops do not fight. The hand
// contact normal as a wrench direction is n_h = [0, 0, 1, 0, 0, 0]: a pure push along z_H
// through the contact point — which is why H sits at the contact (with the origin elsewhere the
// same push would carry a moment, and "closest to n_h" would depend on that lever arm).
//
// T_f is n_h projected on the orthogonal complement of v_h, normalised. When n_h ∥ v_h (within
// parallel_tolerance) there is no force direction: n_f = 0, n_v = 6 (a push). T_v completes T_f
// to an orthonormal basis, starting with v_h/‖v_h‖ so that η_v = T_v·v_h = (‖v_h‖, 0, …, 0) when
// the hand moves, and T_vᵀη_v = v_h always.
#include "geometry/pose.h"

namespace shelfplan {

struct ForceDirection {
  int n_f = 0;                        // 0 or 1
  Matrix6d T = Matrix6d::Identity();  // rows: T_f (n_f rows), then T_v (6 − n_f rows)
};

// parallel_tolerance: angle (rad) between n_h and ±v_h below which the push case is taken.
ForceDirection compute_force_direction(const Vector6d& v_h, const Vector6d& n_h,
                                       double parallel_tolerance);

}  // namespace shelfplan
