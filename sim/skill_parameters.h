#pragma once
// Explicit skill parameters for `shelfplan execute` until skill-parameter generation exists.
// File format (docs/sim.md):
//   hfvc:
//     - label: front-push                       # optional
//       contact: {point: [x, y, z], normal: [nx, ny, nz]}   # object frame, outward normal
//       subgoal: {position: [x, y, z], rpy_deg: [r, p, y]}  # world pose, or instead:
//       subgoal_offset: {position: [dx, dy, dz], rpy_deg: [r, p, y]}  # applied to the start
//                                                # pose: translation in world, rotation about
//                                                # the object's centroid in world axes
//   pick_place:
//     - label: to-the-right                      # optional
//       grasp: {approach: [ax, ay, az], closing: [cx, cy, cz], depth: 0.03, offset: 0.0}
//                                                # object frame (sim/grasp.h); or {index: K}, the
//                                                # K-th of antipodal_grasps(); or left out: the
//                                                # skill tries the ranked grasps
//       placement: {position: [x, y], yaw_deg: Y, stable_pose: z-}   # as a task's goal
#include <string>
#include <vector>

#include "geometry/scene.h"
#include "geometry/shelf.h"
#include "sim/grasp.h"
#include "sim/hfvc_skill.h"
#include "sim/pick_place_skill.h"

namespace shelfplan {

// Contact points must lie on the surface of `primitive` (within 2 mm, normal within 30 deg of the
// outward normal there) and the object at each subgoal inside the shelf's free space
// (geometry/scene.h placement_violation). Throws InputError (file:line:column: field: message).
std::vector<HfvcParameter> load_hfvc_parameters(const std::string& path, const Pose& start,
                                                const Primitive& primitive, const Shelf& shelf);

// Grasps are checked against `primitive` with `grasps` (its max_width: the hand's), placements
// against the shelf's free space (geometry/scene.h placement_violation). Throws InputError.
std::vector<PickPlaceParameter> load_pick_place_parameters(const std::string& path,
                                                           const Primitive& primitive,
                                                           const Shelf& shelf,
                                                           const GraspOptions& grasps);

}  // namespace shelfplan
