#include "geometry/shelf.h"

#include <stdexcept>

namespace shelfplan {

namespace {
struct TypeEntry {
  const char* name;
  ShelfWalls walls;
};
// back, left, right, top
const TypeEntry kTypes[] = {
    {"full", {true, true, true, true}},           {"no_top", {true, true, true, false}},
    {"back", {true, false, false, false}},        {"corner_left", {true, true, false, false}},
    {"corner_right", {true, false, true, false}}, {"sides", {false, true, true, false}},
    {"floor", {false, false, false, false}},
};
}  // namespace

const std::vector<std::string>& shelf_type_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& t : kTypes) n.emplace_back(t.name);
    return n;
  }();
  return names;
}

ShelfWalls walls_of_type(const std::string& type) {
  for (const auto& t : kTypes)
    if (type == t.name) return t.walls;
  throw std::invalid_argument("unknown shelf type '" + type + "'");
}

std::vector<Plane> Shelf::planes() const {
  const Eigen::Vector3d h = 0.5 * inner_size;
  std::vector<Plane> out;
  out.push_back({"floor", Eigen::Vector3d::UnitZ(), 0.0});
  if (walls.back) out.push_back({"back", -Eigen::Vector3d::UnitX(), -h.x()});
  if (walls.left) out.push_back({"left", -Eigen::Vector3d::UnitY(), -h.y()});
  if (walls.right) out.push_back({"right", Eigen::Vector3d::UnitY(), -h.y()});
  if (walls.top) out.push_back({"top", -Eigen::Vector3d::UnitZ(), -inner_size.z()});
  return out;
}

std::vector<ShelfSlab> Shelf::slabs() const {
  const double t = wall_thickness, D = depth(), W = width(), H = height();
  const double outer_w = W + 2 * t;
  std::vector<ShelfSlab> out;
  out.push_back({"floor", {t / 2, 0, -t / 2}, {D + t, outer_w, t}});
  if (walls.back) out.push_back({"back", {D / 2 + t / 2, 0, H / 2}, {t, outer_w, H}});
  if (walls.left) out.push_back({"left", {0, W / 2 + t / 2, H / 2}, {D, t, H}});
  if (walls.right) out.push_back({"right", {0, -W / 2 - t / 2, H / 2}, {D, t, H}});
  if (walls.top) out.push_back({"top", {t / 2, 0, H + t / 2}, {D + t, outer_w, t}});
  return out;
}

const char* to_string(FloorRegion region) {
  switch (region) {
    case FloorRegion::kMiddle:
      return "middle";
    case FloorRegion::kNearBack:
      return "near_back";
    case FloorRegion::kNearLeft:
      return "near_left";
    case FloorRegion::kNearRight:
      return "near_right";
    case FloorRegion::kCornerLeft:
      return "corner_left";
    case FloorRegion::kCornerRight:
      return "corner_right";
  }
  return "?";
}

Eigen::Vector2d floor_position(const Shelf& shelf, FloorRegion region,
                               const Eigen::Vector2d& half_xy, double gap) {
  const double xmax = shelf.depth() / 2 - half_xy.x() - gap;
  const double ymax = shelf.width() / 2 - half_xy.y() - gap;
  switch (region) {
    case FloorRegion::kMiddle:
      return {0, 0};
    case FloorRegion::kNearBack:
      return {xmax, 0};
    case FloorRegion::kNearLeft:
      return {0, ymax};
    case FloorRegion::kNearRight:
      return {0, -ymax};
    case FloorRegion::kCornerLeft:
      return {xmax, ymax};
    case FloorRegion::kCornerRight:
      return {xmax, -ymax};
  }
  return {0, 0};
}

}  // namespace shelfplan
