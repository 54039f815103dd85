#pragma once
// What the planner knows about the world at one node: the perceived primitive and its pose,
// the perceived object points and the environment (shelf planes and points), all in the world
// frame. Deeper nodes are hypothetical: the same primitive at a predicted pose, the object
// points moved rigidly with it.
#include <Eigen/Core>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/segment_label.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct PlanningState {
  Primitive primitive;
  Pose pose = Pose::Identity();                     // world pose of the (perceived) primitive
  std::vector<Eigen::Vector3d> object_points;       // world, segmented object points
  std::vector<Eigen::Vector3d> environment_points;  // world, shelf points (a subsample)
  std::vector<SegmentLabel> environment_labels;     // perceived shelf part of each
  std::vector<Plane> planes;                        // perceived shelf planes (into free space)
  Shelf shelf;  // the task's shelf (type and size are known to the robot)
};

// The state with the object moved to `pose`: object points follow the rigid motion, the
// environment stays.
PlanningState moved_state(const PlanningState& state, const Pose& pose);

}  // namespace shelfplan
