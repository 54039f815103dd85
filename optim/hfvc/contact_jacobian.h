#pragma once
// Contact frames and Jacobians of the object–environment and hand–object contacts.
//
// Frames. Object twists v_o = [v; ω] are body twists in the object frame O (origin at the
// centroid). Hand twists v_h are body twists in the hand frame H of HandContact (origin at the
// hand contact point, z into the object). Contact forces are forces ON THE OBJECT.
//
// One row serves both velocity and force: for a unit direction d at an object-frame point p,
//   row(p, d) = [dᵀ, (p × d)ᵀ]
// gives d · (velocity of the material point p) = row · v_o, and the body wrench [d; p × d] of a
// unit force along d at p is rowᵀ. So N (velocity constraints) and J_λᵀ (forces → wrench) are
// the same matrix, transposed: the power λᵀ(J_o v_o − J_h v_h) of the contact forces is zero for
// every motion that respects the contacts.
#include <Eigen/Core>
#include <vector>

#include "geometry/pose.h"
#include "optim/hfvc/contacts.h"

namespace shelfplan {

using Row6d = Eigen::Matrix<double, 1, 6>;

Row6d point_row(const Eigen::Vector3d& p, const Eigen::Vector3d& d);

// (t1, t2) completing the unit normal n to a right-handed orthonormal frame (n, t1, t2).
void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d* t1, Eigen::Vector3d* t2);

// A contact point and its frame, all in the object frame. Forces are ordered (normal, t1, t2);
// `normal` is the direction in which the contact can push the object.
struct ContactFrame {
  Eigen::Vector3d point, normal, t1, t2;
};

// The contacts of one control step, in the object frame at the current pose.
struct ContactState {
  std::vector<ContactFrame> env;            // non-separating environment contacts
  std::vector<ContactMode> env_modes;       // kSticking or kSliding, per env entry
  std::vector<int> env_source;              // index into the EnvironmentContact list
  std::vector<ContactFrame> hand;           // hand points: normal = z_H, t1 = x_H, t2 = y_H
  std::vector<Eigen::Vector3d> hand_local;  // the same points in the hand frame
  Pose object_from_hand = Pose::Identity();

  int num_velocity_rows() const;  // 3 per sticking env point and hand point, 1 per sliding
};

// The contact state at `current`. Sticking environment contacts are fixed in the world (the
// reference's assumption): their object-frame point is current⁻¹·world_point. Sliding contacts
// slide, so the world point would drift off the object: their object-frame (material) point is
// kept instead. Normals are fixed in the world, expressed in the object frame.
ContactState make_contact_state(const std::vector<EnvironmentContact>& contacts,
                                const HandContact& hand, const Pose& current);

// N (num_velocity_rows × 12) with N·[v_o; v_h] = 0 exactly for motions that keep the modes:
// sticking env: 3 rows, sliding env: the normal row, each hand point: 3 rows
// row(c_k, a_j)·v_o − [e_jᵀ, (q_k × e_j)ᵀ]·v_h with a_j the hand axes in O and q_k the point in H.
void velocity_constraints(const ContactState& state, Eigen::MatrixXd* N);

// Orthonormal rows spanning the row space of N (rank-revealing QR): the same constraint set,
// without the redundancy of e.g. four sticking corners (12 rows of rank 6), which some backends
// cannot take.
Eigen::MatrixXd independent_rows(const Eigen::MatrixXd& N, double tolerance = 1e-10);

// Orthonormal basis (6 × k) of the object twists that keep every environment contact mode
// (the null space of the object part of the environment rows).
Eigen::MatrixXd environment_motion_basis(const ContactState& state);

// Spatial inertia of a uniform primitive about its centroid in the object frame:
// diag(m·I₃, I_c).
Matrix6d spatial_inertia(const Primitive& primitive, double mass);

}  // namespace shelfplan
