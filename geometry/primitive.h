#pragma once
// Object primitives (cuboid, cylinder) and their stable resting poses.
// Object frame: origin at the centroid, cuboid edges along the axes, cylinder axis along z.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace shelfplan {

enum class PrimitiveType { kCuboid, kCylinder };

const char* to_string(PrimitiveType type);

// A way the object can rest on a plane: which object-frame direction points down, and the
// object-to-world rotation that puts it down at zero yaw.
struct StablePose {
  std::string name;          // "z-" = the face whose outward normal is -z rests on the floor
  Eigen::Vector3d down;      // object-frame unit vector that points to the floor
  Eigen::Matrix3d rotation;  // R with R * down = (0, 0, -1)
  double center_height = 0;  // height of the centroid above the support plane
};

struct Primitive {
  PrimitiveType type = PrimitiveType::kCuboid;
  // Cuboid: full edge lengths along x, y, z. Cylinder: (diameter, diameter, height).
  Eigen::Vector3d size = Eigen::Vector3d::Ones() * 0.05;

  static Primitive cuboid(double x, double y, double z);
  static Primitive cylinder(double radius, double height);

  double radius() const { return 0.5 * size.x(); }
  double height() const { return size.z(); }
  Eigen::Vector3d half_extents() const { return 0.5 * size; }
  double volume() const;

  // Cuboid: the six faces. Cylinder: "z-" (upright), "z+" (upside down), "side" (lying on its
  // side, axis along world x at zero yaw).
  std::vector<StablePose> stable_poses() const;
  // Throws std::invalid_argument when `name` is not one of stable_poses().
  StablePose stable_pose(const std::string& name) const;
  std::vector<std::string> stable_pose_names() const;

  // Half-width of the primitive along a unit direction given in the object frame (support
  // function of the centred shape): the distance from the centroid to the farthest point.
  double support(const Eigen::Vector3d& direction) const;

  // Corners of the bounding box (cuboid) or a ring sampling of the rims (cylinder), in the
  // object frame: the points used for ADD and for the world bounding box.
  std::vector<Eigen::Vector3d> model_points() const;
};

// Axis-aligned bounds of the primitive placed at `pose`.
void world_bounds(const Primitive& p, const Pose& pose, Eigen::Vector3d* lo, Eigen::Vector3d* hi);

// Scales a primitive per axis; for a cylinder x and y must agree (the diameter scales by x).
Primitive scaled(const Primitive& p, const Eigen::Vector3d& scale);

}  // namespace shelfplan
