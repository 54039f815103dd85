#include "geometry/contact_grid.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {

namespace {

const char* kFaceNames[3][2] = {{"x-", "x+"}, {"y-", "y+"}, {"z-", "z+"}};

void cuboid_grid(const Primitive& p, std::vector<SurfacePoint>* out) {
  const Eigen::Vector3d h = p.half_extents();
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const double s = side ? 1.0 : -1.0;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = s;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          Eigen::Vector3d x = Eigen::Vector3d::Zero();
          x[axis] = s * h[axis];
          // Cell centres of a 2x2 split: +-half/2.
          x[u] = (i ? 0.5 : -0.5) * h[u];
          x[v] = (j ? 0.5 : -0.5) * h[v];
          out->push_back({x, n, kFaceNames[axis][side]});
        }
    }
  }
}

void cylinder_grid(const Primitive& p, std::vector<SurfacePoint>* out) {
  const double R = p.radius(), H = p.height();
  const int sectors = 12, bands = 3;
  for (int b = 0; b < bands; ++b) {
    const double z = -H / 2 + (b + 0.5) * H / bands;
    for (int k = 0; k < sectors; ++k) {
      const double a = 2 * M_PI * k / sectors;
      const Eigen::Vector3d n(std::cos(a), std::sin(a), 0);
      out->push_back({Eigen::Vector3d(R * n.x(), R * n.y(), z), n, "side"});
    }
  }
  // Equal-area cap cells: disc of area piR^2/5 and four quarters of the annulus outside it.
  const double ring = R * std::sqrt(3.0 / 5.0);
  for (int side = 0; side < 2; ++side) {
    const double s = side ? 1.0 : -1.0;
    const Eigen::Vector3d n(0, 0, s);
    const char* name = side ? "z+" : "z-";
    out->push_back({Eigen::Vector3d(0, 0, s * H / 2), n, name});
    for (int k = 0; k < 4; ++k) {
      const double a = M_PI / 2 * k;
      out->push_back({Eigen::Vector3d(ring * std::cos(a), ring * std::sin(a), s * H / 2), n, name});
    }
  }
}

}  // namespace

std::vector<SurfacePoint> contact_grid(const Primitive& primitive) {
  std::vector<SurfacePoint> out;
  if (primitive.type == PrimitiveType::kCuboid) {
    out.reserve(kCuboidGridPoints);
    cuboid_grid(primitive, &out);
  } else {
    out.reserve(kCylinderGridPoints);
    cylinder_grid(primitive, &out);
  }
  return out;
}

double surface_signed_distance(const Primitive& p, const Eigen::Vector3d& x) {
  const Eigen::Vector3d h = p.half_extents();
  if (p.type == PrimitiveType::kCuboid) {
    const Eigen::Vector3d q = x.cwiseAbs() - h;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  const Eigen::Vector2d q(std::hypot(x.x(), x.y()) - p.radius(), std::abs(x.z()) - h.z());
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

SurfacePoint closest_surface_point(const Primitive& p, const Eigen::Vector3d& x) {
  const Eigen::Vector3d h = p.half_extents();
  if (p.type == PrimitiveType::kCuboid) {
    const Eigen::Vector3d q = x.cwiseAbs() - h;
    Eigen::Vector3d c = x.cwiseMax(-h).cwiseMin(h);
    int axis = 0;
    if (q.maxCoeff() <= 0) {
      // Inside: project onto the nearest face.
      q.maxCoeff(&axis);
      c[axis] = x[axis] >= 0 ? h[axis] : -h[axis];
    } else {
      q.maxCoeff(&axis);
    }
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = x[axis] >= 0 ? 1 : -1;
    return {c, n, kFaceNames[axis][x[axis] >= 0 ? 1 : 0]};
  }
  const double r = std::hypot(x.x(), x.y());
  const Eigen::Vector2d radial =
      r > 1e-12 ? Eigen::Vector2d(x.x() / r, x.y() / r) : Eigen::Vector2d(1, 0);
  const double dr = r - p.radius(), dz = std::abs(x.z()) - h.z();
  const double zs = x.z() >= 0 ? 1 : -1;
  if (dr > dz) {  // the side is nearer (or the point is beyond the side)
    const double z = std::clamp(x.z(), -h.z(), h.z());
    return {Eigen::Vector3d(p.radius() * radial.x(), p.radius() * radial.y(), z),
            Eigen::Vector3d(radial.x(), radial.y(), 0), "side"};
  }
  const double rc = std::min(r, p.radius());
  return {Eigen::Vector3d(rc * radial.x(), rc * radial.y(), zs * h.z()), Eigen::Vector3d(0, 0, zs),
          zs > 0 ? "z+" : "z-"};
}

}  // namespace shelfplan
