#pragma once
// Seeded random HFVC configurations for the property tests: a random cuboid or cylinder
// resting in a random stable pose somewhere on the shelf floor (often against a wall), a
// subgoal of one of the skill kinds (slide with an optional yaw, pivot about a bottom edge,
// lift), a hand contact that is not against the shelf (a surface-grid point, 70 % of them one
// that pushes along the motion; for half the slides the point behind the centroid), random
// friction and a random cone model. Every configuration is
// geometrically valid (current and subgoal inside the shelf); whether it is dynamically feasible is
// what the synthesis decides.
#include <cmath>
#include <random>

#include "geometry/contact_grid.h"
#include "geometry/scene.h"
#include "optim/hfvc/hfvc_synthesis.h"

namespace shelfplan::testing {

struct RandomHfvc {
  HfvcProblem problem;
  HfvcOptions options;
  std::string kind;  // "slide", "pivot", "lift"
};

inline Pose rotation_about_line(const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                                double angle) {
  Pose R = Pose::Identity();
  R.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return Eigen::Translation3d(point) * R * Eigen::Translation3d(-point);
}

inline RandomHfvc random_hfvc(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  auto uni = [&](double a, double b) { return a + (b - a) * U(rng); };
  for (;;) {
    RandomHfvc r;
    HfvcProblem& p = r.problem;
    const bool cylinder = U(rng) < 0.4;
    p.primitive = cylinder ? Primitive::cylinder(uni(0.02, 0.05), uni(0.03, 0.14))
                           : Primitive::cuboid(uni(0.03, 0.12), uni(0.03, 0.12), uni(0.03, 0.14));
    p.mass = uni(0.05, 0.8);
    const std::vector<StablePose> stable = p.primitive.stable_poses();
    Placement pl;
    pl.stable_pose = stable[std::uniform_int_distribution<size_t>(0, stable.size() - 1)(rng)].name;
    pl.yaw = U(rng) < 0.6 ? 0.0 : uni(-M_PI, M_PI);
    pl.position = {uni(-0.15, 0.15), uni(-0.25, 0.25)};
    Pose start = placement_pose(p.primitive, pl);
    // Often push it against a wall (x or y), the situations the skills exploit.
    const double w = U(rng);
    if (w < 0.35) {
      Eigen::Vector3d lo, hi;
      world_bounds(p.primitive, start, &lo, &hi);
      const double h = 0.5 * p.shelf.inner_size.y();
      const double hx = 0.5 * p.shelf.inner_size.x();
      if (w < 0.12)
        start.translation().x() += hx - hi.x();
      else if (w < 0.24)
        start.translation().y() += h - hi.y();
      else
        start.translation().y() += -h - lo.y();
    }
    p.current = start;
    p.env_friction = uni(0.2, 0.7);
    p.hand_friction = uni(0.2, 1.2);

    // Subgoal.
    const double k = U(rng);
    Eigen::Vector3d lo, hi;
    world_bounds(p.primitive, start, &lo, &hi);
    if (k < 0.6) {
      r.kind = "slide";
      const double a = uni(-M_PI, M_PI), d = uni(0.02, 0.08);
      Pose sg = start;
      sg.translation() += d * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      if (U(rng) < 0.4) {
        const Pose yaw = rotation_about_line(sg.translation(), Eigen::Vector3d::UnitZ(),
                                             uni(-30, 30) * M_PI / 180);
        sg = yaw * sg;
      }
      p.subgoal = sg;
    } else if (k < 0.97) {
      r.kind = "pivot";
      // About a bottom edge along world x or y of the bounding box (exact for upright/flat
      // boxes and for cylinders' rim tangents).
      const int side = std::uniform_int_distribution<int>(0, 3)(rng);
      Eigen::Vector3d point = start.translation(), axis;
      point.z() = 0;
      if (side == 0) point.x() = hi.x(), axis = Eigen::Vector3d::UnitY();
      if (side == 1) point.x() = lo.x(), axis = -Eigen::Vector3d::UnitY();
      if (side == 2) point.y() = hi.y(), axis = -Eigen::Vector3d::UnitX();
      if (side == 3) point.y() = lo.y(), axis = Eigen::Vector3d::UnitX();
      p.subgoal = rotation_about_line(point, axis, uni(10, 90) * M_PI / 180) * start;
    } else {
      r.kind = "lift";
      p.subgoal = start;
      p.subgoal.translation().z() += uni(0.01, 0.05);
    }
    if (!placement_violation(p.shelf, p.primitive, p.current, 1e-6).empty()) continue;
    if (!placement_violation(p.shelf, p.primitive, p.subgoal, 1e-6).empty()) continue;

    // Hand contact: a grid point whose surface faces away from the floor and walls.
    const std::vector<SurfacePoint> grid = contact_grid(p.primitive);
    std::vector<SurfacePoint> usable;
    for (const SurfacePoint& s : grid) {
      const Eigen::Vector3d x = p.current * s.point;
      const Eigen::Vector3d n = p.current.linear() * s.normal;
      bool blocked = false;
      for (const Plane& pl2 : p.shelf.planes())
        // Too close to a plane, or facing one with no room for a finger (3 cm).
        if (pl2.signed_distance(x) < 0.01 ||
            (n.dot(pl2.normal) < -0.7 && pl2.signed_distance(x) < 0.03))
          blocked = true;
      if (!blocked) usable.push_back(s);
    }
    if (usable.empty()) continue;
    // Mostly contacts that push: the surface point moves into the hand's approach direction
    // (−normal), as a skill's parameter generator would pick; sometimes any usable point.
    std::vector<SurfacePoint> pushing;
    for (const SurfacePoint& s : usable) {
      const Eigen::Vector3d u = p.subgoal * s.point - p.current * s.point;
      if (u.dot(p.current.linear() * s.normal) < -0.3 * u.norm()) pushing.push_back(s);
    }
    const std::vector<SurfacePoint>& pool = !pushing.empty() && U(rng) < 0.7 ? pushing : usable;
    SurfacePoint s = pool[std::uniform_int_distribution<size_t>(0, pool.size() - 1)(rng)];
    if (r.kind == "slide" && U(rng) < 0.5) {
      // Push through the centroid: the surface point behind it along the motion (bisection on
      // the signed distance along the ray), unless that point is against the shelf.
      const Eigen::Vector3d d =
          (p.current.linear().transpose() * (p.subgoal.translation() - p.current.translation()))
              .normalized();
      double lo_t = 0, hi_t = 2 * p.primitive.size.maxCoeff();
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo_t + hi_t);
        (surface_signed_distance(p.primitive, -mid * d) < 0 ? lo_t : hi_t) = mid;
      }
      const SurfacePoint c = closest_surface_point(p.primitive, -hi_t * d);
      bool free = true;
      for (const Plane& pl2 : p.shelf.planes())
        if (pl2.signed_distance(p.current * c.point) < 0.01) free = false;
      if (free) s = SurfacePoint{-hi_t * d, c.normal, c.face};
    }
    p.hand = U(rng) < 0.2 ? HandContact::patch_at(s.point, s.normal, 0.005, 3 + (U(rng) < 0.5))
                          : HandContact::at(s.point, s.normal);

    if (U(rng) < 0.3) {
      r.options.force.cone_model = ConeModel::kSecondOrder;
    } else {
      r.options.force.cone_model = ConeModel::kPyramid;
      r.options.force.pyramid_sides = std::uniform_int_distribution<int>(4, 12)(rng);
    }
    return r;
  }
}

}  // namespace shelfplan::testing
