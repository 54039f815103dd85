#pragma once
// The line drawing of a primitive that pictures show (subgoal outlines, the perceived object):
// a cuboid's 12 edges, a cylinder's two rims and 4 side lines. One definition for every
// renderer (sim's execution frames, engine/skills' parameter pictures).
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"

namespace shelfplan {

using Segment3 = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

// World segments of `prim` at `pose`; a cylinder's rims have `rim_segments` chords each
// (a multiple of 4, so that the side lines start at chord ends).
std::vector<Segment3> primitive_outline(const Primitive& prim, const Pose& pose,
                                        int rim_segments = 24);

}  // namespace shelfplan
