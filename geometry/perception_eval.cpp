#include "geometry/perception_eval.h"

#include <chrono>
#include <cmath>

#include "geometry/symmetry.h"

namespace shelfplan {

Observation observe_scene(const Shelf& shelf, const Primitive& primitive, const Pose& pose,
                          const DepthNoise& noise, uint64_t seed, std::vector<Camera> cameras,
                          const std::vector<CollisionSolid>& robot_shapes) {
  const auto t0 = std::chrono::steady_clock::now();
  if (cameras.empty()) cameras = default_cameras(shelf);
  Observation obs;
  const RaycastScene scene = make_shelf_scene(shelf, &primitive, &pose, robot_shapes);
  std::mt19937_64 rng(seed);
  for (const auto& cam : cameras) obs.images.push_back(render_depth(scene, cam, noise, rng));
  obs.cloud = fuse_depth_images(obs.images);
  obs.render_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return obs;
}

PerceptionErrors evaluate_perception(const Primitive& truth, const Pose& truth_pose,
                                     const PerceptionResult& r, const LabelledCloud& cloud) {
  PerceptionErrors e;
  e.type_correct = r.status == PerceptionStatus::kOk && r.primitive.type == truth.type;
  // The estimate names its axes canonically; compare it with the truth's naming.
  Primitive est = r.primitive;
  Pose est_pose = r.pose;
  relabel_axes_like(truth_pose, &est, &est_pose);
  const PoseError pe = symmetric_pose_error(truth, est_pose, truth_pose);
  e.position_mm = 1000 * pe.position;
  e.rotation_deg = pe.rotation * 180 / M_PI;
  e.dimension_mm = 1000 * matched_size_error(truth, truth_pose, est, est_pose);
  e.max_dimension_mm = e.dimension_mm.cwiseAbs().maxCoeff();
  e.add_s_mm = 1000 * symmetric_add_distance(truth, est_pose, truth_pose);
  size_t inter = 0, uni = 0, right = 0;
  auto cls = [](SegmentLabel l) {
    if (l == SegmentLabel::kObject) return 0;
    if (is_shelf_label(l)) return 1;
    return 2;
  };
  for (size_t i = 0; i < cloud.size() && i < r.labels.size(); ++i) {
    const bool t = cloud.truth[i] == SegmentLabel::kObject,
               p = r.labels[i] == SegmentLabel::kObject;
    inter += t && p;
    uni += t || p;
    // Shelf points count as right with the right class (any wall is "shelf" here; slab edges
    // that perception calls clutter count as shelf too: neither is the object).
    const int ct = cls(cloud.truth[i]), cp = cls(r.labels[i]);
    right += ct == cp || (ct == 1 && cp == 2);
  }
  e.object_iou = uni ? static_cast<double>(inter) / uni : 0;
  e.label_accuracy = cloud.size() ? static_cast<double>(right) / cloud.size() : 0;
  return e;
}

}  // namespace shelfplan
