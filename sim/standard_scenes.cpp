#include "sim/standard_scenes.h"

namespace shelfplan {

WorldSpec standard_world_spec() {
  WorldSpec spec;
  spec.robot_base.translation() << -0.60, 0, -0.40;
  return spec;
}

WorldSpec push_box_world_spec(double y) {
  WorldSpec spec = standard_world_spec();
  spec.object.primitive = Primitive::cuboid(0.06, 0.10, 0.08);
  spec.object.mass = 0.3;
  spec.object.friction = 0.4;
  spec.object_pose.translation() << -0.08, y, 0.04;
  return spec;
}

HfvcParameter front_push_parameter(const WorldSpec& spec, double dx, double dy) {
  HfvcParameter p;
  p.label = "front-push";
  p.contact_point << -0.5 * spec.object.primitive.size.x(), 0, 0;
  p.contact_normal << -1, 0, 0;
  p.subgoal = spec.object_pose;
  p.subgoal.translation() += Eigen::Vector3d(dx, dy, 0);
  return p;
}

}  // namespace shelfplan
