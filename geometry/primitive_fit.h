#pragma once
// Fitting a cuboid or a cylinder to the (partial, noisy) points of one object: initial
// estimates as the reference describes (normal clusters for cuboids, the rotated-OBB test for
// cylinders), then robust nonlinear least squares with Ceres over pose and dimensions
// (point-to-surface residuals, Cauchy loss, bounded dimensions, no penetration of the shelf
// planes). Ceres and CGAL stay in the .cpp files.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct FitOptions {
  double cluster_angle_deg = 15;   // normals within this angle form one cluster
  double extent_quantile = 0.005;  // robust extremes of the projections (each side)
  double robust_scale = 0.0015;    // m, Cauchy loss scale of the point residuals
  int max_iterations = 20;         // first refinement; the second gets half
  double fallback_rms = 0.003;     // m, also try CGAL's box when the normal-cluster fit is worse
  double min_dimension = 0.008, max_dimension = 0.6;  // m, bounds of every edge / diameter
  double size_prior_weight = 0.3;  // pulls unobserved dimensions to the projected extents
  double plane_weight = 30.0;      // no-penetration of the shelf planes
  size_t max_points = 300;         // points used by the refinement (even subsample)
  // Hand-written derivatives of the point residuals (exact, as AutoDiff's; several times
  // fewer instructions). false = Ceres AutoDiff, kept to test the derivatives against.
  bool analytic_derivatives = true;
};

struct PrimitiveFit {
  bool valid = false;
  std::string message;  // why not valid
  Primitive primitive;
  Pose pose = Pose::Identity();
  // Point-to-surface distances of all object points to the fitted surface (m): RMS of the
  // best 90 % (outliers trimmed), and the median.
  double trimmed_rms = std::numeric_limits<double>::infinity();
  double median_distance = std::numeric_limits<double>::infinity();
  int iterations = 0;
  std::string initialisation;  // which initial estimate won
};

// Object points (world) and their unit normals facing the camera.
PrimitiveFit fit_cuboid(const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Eigen::Vector3d>& normals,
                        const std::vector<Plane>& planes, const FitOptions& options = {});
PrimitiveFit fit_cylinder(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Eigen::Vector3d>& normals,
                          const std::vector<Plane>& planes, const FitOptions& options = {});

// Surface distance statistics of `points` to a primitive at `pose` (fills trimmed_rms and
// median_distance of `fit`).
void score_fit(const std::vector<Eigen::Vector3d>& points, PrimitiveFit* fit);

// Re-labels the axes of a fitted pose canonically: a cuboid's z is the edge closest to `up`
// and x the one closest to `forward`; a cylinder's z is its axis pointing up-ish and x the
// projection of `forward`. The shape is unchanged (size permuted to match).
void canonicalise_fit(PrimitiveFit* fit, const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ(),
                      const Eigen::Vector3d& forward = Eigen::Vector3d::UnitX());

}  // namespace shelfplan
