#include "geometry/scene.h"

#include <cstdio>

namespace shelfplan {

Pose placement_pose(const Primitive& primitive, const Placement& placement) {
  const StablePose s = primitive.stable_pose(placement.stable_pose);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(placement.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * s.rotation;
  return make_pose({placement.position.x(), placement.position.y(), s.center_height}, R);
}

std::string placement_violation(const Shelf& shelf, const Primitive& primitive, const Pose& pose,
                                double tolerance) {
  Eigen::Vector3d lo, hi;
  world_bounds(primitive, pose, &lo, &hi);
  const Eigen::Vector3d h = 0.5 * shelf.inner_size;
  const char* axis_name[] = {"x (depth)", "y (width)", "z (height)"};
  const Eigen::Vector3d inner_lo(-h.x(), -h.y(), 0), inner_hi(h.x(), h.y(), shelf.height());
  for (int a = 0; a < 3; ++a) {
    if (lo[a] < inner_lo[a] - tolerance || hi[a] > inner_hi[a] + tolerance) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "object spans [%.4f, %.4f] m along %s but the shelf's free space is "
                    "[%.4f, %.4f] m (inside a wall or off the floor)",
                    lo[a], hi[a], axis_name[a], inner_lo[a], inner_hi[a]);
      return buf;
    }
  }
  return "";
}

}  // namespace shelfplan
