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
#include <string>
#include <vector>

#include "sim/hfvc_skill.h"

namespace shelfplan {

// Throws InputError (file:line:column: field: message).
std::vector<HfvcParameter> load_hfvc_parameters(const std::string& path, const Pose& start);

}  // namespace shelfplan
