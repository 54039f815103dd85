#pragma once
// Symmetries of primitives and symmetry-aware pose errors: a box seen upside down is the same
// box, so the error of an estimate is its distance to the nearest equivalent ground-truth pose.
#include <Eigen/Core>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"

namespace shelfplan {

// The rotations S (object frame) with shape(S x) = shape(x): pose T and T*S look the same.
struct Symmetries {
  // Finite part, identity first. Cuboid: identity and the 180 deg flips about x, y, z; equal
  // edges add the 90 deg turns (and 120 deg for a cube) that swap them: 4, 8 or 24 rotations.
  // Cylinder: identity and the flip about x (180 deg, exchanges the caps).
  std::vector<Eigen::Matrix3d> discrete;
  // Cylinder: any rotation about the object z axis is a symmetry too.
  bool continuous_z = false;
};

// Edges that differ by less than `relative_tolerance` of the larger one count as equal.
Symmetries symmetries(const Primitive& primitive, double relative_tolerance = 1e-6);

struct PoseError {
  double position = 0;  // m, distance between centroids (symmetries fix the centroid)
  double rotation = 0;  // rad, smallest angle to an equivalent ground-truth orientation
  // Rotation of the object frame that best maps the ground truth onto the estimate: the
  // estimate's axes are truth.linear() * best_symmetry (for cylinders about the axis only).
  Eigen::Matrix3d best_symmetry = Eigen::Matrix3d::Identity();
};

// Rotation error in [0, pi] between an estimated and a true orientation of the same primitive,
// the minimum over its symmetries. For a cylinder this is the angle between the axes (up to
// sign), since rotations about the axis cannot be observed.
double symmetric_rotation_error(const Symmetries& sym, const Eigen::Matrix3d& estimate,
                                const Eigen::Matrix3d& truth, Eigen::Matrix3d* best = nullptr);

PoseError symmetric_pose_error(const Primitive& primitive, const Pose& estimate, const Pose& truth);

// The pose equivalent to `target` under the primitive's symmetries whose orientation is nearest
// to `reference`'s (same position): a goal expressed so that a planner comparing frames, not
// shapes, sees the rotation that is really left (none for a box flipped end over end).
Pose nearest_equivalent_pose(const Primitive& primitive, const Pose& reference, const Pose& target);

// ADD-S style: add_distance between estimate and the best equivalent truth over the discrete
// symmetries (for a cylinder, after aligning the axes), in metres.
double symmetric_add_distance(const Primitive& primitive, const Pose& estimate, const Pose& truth);

// Dimension error after matching axes: the estimated size re-ordered by the symmetry that
// best maps truth onto the estimate, minus the true size (per object axis, metres). The
// estimate's object frame may label its edges in another order than the truth's.
Eigen::Vector3d matched_size_error(const Primitive& truth, const Pose& truth_pose,
                                   const Primitive& estimate, const Pose& estimate_pose);

// Re-labels the axes of a cuboid estimate (pose columns and size entries together, so the
// shape is unchanged) to line up with a reference pose's axes: the proper signed permutation
// that maximises alignment. Errors against a ground truth are then measured per matching axis.
// Cylinders are returned unchanged (their axis is z in both).
void relabel_axes_like(const Pose& reference, Primitive* primitive, Pose* pose);

}  // namespace shelfplan
