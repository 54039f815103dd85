#pragma once
// The physical scene shared by every problem file: shelf, object and placements on the floor.
#include <string>

#include "geometry/primitive.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct ObjectSpec {
  std::string name = "box";  // catalogue name, or "cuboid"/"cylinder" for a plain primitive
  Primitive primitive;       // already scaled
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  double mass = 0.1;      // kg
  double friction = 0.5;  // Coulomb coefficient against the shelf
};

// A physically valid placement: a floor position, a yaw, and which face is down.
struct Placement {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // x, y on the shelf floor (m)
  double yaw = 0;                                      // rad, about world z
  std::string stable_pose = "z-";
};

// The pose that rests `primitive` on the floor as `placement` says.
Pose placement_pose(const Primitive& primitive, const Placement& placement);

// Why the object at `pose` is not inside the shelf's free space ("" when it is). Missing walls
// still bound the floor: an object must stand on it completely.
std::string placement_violation(const Shelf& shelf, const Primitive& primitive, const Pose& pose,
                                double tolerance = 1e-6);

}  // namespace shelfplan
