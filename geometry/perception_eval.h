#pragma once
// Rendering a known scene with the virtual cameras and scoring perception against it: the
// glue used by `shelfplan perceive`, `shelfplan bench-perception` and the tests.
#include <cstdint>
#include <vector>

#include "geometry/depth_camera.h"
#include "geometry/perception.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct Observation {
  std::vector<DepthImage> images;
  LabelledCloud cloud;
  double render_time_s = 0;  // scene build + rendering + fusion
};

// Renders the shelf and the object (plus robot shapes) from `cameras` (default_cameras when
// empty) with `noise`, seeded, and fuses the views.
Observation observe_scene(const Shelf& shelf, const Primitive& primitive, const Pose& pose,
                          const DepthNoise& noise, uint64_t seed, std::vector<Camera> cameras = {},
                          const std::vector<CollisionSolid>& robot_shapes = {});

struct PerceptionErrors {
  bool type_correct = false;
  double position_mm = 0;                                  // centroid distance
  double rotation_deg = 0;                                 // symmetry-aware (cylinders: axis angle)
  Eigen::Vector3d dimension_mm = Eigen::Vector3d::Zero();  // estimate - truth, matched axes
  double max_dimension_mm = 0;                             // largest |dimension error|
  double add_s_mm = 0;  // symmetric ADD of the true shape's model points
  // Segmentation against the renderer's labels: intersection over union of the object points,
  // and the share of points whose shelf/object/other class is right.
  double object_iou = 0;
  double label_accuracy = 0;
};

PerceptionErrors evaluate_perception(const Primitive& truth, const Pose& truth_pose,
                                     const PerceptionResult& result, const LabelledCloud& cloud);

}  // namespace shelfplan
