#include "geometry/primitive.h"

#include <cmath>
#include <stdexcept>

namespace shelfplan {

const char* to_string(PrimitiveType type) {
  return type == PrimitiveType::kCuboid ? "cuboid" : "cylinder";
}

Primitive Primitive::cuboid(double x, double y, double z) {
  return {PrimitiveType::kCuboid, {x, y, z}};
}

Primitive Primitive::cylinder(double radius, double height) {
  return {PrimitiveType::kCylinder, {2 * radius, 2 * radius, height}};
}

double Primitive::volume() const {
  if (type == PrimitiveType::kCuboid) return size.prod();
  return M_PI * radius() * radius() * height();
}

namespace {
Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}
StablePose make_stable(const Primitive& p, std::string name, const Eigen::Vector3d& down,
                       const Eigen::Matrix3d& R) {
  return {std::move(name), down, R, p.support(down)};
}
}  // namespace

std::vector<StablePose> Primitive::stable_poses() const {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  std::vector<StablePose> out;
  out.push_back(make_stable(*this, "z-", -Z, Eigen::Matrix3d::Identity()));
  out.push_back(make_stable(*this, "z+", Z, rot(X, M_PI)));
  if (type == PrimitiveType::kCuboid) {
    out.push_back(make_stable(*this, "x+", X, rot(Y, M_PI / 2)));
    out.push_back(make_stable(*this, "x-", -X, rot(Y, -M_PI / 2)));
    out.push_back(make_stable(*this, "y+", Y, rot(X, -M_PI / 2)));
    out.push_back(make_stable(*this, "y-", -Y, rot(X, M_PI / 2)));
  } else {
    out.push_back(make_stable(*this, "side", X, rot(Y, M_PI / 2)));
  }
  return out;
}

std::vector<std::string> Primitive::stable_pose_names() const {
  std::vector<std::string> names;
  for (const auto& s : stable_poses()) names.push_back(s.name);
  return names;
}

StablePose Primitive::stable_pose(const std::string& name) const {
  for (const auto& s : stable_poses())
    if (s.name == name) return s;
  throw std::invalid_argument("no stable pose named '" + name + "'");
}

double Primitive::support(const Eigen::Vector3d& d) const {
  const Eigen::Vector3d h = half_extents();
  if (type == PrimitiveType::kCuboid)
    return std::abs(d.x()) * h.x() + std::abs(d.y()) * h.y() + std::abs(d.z()) * h.z();
  return radius() * std::hypot(d.x(), d.y()) + std::abs(d.z()) * h.z();
}

std::vector<Eigen::Vector3d> Primitive::model_points() const {
  const Eigen::Vector3d h = half_extents();
  std::vector<Eigen::Vector3d> pts;
  if (type == PrimitiveType::kCuboid) {
    for (int i = 0; i < 8; ++i)
      pts.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                       (i & 4 ? 1 : -1) * h.z());
    return pts;
  }
  const int ring = 16;
  for (int k = 0; k < ring; ++k) {
    const double a = 2 * M_PI * k / ring;
    for (double z : {-h.z(), h.z()})
      pts.emplace_back(radius() * std::cos(a), radius() * std::sin(a), z);
  }
  return pts;
}

void world_bounds(const Primitive& p, const Pose& pose, Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
  for (int axis = 0; axis < 3; ++axis) {
    // Support along a world axis is the support along R^T e_axis in the object frame.
    const Eigen::Vector3d d = pose.linear().row(axis).transpose();
    const double r = p.support(d);
    (*lo)[axis] = pose.translation()[axis] - r;
    (*hi)[axis] = pose.translation()[axis] + r;
  }
}

Primitive scaled(const Primitive& p, const Eigen::Vector3d& scale) {
  Primitive out = p;
  if (p.type == PrimitiveType::kCylinder) {
    if (std::abs(scale.x() - scale.y()) > 1e-12)
      throw std::invalid_argument("a cylinder's x and y scale must be equal");
  }
  out.size = p.size.cwiseProduct(scale);
  return out;
}

}  // namespace shelfplan
