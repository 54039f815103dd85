#pragma once
// The goal test: the object within a position and a rotation tolerance of the goal pose, up to
// the primitive's symmetries (a box's z- and z+ faces, equal edges, an upright cylinder's yaw:
// geometry/symmetry.h), so a goal is not missed for a pose that looks the same.
#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/symmetry.h"

namespace shelfplan {

struct GoalTest {
  Primitive primitive;  // whose symmetries count
  Pose goal = Pose::Identity();
  double position_tolerance = 0.015;              // m (the reference: 1.5 cm)
  double rotation_tolerance = 10.0 * M_PI / 180;  // rad (the reference: 10 deg)

  PoseError error(const Pose& pose) const { return symmetric_pose_error(primitive, pose, goal); }
  bool reached(const Pose& pose) const {
    const PoseError e = error(pose);
    return e.position <= position_tolerance && e.rotation <= rotation_tolerance;
  }
  // D(T, goal) of DESIGN.md with the symmetric rotation error: metres + 0.5 rad.
  double distance(const Pose& pose) const {
    const PoseError e = error(pose);
    return e.position + 0.5 * e.rotation;
  }
  // How many 90 deg topples separate the face `pose` rests on from the goal's (0, 1 or 2), up
  // to the symmetries: what no slide, push or planar pick-and-place can change.
  int stable_pose_changes(const Pose& pose) const;
};

}  // namespace shelfplan
