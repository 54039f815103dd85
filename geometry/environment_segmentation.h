#pragma once
// Environment segmentation (the reference's first perception step): an oriented box fitted to
// the whole scene gives the shelf's directions; each box face is searched for the shelf
// surface just inside it (the wall's inner face lies a wall thickness inside the outer box),
// and points near those planes are labelled floor / back / left / right / top.
#include <string>
#include <vector>

#include "geometry/depth_camera.h"
#include "geometry/oriented_box.h"
#include "geometry/segment_label.h"
#include "geometry/shelf.h"

namespace shelfplan {

struct EnvironmentOptions {
  double band = 0.05;              // m, depth inside each box face searched for a shelf surface
  double bin = 0.002;              // m, histogram bin of that search
  double inlier_distance = 0.004;  // m, least distance for plane inliers and environment labels
  double inlier_sigmas = 3.5;      // ... or this many noise sigmas measured on the floor
  int min_plane_points = 150;      // fewer inliers: no plane on this face
  double min_peak_fraction = 0.3;  // share of the face's band points on the plane
  double min_coverage = 0.2;       // share of the face's 2 cm cells with inliers
  double coverage_cell = 0.02;     // m
  double max_plane_tilt_deg = 20;  // between a plane's normal and its box face's
  double max_floor_beyond = 0.01;  // share of floor points behind a wall that rejects it
  // Walls are flat and stand upright. An object's face near the edge of a floor without that
  // wall, together with the object's top and the floor strip beside it, can pass every test
  // above as a tilted, thick "wall" (normal 4-18 degrees off horizontal, spread 6-8 mm where
  // real walls spread no more than the depth noise): a wall's normal must be within
  // max_wall_tilt_deg of horizontal, and its spread (robust sigma about the plane) at most
  // max_wall_spread + max_wall_spread_floor_factor * the floor's.
  double max_wall_tilt_deg = 5;
  double max_wall_spread = 0.001;  // m
  double max_wall_spread_floor_factor = 2.5;
  // The scene box. The shelf stands upright and gravity is known, so by default the box is
  // upright: CGAL's minimum-area rectangle of the horizontal projection times the vertical
  // extent (about 5 M instructions per scene). `upright_box = false` uses CGAL's 3D optimal
  // box (about 135 M instructions for 1000 points, a third of all perception) and falls back
  // to the upright box when none of its axes is within max_box_tilt_deg of gravity.
  bool upright_box = true;
  double max_box_tilt_deg = 5;       // CGAL's box needs an axis this close to gravity
  size_t obb_max_points = 1000;      // subsample for CGAL's optimisation
  size_t search_max_points = 30000;  // subsample for the plane search (all points get labels)
};

struct EnvironmentPlane {
  Plane plane;  // normal into the free space, plane.name = "floor", "back", ...
  SegmentLabel label = SegmentLabel::kNone;
  int inliers = 0;
  double coverage = 0;         // share of the box face covered by inliers
  double rms = 0;              // m, inlier distance to the plane
  double noise_sigma = 0;      // m, robust spread of the points about the plane
  double inlier_distance = 0;  // m, used for this plane's inliers and labels
};

enum class EnvironmentStatus { kOk, kTooFewPoints, kNoFloor };
const char* to_string(EnvironmentStatus s);

struct EnvironmentEstimate {
  EnvironmentStatus status = EnvironmentStatus::kOk;
  std::string message;
  OrientedBox scene_box;                 // box of the whole scene (upright unless options say not)
  bool upright_fallback = false;         // CGAL's box was asked for but had no axis near gravity
  double noise_sigma = 0;                // m, spread of the floor points about the floor plane
  std::vector<EnvironmentPlane> planes;  // floor first when found
  // Per input point: a shelf label, kClutter (outside the free space bounded by the planes:
  // slab edges, outer faces) or kNone (inside: object candidate).
  std::vector<SegmentLabel> labels;
  const EnvironmentPlane* find(const std::string& name) const;
};

// `up` is the gravity-up direction (world +z); "back" is the face that looks towards the
// cameras, "left"/"right" follow from up x (into the shelf).
EnvironmentEstimate segment_environment(const LabelledCloud& cloud,
                                        const EnvironmentOptions& options = {},
                                        const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

}  // namespace shelfplan
