#include "geometry/oriented_box.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>
#include <CGAL/optimal_bounding_box.h>

#include <array>

namespace shelfplan {

namespace {
// Exact predicates: the convex hulls inside CGAL's box search crash on near-degenerate
// clouds with a purely floating-point kernel.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
}  // namespace

OrientedBox oriented_bounding_box(const std::vector<Eigen::Vector3d>& points, size_t max_points,
                                  unsigned seed) {
  OrientedBox box;
  if (points.empty()) return box;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // world -> box frame
  if (points.size() >= 4) {
    const size_t step = std::max<size_t>(1, points.size() / std::max<size_t>(max_points, 4));
    std::vector<Point> pts;
    pts.reserve(points.size() / step + 1);
    for (size_t i = 0; i < points.size(); i += step)
      pts.emplace_back(points[i].x(), points[i].y(), points[i].z());
    Kernel::Aff_transformation_3 tf;
    CGAL::oriented_bounding_box(pts, tf, CGAL::parameters::random_seed(seed));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = tf.m(i, j);
    // CGAL returns a rotation; re-orthonormalise against rounding and make it proper.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    R = svd.matrixU() * svd.matrixV().transpose();
    if (R.determinant() < 0) R.row(2) *= -1;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : points) {
    const Eigen::Vector3d q = R * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  box.size = hi - lo;
  box.pose.linear() = R.transpose();
  box.pose.translation() = R.transpose() * (0.5 * (lo + hi));
  return box;
}

bool min_area_rectangle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d* size,
                        Eigen::Vector2d* center, Eigen::Vector2d* direction) {
  using P2 = Kernel::Point_2;
  if (points.size() < 3) return false;
  std::vector<P2> pts, hull;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  if (hull.size() < 3) return false;
  std::vector<P2> rect;
  CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(rect));
  if (rect.size() != 4) return false;
  const Eigen::Vector2d r0(rect[0].x(), rect[0].y()), r1(rect[1].x(), rect[1].y()),
      r2(rect[2].x(), rect[2].y());
  const Eigen::Vector2d e0 = r1 - r0, e1 = r2 - r1;
  *size = Eigen::Vector2d(e0.norm(), e1.norm());
  *center = 0.5 * (r0 + r2);
  *direction = e0.norm() > 0 ? Eigen::Vector2d(e0.normalized()) : Eigen::Vector2d(1, 0);
  return true;
}

}  // namespace shelfplan
