#pragma once
// Random start scenes for data generation (appendix D.1 of the reference): a shelf type, a
// catalogue object scaled non-uniformly per principal axis, a random stable pose, near a wall
// with probability 0.7 (else in the middle of the floor), axis-aligned with probability 0.7.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "geometry/scene.h"

namespace shelfplan {

struct SceneSamplerOptions {
  std::vector<std::string> shelf_types;  // empty: every shelf_type_names()
  std::vector<std::string> objects;      // empty: every catalogue object
  double scale_lo = 0.6, scale_hi = 1.3;
  double near_wall_probability = 0.7;
  double axis_aligned_probability = 0.7;
  // m, object to the wall when near one: touching it within placement and perception error.
  // At 2-10 mm no wall was ever an HFVC contact (ContactOptions::contact_tolerance is 2 mm), so
  // no slide along a wall could be synthesised with the wall as support (0 of 2,637 in the
  // first training shards).
  double wall_gap_lo = 0.0005, wall_gap_hi = 0.0015;
  double middle_clearance = 0.05;    // m, a middle placement keeps this from every wall
  double near_wall_distance = 0.02;  // m: SampledScene::near_wall when a wall is this close
  double shelf_friction = 0.5;
};

struct SampledScene {
  Shelf shelf;
  ObjectSpec object;
  Placement placement;
  Pose pose = Pose::Identity();
  std::string region;         // to_string(FloorRegion)
  bool near_wall = false;     // an existing wall within near_wall_distance of the object
  bool axis_aligned = false;  // yaw a multiple of 90 degrees
};

// Deterministic in `rng`. Throws std::invalid_argument for unknown shelf types or objects.
SampledScene sample_scene(const SceneSamplerOptions& options, std::mt19937_64& rng);

// Distance from the object's world bounding box to the nearest existing wall (infinity when the
// shelf has none).
double distance_to_nearest_wall(const Shelf& shelf, const Primitive& primitive, const Pose& pose);

}  // namespace shelfplan
