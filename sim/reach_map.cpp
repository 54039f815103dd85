#include "sim/reach_map.h"

#include <cmath>
#include <functional>

#include "geometry/cpu_clock.h"
#include "sim/hfvc_approach.h"
#include "sim/hfvc_skill.h"
#include "sim/pick_place_skill.h"

namespace shelfplan {

const char* to_string(ReachKind k) {
  switch (k) {
    case ReachKind::kFront:
      return "front";
    case ReachKind::kTop:
      return "top";
    case ReachKind::kSide:
      return "side";
    case ReachKind::kGrasp:
      return "grasp";
  }
  return "?";
}

namespace {

// The surface point (object frame) at the centre of the face the world direction `d` looks out
// of, with its outward normal.
void face_towards(const Primitive& p, const Pose& T, const Eigen::Vector3d& d,
                  Eigen::Vector3d* point, Eigen::Vector3d* normal) {
  const Eigen::Vector3d d_o = T.linear().transpose() * d;
  if (p.type == PrimitiveType::kCylinder) {
    if (std::abs(d_o.z()) > 0.7) {
      *normal = Eigen::Vector3d(0, 0, d_o.z() > 0 ? 1 : -1);
      *point = 0.5 * p.height() * *normal;
    } else {
      *normal = Eigen::Vector3d(d_o.x(), d_o.y(), 0).normalized();
      *point = p.radius() * *normal;
    }
    return;
  }
  int axis = 0;
  d_o.cwiseAbs().maxCoeff(&axis);
  *normal = Eigen::Vector3d::Zero();
  (*normal)[axis] = d_o[axis] > 0 ? 1 : -1;
  *point = 0.5 * p.size[axis] * *normal;
}

}  // namespace

ReachMap compute_reach_map(const Pose& robot_base, const Shelf& shelf, const ObjectSpec& object,
                           const Pose& object_pose, const SkillOptions& skill,
                           const ReachOptions& o, const std::function<void(int, int)>& progress) {
  const double cpu0 = process_cpu_seconds();
  ReachMap map;
  map.nx = std::max(1, static_cast<int>(std::floor(shelf.depth() / o.resolution)));
  map.ny = std::max(1, static_cast<int>(std::floor(shelf.width() / o.resolution)));
  const double x0 = -0.5 * shelf.depth() + 0.5 * (shelf.depth() - (map.nx - 1) * o.resolution);
  const double y0 = -0.5 * shelf.width() + 0.5 * (shelf.width() - (map.ny - 1) * o.resolution);
  const Eigen::Vector3d dirs[3] = {-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                   Eigen::Vector3d::UnitY()};
  const int total = map.nx * map.ny;
  for (int j = 0; j < map.ny; ++j) {
    for (int i = 0; i < map.nx; ++i) {
      ReachCell c;
      c.xy = Eigen::Vector2d(x0 + i * o.resolution, y0 + j * o.resolution);
      Pose T = object_pose;
      T.translation().head<2>() = c.xy;
      c.fits = placement_violation(shelf, object.primitive, T).empty();
      if (c.fits) {
        ++map.fitting;
        const PlanningScene scene = planning_scene(robot_base, shelf, object, T);
        const HfvcApproachPlanner hfvc(scene, skill);
        auto contact_ok = [&](const Eigen::Vector3d& d) {
          HfvcParameter p;
          face_towards(object.primitive, T, d, &p.contact_point, &p.contact_normal);
          p.subgoal = T;
          p.subgoal.translation() -= o.push * (T.linear() * p.contact_normal);
          return hfvc.plan(p).feasible;
        };
        c.reachable[0] = contact_ok(dirs[0]);
        c.reachable[1] = contact_ok(dirs[1]);
        c.reachable[2] = contact_ok(dirs[2]) || contact_ok(-dirs[2]);
        PickPlaceParameter pp;
        pp.placement = T;
        c.reachable[3] = plan_pick_place(scene, pp, skill).feasible;
        for (int k = 0; k < kNumReachKinds; ++k) map.reachable[k] += c.reachable[k];
      }
      map.cells.push_back(c);
      if (progress) progress(j * map.nx + i + 1, total);
    }
  }
  map.seconds = process_cpu_seconds() - cpu0;
  return map;
}

}  // namespace shelfplan
