#pragma once
// The shelf: a floor plus any of back, left, right and top walls; the front is always open.
// World frame = shelf frame: origin at the centre of the inner floor surface, x into the shelf
// (towards the back wall), y to the left seen from the open front, z up. The inner free space
// is x in [-depth/2, depth/2], y in [-width/2, width/2], z in [0, height].
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace shelfplan {

struct ShelfWalls {
  bool back = true, left = true, right = true, top = true;
};

// A plane bounding free space: points x in free space satisfy normal . x >= offset.
struct Plane {
  std::string name;  // "floor", "back", "left", "right", "top"
  Eigen::Vector3d normal;
  double offset = 0;
  double signed_distance(const Eigen::Vector3d& x) const { return normal.dot(x) - offset; }
};

// A solid axis-aligned slab of the shelf (floor or a wall), for collision and rendering.
struct ShelfSlab {
  std::string name;
  Eigen::Vector3d center;
  Eigen::Vector3d size;  // full edge lengths
};

struct Shelf {
  std::string type = "full";
  ShelfWalls walls;
  // Inner free space: depth (x), width (y), height (z).
  Eigen::Vector3d inner_size{0.40, 0.60, 0.35};
  double wall_thickness = 0.02;
  double friction = 0.5;

  double depth() const { return inner_size.x(); }
  double width() const { return inner_size.y(); }
  double height() const { return inner_size.z(); }

  // Floor first, then the walls that exist.
  std::vector<Plane> planes() const;
  std::vector<ShelfSlab> slabs() const;
};

// Names accepted as a shelf type and the walls each has.
const std::vector<std::string>& shelf_type_names();
// Throws std::invalid_argument for an unknown name.
ShelfWalls walls_of_type(const std::string& type);

// Where on the floor to put an object, for generating scenes.
enum class FloorRegion { kMiddle, kNearBack, kNearLeft, kNearRight, kCornerLeft, kCornerRight };
const char* to_string(FloorRegion region);
// Centre (x, y) for an object whose half footprint is `half_xy` (world axes), `gap` from the
// walls named by the region (or from the floor edges when a wall is missing).
Eigen::Vector2d floor_position(const Shelf& shelf, FloorRegion region,
                               const Eigen::Vector2d& half_xy, double gap = 0.002);

}  // namespace shelfplan
