#pragma once
// The task's goal is a pose of the object model (catalogue primitive); perception labels the
// fitted primitive's axes its own way. The planner works in the perceived frame, so the goal is
// re-expressed there: the perceived edges are matched to the model's by length, and the goal
// rotation is composed with that axis permutation (signs chosen to keep a rotation: a box's
// flips are symmetries). Cylinders share the axis convention (z), so nothing changes.
#include "geometry/pose.h"
#include "geometry/primitive.h"

namespace shelfplan {

Pose goal_in_perceived_frame(const Primitive& model, const Pose& goal, const Primitive& perceived);

}  // namespace shelfplan
