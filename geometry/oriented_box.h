#pragma once
// Oriented bounding boxes (CGAL's optimal_bounding_box, kept in oriented_box.cpp) and point
// normals (PCA or CGAL jet fitting, in point_normals.cpp), behind plain Eigen types.
#include <Eigen/Core>
#include <vector>

#include "geometry/pose.h"

namespace shelfplan {

struct OrientedBox {
  Pose pose = Pose::Identity();                    // centre and axes (columns of the rotation)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full extents along the axes
  double volume() const { return size.prod(); }
};

// Approximately smallest-volume box containing the points (CGAL, fixed random seed, so the
// same input gives the same box). At most `max_points` points (an even subsample) go into
// CGAL's optimisation; the extents are then computed from every point. Fewer than 4 points
// give an axis-aligned box.
OrientedBox oriented_bounding_box(const std::vector<Eigen::Vector3d>& points,
                                  size_t max_points = 4000, unsigned seed = 0);

// Smallest-area rectangle containing 2D points (CGAL convex_hull_2 + min_rectangle_2): its
// side lengths (size), centre and the direction of its first side (unit). False for < 3 points.
bool min_area_rectangle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d* size,
                        Eigen::Vector2d* center, Eigen::Vector2d* direction);

// Unit point normals from the k nearest neighbours of each point, each flipped to face its
// viewpoint (viewpoints[i], e.g. the camera that saw point i):
// - kPca: the least-variance direction of the neighbours (exact k nearest on a uniform grid);
// - kJet: CGAL's jet_estimate_normals (a local quadric through the neighbours), about 15 times
//   the instructions for the same normals on the planar faces that matter to the fits.
enum class NormalMethod { kPca, kJet };
std::vector<Eigen::Vector3d> estimate_normals(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<Eigen::Vector3d>& viewpoints,
                                              unsigned k = 12,
                                              NormalMethod method = NormalMethod::kPca);

}  // namespace shelfplan
