#include "engine/skills/subgoals.h"

#include <cmath>
#include <cstdio>

namespace shelfplan {
namespace {

std::string direction_label(const Eigen::Vector3d& d) {
  static const char* axes[] = {"x", "y"};
  for (int i = 0; i < 2; ++i)
    if (std::abs(std::abs(d[i]) - 1) < 1e-6) return std::string(d[i] > 0 ? "+" : "-") + axes[i];
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%.2f,%.2f)", d.x(), d.y());
  return buf;
}

std::string degrees_label(double rad) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%+.0f", rad * 180 / M_PI);
  return buf;
}

// Rests the object on the floor: centroid height = its support along -z.
void rest_on_floor(const Primitive& p, Pose* pose) {
  pose->translation().z() = p.support(pose->linear().transpose() * Eigen::Vector3d::UnitZ());
}

// Toppled over the bottom edge on the side of d (horizontal unit vector), the top moving to d.
PoseCandidate topple_towards(const Primitive& p, const Pose& pose, const Eigen::Vector3d& d) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d u = z.cross(d);  // rotation axis: +90 deg about u takes z to d
  const Eigen::Matrix3d& R = pose.linear();
  const double h_d = p.support(R.transpose() * d), h_z = p.support(R.transpose() * z);
  PoseCandidate c;
  c.pose = pose;
  c.pose.linear() = Eigen::AngleAxisd(M_PI / 2, u).toRotationMatrix() * R;
  // Pivoting about the edge at centroid + h_d d - h_z z moves the centroid by (h_d + h_z) d.
  c.pose.translation() += (h_d + h_z) * d;
  rest_on_floor(p, &c.pose);
  c.label = "topple" + direction_label(d);
  c.changes_stable_pose = true;
  return c;
}

Eigen::Vector3d horizontal(const Eigen::Vector3d& v) {
  Eigen::Vector3d h(v.x(), v.y(), 0);
  return h.norm() > 1e-9 ? Eigen::Vector3d(h.normalized()) : Eigen::Vector3d::UnitX();
}

}  // namespace

bool is_upright_cylinder(const Primitive& primitive, const Pose& pose) {
  return primitive.type == PrimitiveType::kCylinder &&
         std::abs(pose.linear().col(2).z()) > std::cos(M_PI / 4);
}

std::vector<PoseCandidate> toppled_poses(const Primitive& p, const Pose& pose) {
  const Eigen::Matrix3d& R = pose.linear();
  std::vector<Eigen::Vector3d> dirs;  // where the top moves to
  if (p.type == PrimitiveType::kCylinder) {
    if (is_upright_cylinder(p, pose)) {
      dirs = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
              -Eigen::Vector3d::UnitY()};
    } else {
      // About the horizontal axis across the cylinder's axis, the top moves along its axis.
      const Eigen::Vector3d a = horizontal(R.col(2));
      dirs = {a, -a};
    }
  } else {
    // The two object axes closest to horizontal; toppling about axis u moves the top along
    // z x u, which is the other horizontal axis: so the tops move along both, both ways.
    int up = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(R.col(i).z()) > std::abs(R.col(up).z())) up = i;
    for (int i = 0; i < 3; ++i) {
      if (i == up) continue;
      const Eigen::Vector3d a = horizontal(R.col(i));
      dirs.push_back(a);
      dirs.push_back(-a);
    }
  }
  std::vector<PoseCandidate> out;
  for (const Eigen::Vector3d& d : dirs) out.push_back(topple_towards(p, pose, d));
  return out;
}

std::vector<PoseCandidate> hfvc_subgoal_candidates(const Primitive& p, const Pose& pose,
                                                   const HfvcGenerationOptions& o,
                                                   int* duplicates) {
  Eigen::Vector3d lo, hi;
  world_bounds(p, pose, &lo, &hi);
  const Eigen::Vector3d extent = hi - lo;
  const bool symmetric = is_upright_cylinder(p, pose);
  std::vector<PoseCandidate> out;
  if (duplicates) *duplicates = 0;
  const Eigen::Vector3d dirs[] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& d : dirs) {
    const double len = std::abs(d.x()) > 0.5 ? extent.x() : extent.y();
    for (const double rot : o.planar_rotations) {
      if (symmetric && std::abs(rot) > 1e-9 && o.drop_symmetric_duplicates) {
        if (duplicates) ++*duplicates;
        continue;
      }
      PoseCandidate c;
      c.pose = pose;
      c.pose.translation() += len * d;
      c.pose.linear() =
          Eigen::AngleAxisd(rot, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
      rest_on_floor(p, &c.pose);
      c.label = direction_label(d);
      if (std::abs(rot) > 1e-9) c.label += "/rot" + degrees_label(rot);
      out.push_back(c);
    }
  }
  if (o.neighbouring_stable_poses)
    for (PoseCandidate& c : toppled_poses(p, pose)) out.push_back(std::move(c));
  return out;
}

ShelfFit fit_in_shelf(const Shelf& shelf, const Primitive& p, double snap, double gap, Pose* pose,
                      double wall_margin) {
  Pose T = *pose;
  rest_on_floor(p, &T);
  Eigen::Vector3d lo, hi;
  world_bounds(p, T, &lo, &hi);
  const double hx = shelf.depth() / 2, hy = shelf.width() / 2, m = wall_margin;
  // Per horizontal axis: the bounds, and whether each side is a wall (else a floor edge). The
  // front (-x) is always open; y+ is the left wall (geometry/shelf.h).
  struct Side {
    int axis;
    double bound;
    int sign;  // +1: the object must stay above bound (lo side), -1: below it
    bool wall;
  };
  const Side sides[] = {{0, -hx, +1, false},
                        {0, shelf.walls.back ? hx - m : hx, -1, shelf.walls.back},
                        {1, shelf.walls.right ? -hy + m : -hy, +1, shelf.walls.right},
                        {1, shelf.walls.left ? hy - m : hy, -1, shelf.walls.left}};
  for (int axis = 0; axis < 2; ++axis) {
    double shift = 0;
    int pushed = 0;
    for (const Side& s : sides) {
      if (s.axis != axis) continue;
      const double edge = s.sign > 0 ? lo[axis] : hi[axis];
      const double over = s.sign * (s.bound - edge);  // > 0: beyond the bound by this much
      if (over <= 1e-9) continue;
      if (over > snap) return s.wall ? ShelfFit::kIntersects : ShelfFit::kOffFloor;
      shift += s.sign * (over + (s.wall ? gap : 0));
      ++pushed;
    }
    if (pushed == 2) return ShelfFit::kIntersects;  // does not fit between the two sides
    if (shift != 0) {
      T.translation()[axis] += shift;
      lo[axis] += shift;
      hi[axis] += shift;
      // The shift must not push the other side out.
      for (const Side& s : sides)
        if (s.axis == axis && s.sign * (s.bound - (s.sign > 0 ? lo[axis] : hi[axis])) > 1e-9)
          return s.wall ? ShelfFit::kIntersects : ShelfFit::kOffFloor;
    }
  }
  if (shelf.walls.top && hi.z() > shelf.height() - m + 1e-9) return ShelfFit::kIntersects;
  *pose = T;
  return ShelfFit::kInside;
}

}  // namespace shelfplan
