#pragma once
// A ray-casting scene (Embree, kept in raycast_scene.cpp): boxes, cylinders and capsules as
// triangle meshes, each with a segment label. Used by the virtual depth cameras.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geometry/collision.h"
#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/segment_label.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct RayHit {
  bool hit = false;
  double t = 0;  // ray parameter: hit point = origin + t * direction (direction not normalised)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit geometric normal facing the ray
  SegmentLabel label = SegmentLabel::kNone;
};

struct RaycastOptions {
  int cylinder_segments = 128;  // facets around a cylinder: chord error R(1 - cos(pi/n))
  int capsule_segments = 24;
};

class RaycastScene {
 public:
  explicit RaycastScene(const RaycastOptions& options = {});
  ~RaycastScene();
  RaycastScene(RaycastScene&&) noexcept;
  RaycastScene& operator=(RaycastScene&&) noexcept;
  RaycastScene(const RaycastScene&) = delete;
  RaycastScene& operator=(const RaycastScene&) = delete;

  void add_box(const Pose& pose, const Eigen::Vector3d& size, SegmentLabel label);
  void add_cylinder(const Pose& pose, double radius, double height, SegmentLabel label);
  void add_capsule(const Pose& pose, double radius, double segment_length, SegmentLabel label);
  void add_shape(const CollisionSolid& shape, SegmentLabel label);
  // Builds the acceleration structure; call after the last add_* and before casting.
  void commit();

  // Nearest hit with t in [t_min, t_max].
  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min = 0,
              double t_max = 1e30) const;
  // Many rays from one origin, 16 at a time (coherent camera rays): t, labels, normals.
  void cast_bundle(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3f>& directions,
                   float t_min, float t_max, std::vector<float>* t, std::vector<uint8_t>* labels,
                   std::vector<Eigen::Vector3f>* normals) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The shelf's slabs, the object (optional: pass nullptr) and extra shapes (robot links) as
// a committed scene.
RaycastScene make_shelf_scene(const Shelf& shelf, const Primitive* object, const Pose* object_pose,
                              const std::vector<CollisionSolid>& robot_shapes = {},
                              const RaycastOptions& options = {});

}  // namespace shelfplan
