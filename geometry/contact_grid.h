#pragma once
// Evenly spaced grids of candidate robot-object contact points on a primitive's surface, with
// outward unit normals, in the object frame (the reference's HFVC parameter grid).
//
// Layout (fixed counts, as the reference: 24 for a cuboid, 46 for a cylinder):
//  - cuboid: each of the 6 faces is split into a 2x2 grid of equal cells and the 4 cell centres
//    are used: (+-a/4, +-b/4) on a face with edge lengths a, b. 6 x 4 = 24.
//  - cylinder: the side is split into 3 equal height bands x 12 equal angular sectors and the
//    36 cell centres are used (rings at z = -H/3, 0, H/3, azimuth 0, 30, ..., 330 deg); each cap
//    is split into 5 equal-area cells, a central disc of radius R/sqrt(5) (its centre) and four
//    annular quarters whose points sit at the annulus' median-area radius R*sqrt(3/5), azimuth
//    0, 90, 180, 270 deg. 36 + 2 x 5 = 46.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/primitive.h"

namespace shelfplan {

struct SurfacePoint {
  Eigen::Vector3d point;   // on the surface, object frame
  Eigen::Vector3d normal;  // outward unit normal, object frame
  std::string face;        // cuboid: "x+", "x-", "y+", ...; cylinder: "side", "z+", "z-"
};

inline constexpr int kCuboidGridPoints = 24;
inline constexpr int kCylinderGridPoints = 46;

std::vector<SurfacePoint> contact_grid(const Primitive& primitive);

// Signed distance from an object-frame point to the primitive's surface (negative inside).
double surface_signed_distance(const Primitive& primitive, const Eigen::Vector3d& point);

// Outward unit normal of the surface point nearest to `point` (object frame), and its face name.
SurfacePoint closest_surface_point(const Primitive& primitive, const Eigen::Vector3d& point);

}  // namespace shelfplan
