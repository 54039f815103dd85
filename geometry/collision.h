#pragma once
// Collision and distance queries with FCL: the object (a primitive at a pose) against the shelf
// slabs, and a parallel-gripper model against the shelf and the object. Used to filter HFVC
// subgoals, contact points and grasps. FCL stays in collision.cpp.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"

namespace shelfplan {

enum class ShapeKind { kBox, kCylinder, kCapsule };

// One solid, world frame. Cylinder and capsule axes are the local z axis. (Not named
// CollisionShape: sim/robot_model.h has a link-frame shape of that name.)
struct CollisionSolid {
  std::string name;
  ShapeKind kind = ShapeKind::kBox;
  Pose pose = Pose::Identity();  // centre of the shape
  // Box: full edge lengths. Cylinder: (2r, 2r, height). Capsule: (2r, 2r, length of the
  // segment between the two hemisphere centres).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();

  static CollisionSolid box(std::string name, const Pose& pose, const Eigen::Vector3d& size);
  static CollisionSolid cylinder(std::string name, const Pose& pose, double radius, double height);
  static CollisionSolid capsule(std::string name, const Pose& pose, double radius,
                                double segment_length);
};

CollisionSolid primitive_shape(const Primitive& primitive, const Pose& pose,
                               std::string name = "object");
// The shelf's floor and wall slabs as boxes named "floor", "back", ...
std::vector<CollisionSolid> shelf_shapes(const Shelf& shelf);

// A parallel gripper (Franka Hand dimensions by default): a palm box and two finger boxes.
// TCP frame: origin midway between the finger pads, z = approach direction (from the palm
// towards the fingertips), y = closing direction (the fingers move along +-y), x = y cross z.
// The palm spans z in [-flange_to_tcp, finger_base_z()], the fingers z in
// [finger_base_z(), tip_beyond_tcp]; the inner finger faces are at y = +-opening/2.
struct GripperModel {
  Eigen::Vector2d palm_xy{0.063, 0.204};             // palm extent along x and y (m)
  Eigen::Vector3d finger_size{0.020, 0.018, 0.054};  // x width, y thickness, z length (m)
  double flange_to_tcp = 0.1034;  // m, the flange (palm top) is this far behind the TCP
  double tip_beyond_tcp = 0.010;  // m, fingertips reach this far past the TCP along z
  double opening = 0.08;          // m, gap between the inner finger faces, in [0, max_opening]
  double max_opening = 0.08;

  double finger_base_z() const { return tip_beyond_tcp - finger_size.z(); }
  // Palm and fingers at the given TCP pose, named "palm", "finger_left" (+y), "finger_right".
  std::vector<CollisionSolid> shapes(const Pose& tcp) const;
  // Centre of each finger box in the TCP frame (side +1 = left/+y, -1 = right/-y).
  Eigen::Vector3d finger_center(int side) const;
  Eigen::Vector3d palm_center() const;
  Eigen::Vector3d palm_size() const;
};

struct CollisionRequest {
  // Penetration up to this depth counts as touching, not colliding: an object resting on the
  // floor or pressed against a wall is not in collision (m).
  double contact_tolerance = 1e-4;
  // Also compute the minimum distance and the nearest points (costs one distance query per
  // pair that does not touch); when false, far pairs are rejected by their bounding boxes.
  bool compute_distance = true;
};

struct CollisionResult {
  bool in_collision = false;
  // Smallest distance over all pairs (m); negative = -penetration depth of the deepest pair.
  // +infinity when compute_distance is false and nothing touches.
  double distance = std::numeric_limits<double>::infinity();
  double penetration_depth = 0;  // largest penetration depth FCL reports over the pairs (m)
  std::string shape_a, shape_b;  // the pair that gives `distance`
  // Nearest points of that pair (world), or FCL's contact point for both when penetrating.
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero(), point_b = Eigen::Vector3d::Zero();
  // False when the nearest pair touches exactly (FCL gives no points then).
  bool points_known = false;
  int pairs_checked = 0;
};

// Every shape of `a` against every shape of `b`.
CollisionResult check_collision(const std::vector<CollisionSolid>& a,
                                const std::vector<CollisionSolid>& b,
                                const CollisionRequest& request = {});

CollisionResult check_object_shelf(const Shelf& shelf, const Primitive& primitive, const Pose& pose,
                                   const CollisionRequest& request = {});
CollisionResult check_gripper_shelf(const Shelf& shelf, const GripperModel& gripper,
                                    const Pose& tcp, const CollisionRequest& request = {});
CollisionResult check_gripper_object(const GripperModel& gripper, const Pose& tcp,
                                     const Primitive& primitive, const Pose& pose,
                                     const CollisionRequest& request = {});

}  // namespace shelfplan
