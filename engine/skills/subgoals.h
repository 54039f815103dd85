#pragma once
// Object poses the skills aim at, from a primitive at a pose (engine/skills/skill_parameter.h):
// same-stable-pose HFVC subgoals, toppled neighbouring stable poses, and the shelf test that
// keeps only poses resting inside the shelf's free space.
#include <string>
#include <vector>

#include "engine/skills/skill_parameter.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct PoseCandidate {
  Pose pose = Pose::Identity();
  std::string label;
  bool changes_stable_pose = false;
};

// The neighbouring stable poses of `primitive` at `pose`: toppled by 90 deg over the bottom
// edge (cylinders: rim) towards the side the top moves to, about
//  - cuboid: its two horizontal principal axes, both ways (4);
//  - upright cylinder: the world x and y axes, those aligned with the shelf walls (4);
//  - lying cylinder: the horizontal axis across its own axis, both ways (2: stood up on either
//    cap).
// The toppled object rests on the floor (centroid at its new half height). Labels name the
// direction the top moves to: "topple+x", "topple-y", or "topple(0.87,0.50)".
std::vector<PoseCandidate> toppled_poses(const Primitive& primitive, const Pose& pose);

// Whether an upright cylinder (axis within 45 deg of vertical).
bool is_upright_cylinder(const Primitive& primitive, const Pose& pose);

// The same-stable-pose HFVC subgoals (4 translations along +-x, +-y of the shelf, each the
// world bounding box's extent along it, x the planar rotations about world z) followed by the
// toppled poses. Planar rotations other than 0 of an upright cylinder are counted in
// `duplicates` and left out when options.drop_symmetric_duplicates.
std::vector<PoseCandidate> hfvc_subgoal_candidates(const Primitive& primitive, const Pose& pose,
                                                   const HfvcGenerationOptions& options,
                                                   int* duplicates);

enum class ShelfFit { kInside, kIntersects, kOffFloor };

// Puts `pose` inside the shelf's free space: resting on the floor (z = its support), and moved
// off a wall or back from a floor edge by at most `snap` (plus `gap` from a wall). kIntersects
// when it would stay deeper than that inside a wall (or cannot fit between two), kOffFloor when
// it hangs over an edge of the floor without a wall by more than `snap`. Does not move the pose
// unless it returns kInside. `wall_margin` moves every wall (and the top) that much into the
// free space first: a pick-and-place must keep the carried object off the walls.
ShelfFit fit_in_shelf(const Shelf& shelf, const Primitive& primitive, double snap, double gap,
                      Pose* pose, double wall_margin = 0);

}  // namespace shelfplan
