#include "geometry/symmetry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace shelfplan {

Symmetries symmetries(const Primitive& p, double relative_tolerance) {
  Symmetries out;
  if (p.type == PrimitiveType::kCylinder) {
    out.discrete.push_back(Eigen::Matrix3d::Identity());
    out.discrete.push_back(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
    out.continuous_z = true;
    return out;
  }
  // Every proper signed permutation matrix R with R(i, perm[i]) = sign[i] maps the box onto
  // itself exactly when size[i] == size[perm[i]] for every i.
  auto equal = [&](double a, double b) {
    return std::abs(a - b) <= relative_tolerance * std::max(std::abs(a), std::abs(b));
  };
  std::array<int, 3> perm = {0, 1, 2};
  do {
    bool ok = true;
    for (int i = 0; i < 3; ++i) ok = ok && equal(p.size[i], p.size[perm[i]]);
    if (!ok) continue;
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) R(i, perm[i]) = (signs >> i) & 1 ? -1.0 : 1.0;
      if (R.determinant() < 0) continue;
      if (R.isIdentity()) {
        out.discrete.insert(out.discrete.begin(), R);
      } else {
        out.discrete.push_back(R);
      }
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

namespace {

// D = S * E with S a rotation about z (after an optional flip): the twist part of D about z.
Eigen::Matrix3d best_cylinder_symmetry(const Eigen::Matrix3d& D) {
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  if (D(2, 2) < 0) F = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Dp = F.transpose() * D;
  // Swing-twist decomposition Dp = swing * twist(z): the twist quaternion is the projection of
  // Dp's quaternion onto (w, z).
  const Eigen::Quaterniond q(Dp);
  const double phi = 2 * std::atan2(q.z(), q.w());
  return F * Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

double symmetric_rotation_error(const Symmetries& sym, const Eigen::Matrix3d& estimate,
                                const Eigen::Matrix3d& truth, Eigen::Matrix3d* best) {
  const Eigen::Matrix3d D = truth.transpose() * estimate;  // estimate = truth * D
  if (sym.continuous_z) {
    const Eigen::Matrix3d S = best_cylinder_symmetry(D);
    if (best) *best = S;
    return std::acos(std::clamp(std::abs(D(2, 2)), 0.0, 1.0));
  }
  double err = std::numeric_limits<double>::infinity();
  for (const auto& S : sym.discrete) {
    const double e = rotation_angle(S.transpose() * D);
    if (e < err) {
      err = e;
      if (best) *best = S;
    }
  }
  return err;
}

PoseError symmetric_pose_error(const Primitive& primitive, const Pose& estimate,
                               const Pose& truth) {
  PoseError e;
  e.position = (estimate.translation() - truth.translation()).norm();
  e.rotation = symmetric_rotation_error(symmetries(primitive), estimate.linear(), truth.linear(),
                                        &e.best_symmetry);
  return e;
}

Pose nearest_equivalent_pose(const Primitive& primitive, const Pose& reference,
                             const Pose& target) {
  Pose out = target;
  out.linear() = target.linear() * symmetric_pose_error(primitive, reference, target).best_symmetry;
  return out;
}

double symmetric_add_distance(const Primitive& primitive, const Pose& estimate, const Pose& truth) {
  const PoseError e = symmetric_pose_error(primitive, estimate, truth);
  Pose t = truth;
  t.linear() = truth.linear() * e.best_symmetry;
  return add_distance(estimate, t, primitive.model_points());
}

Eigen::Vector3d matched_size_error(const Primitive& truth, const Pose& truth_pose,
                                   const Primitive& estimate, const Pose& estimate_pose) {
  // M(j, i) = cosine between estimate axis j and truth axis i.
  const Eigen::Matrix3d M = estimate_pose.linear().transpose() * truth_pose.linear();
  Eigen::Vector3d err;
  if (truth.type == PrimitiveType::kCylinder && estimate.type == PrimitiveType::kCylinder) {
    err << estimate.size.x() - truth.size.x(), estimate.size.y() - truth.size.y(),
        estimate.size.z() - truth.size.z();
    return err;
  }
  for (int i = 0; i < 3; ++i) {
    int j = 0;
    M.col(i).cwiseAbs().maxCoeff(&j);
    err[i] = estimate.size[j] - truth.size[i];
  }
  return err;
}

void relabel_axes_like(const Pose& reference, Primitive* primitive, Pose* pose) {
  if (primitive->type != PrimitiveType::kCuboid) return;
  // M(j, i) = cosine between estimate axis j and reference axis i.
  const Eigen::Matrix3d M = pose->linear().transpose() * reference.linear();
  std::array<int, 3> perm = {0, 1, 2}, best = perm;
  double best_score = -1;
  do {
    double score = 0;
    for (int i = 0; i < 3; ++i) score += std::abs(M(perm[i], i));
    if (score > best_score) best_score = score, best = perm;
  } while (std::next_permutation(perm.begin(), perm.end()));
  Eigen::Matrix3d R;
  Eigen::Vector3d size;
  for (int i = 0; i < 3; ++i) {
    // New axis i = old axis best[i], signed to point like the reference's axis i.
    const double s = M(best[i], i) >= 0 ? 1.0 : -1.0;
    R.col(i) = s * pose->linear().col(best[i]);
    size[i] = primitive->size[best[i]];
  }
  if (R.determinant() < 0) R.col(2) = -R.col(2);  // keep it a rotation: flip the last axis
  pose->linear() = R;
  primitive->size = size;
}

}  // namespace shelfplan
