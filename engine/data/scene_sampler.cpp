#include "engine/data/scene_sampler.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "geometry/catalogue.h"

namespace shelfplan {
namespace {

// Regions along a wall the shelf type actually has.
std::vector<FloorRegion> wall_regions(const ShelfWalls& w) {
  std::vector<FloorRegion> r;
  if (w.back) r.push_back(FloorRegion::kNearBack);
  if (w.left) r.push_back(FloorRegion::kNearLeft);
  if (w.right) r.push_back(FloorRegion::kNearRight);
  if (w.back && w.left) r.push_back(FloorRegion::kCornerLeft);
  if (w.back && w.right) r.push_back(FloorRegion::kCornerRight);
  return r;
}

template <typename T>
const T& pick(const std::vector<T>& v, std::mt19937_64& rng) {
  return v[std::uniform_int_distribution<size_t>(0, v.size() - 1)(rng)];
}

}  // namespace

double distance_to_nearest_wall(const Shelf& shelf, const Primitive& primitive, const Pose& pose) {
  Eigen::Vector3d lo, hi;
  world_bounds(primitive, pose, &lo, &hi);
  double d = std::numeric_limits<double>::infinity();
  if (shelf.walls.back) d = std::min(d, shelf.depth() / 2 - hi.x());
  if (shelf.walls.left) d = std::min(d, shelf.width() / 2 - hi.y());
  if (shelf.walls.right) d = std::min(d, lo.y() + shelf.width() / 2);
  return d;
}

SampledScene sample_scene(const SceneSamplerOptions& o, std::mt19937_64& rng) {
  const std::vector<std::string> types = o.shelf_types.empty() ? shelf_type_names() : o.shelf_types;
  const std::vector<std::string> objects = o.objects.empty() ? catalogue_names() : o.objects;
  std::uniform_real_distribution<double> uni(0, 1);
  SampledScene s;
  s.shelf.type = pick(types, rng);
  s.shelf.walls = walls_of_type(s.shelf.type);
  s.shelf.friction = o.shelf_friction;
  const std::string& name = pick(objects, rng);
  const auto entry = find_catalogue_entry(name);
  if (!entry) throw std::invalid_argument("unknown catalogue object '" + name + "'");
  s.object.name = entry->name;
  s.object.scale = random_scale(entry->primitive.type, rng, o.scale_lo, o.scale_hi);
  s.object.primitive = scaled(entry->primitive, s.object.scale);
  // Same material: the mass scales with the volume.
  s.object.mass = entry->mass * s.object.scale.prod();
  s.object.friction = o.shelf_friction;

  const std::vector<FloorRegion> near = wall_regions(s.shelf.walls);
  for (int attempt = 0;; ++attempt) {
    Placement& pl = s.placement;
    pl.stable_pose = pick(s.object.primitive.stable_pose_names(), rng);
    s.axis_aligned = uni(rng) < o.axis_aligned_probability;
    pl.yaw = s.axis_aligned ? M_PI / 2 * std::uniform_int_distribution<int>(0, 3)(rng)
                            : 2 * M_PI * uni(rng);
    const bool want_wall = !near.empty() && uni(rng) < o.near_wall_probability;
    const FloorRegion region = want_wall ? pick(near, rng) : FloorRegion::kMiddle;
    s.region = to_string(region);
    Eigen::Vector3d lo, hi;
    world_bounds(s.object.primitive, placement_pose(s.object.primitive, pl), &lo, &hi);
    const Eigen::Vector2d half = 0.5 * (hi - lo).head<2>();
    const double gap = o.wall_gap_lo + (o.wall_gap_hi - o.wall_gap_lo) * uni(rng);
    pl.position = floor_position(s.shelf, region, half, gap);
    const double xmax = s.shelf.depth() / 2 - half.x(), ymax = s.shelf.width() / 2 - half.y();
    // Slide along the wall (or anywhere in the middle) so placements cover the floor.
    auto along = [&](double m) { return (2 * uni(rng) - 1) * std::max(0.0, m); };
    switch (region) {
      case FloorRegion::kNearBack:
        pl.position.y() = along(ymax - gap);
        break;
      case FloorRegion::kNearLeft:
      case FloorRegion::kNearRight:
        pl.position.x() = along(xmax - gap);
        break;
      case FloorRegion::kMiddle:
        pl.position = {along(xmax - o.middle_clearance), along(ymax - o.middle_clearance)};
        break;
      default:
        break;
    }
    s.pose = placement_pose(s.object.primitive, pl);
    if (placement_violation(s.shelf, s.object.primitive, s.pose).empty()) break;
    if (attempt > 100)
      throw std::invalid_argument("no valid placement of " + name + " on a " + s.shelf.type +
                                  " shelf after 100 attempts");
  }
  s.near_wall =
      distance_to_nearest_wall(s.shelf, s.object.primitive, s.pose) <= o.near_wall_distance;
  return s;
}

}  // namespace shelfplan
