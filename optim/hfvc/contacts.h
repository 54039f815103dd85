#pragma once
// Contacts of an HFVC problem: the object–environment contacts with their modes, and the
// robot–object (hand) contact.
//
// Environment contacts are sample points of the object (Primitive::model_points(): cuboid
// corners, cylinder rim rings; optionally the surface grid of geometry/contact_grid.h) that lie
// within a tolerance of a shelf plane, with that plane's normal. Their mode comes from comparing
// the world position of the same material point at the current and the subgoal pose:
//   distance to the plane grows by more than separation_tolerance  → separating (no rows)
//   else the displacement along the plane is at most stick_tolerance → sticking (3 rows)
//   else                                                            → sliding (1 normal row)
// A point that would sink into the plane stays in contact (sticking or sliding): the velocity
// QP then removes the penetrating part of the motion instead of pretending the plane is not there.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"

namespace shelfplan {

enum class ContactMode { kSticking, kSliding, kSeparating };
// "sticking", "sliding", "separating".
const char* to_string(ContactMode mode);

struct ContactOptions {
  double contact_tolerance = 2e-3;  // m: a sample this close to a plane (or inside it) touches it
  double separation_tolerance = 5e-4;  // m: growth of the plane distance that counts as leaving
  double stick_tolerance = 5e-4;       // m: in-plane displacement that still counts as sticking
  bool surface_grid = false;           // also sample the 24/46 surface-grid points
};

struct EnvironmentContact {
  std::string plane;             // "floor", "back", "left", "right", "top"
  Eigen::Vector3d object_point;  // object frame (material point of the object)
  Eigen::Vector3d world_point;   // world frame at the current pose
  Eigen::Vector3d normal;        // world frame, unit, pointing into free space (onto the object)
  ContactMode mode = ContactMode::kSticking;
  Eigen::Vector3d displacement;  // world, current → subgoal position of the material point
  double distance = 0;           // signed distance to the plane at the current pose
  double subgoal_distance = 0;   // the same at the subgoal pose
};

// Every sample of `primitive` at `current` within contact_tolerance of a plane of `planes`, one
// entry per (sample, plane) pair, classified against `subgoal`.
std::vector<EnvironmentContact> find_environment_contacts(const Primitive& primitive,
                                                          const Pose& current, const Pose& subgoal,
                                                          const std::vector<Plane>& planes,
                                                          const ContactOptions& options = {});

// The robot–object contact: one sticking point, or a small sticking patch of ≥ 3 points, on the
// object's surface. The hand frame H has its origin at `point` and its z axis along −normal
// (into the object, the direction in which the hand can push); HFVC commands are expressed in H.
struct HandContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // object frame, on the surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // object frame, outward surface normal
  // Patch points in the hand frame (z = 0, in the tangent plane); empty or {0} = a point contact.
  std::vector<Eigen::Vector3d> patch;

  // A point contact, or a patch of `count` points on a circle of `radius` around `point`.
  static HandContact at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  static HandContact patch_at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                              double radius, int count);

  // Contact points in the hand frame (the single origin for a point contact).
  std::vector<Eigen::Vector3d> points() const;
  int num_points() const { return patch.empty() ? 1 : static_cast<int>(patch.size()); }
  // O_T_H: object-from-hand transform. x_H is the object axis least aligned with the normal,
  // projected on the tangent plane, so the frame is a deterministic function of the normal.
  Pose object_from_hand() const;
};

// Why the hand cannot touch the object there at `current` ("" when it can): a hand point lies
// within `tolerance` of a shelf plane (or behind it) on a face whose outward normal points
// into that plane (more than 60° from parallel), i.e. on a face that rests on the floor or
// leans on a wall: the hand would have to be inside the shelf.
std::string hand_contact_obstruction(const HandContact& hand, const Pose& current,
                                     const std::vector<Plane>& planes, double tolerance);

}  // namespace shelfplan
