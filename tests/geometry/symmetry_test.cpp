#include "geometry/symmetry.h"

#include <gtest/gtest.h>

#include <random>

namespace shelfplan {
namespace {

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

TEST(Symmetries, CountsDependOnEqualEdges) {
  EXPECT_EQ(symmetries(Primitive::cuboid(0.1, 0.2, 0.3)).discrete.size(), 4u);
  EXPECT_EQ(symmetries(Primitive::cuboid(0.1, 0.1, 0.3)).discrete.size(), 8u);
  EXPECT_EQ(symmetries(Primitive::cuboid(0.2, 0.2, 0.2)).discrete.size(), 24u);
  const Symmetries c = symmetries(Primitive::cylinder(0.05, 0.1));
  EXPECT_TRUE(c.continuous_z);
  EXPECT_EQ(c.discrete.size(), 2u);
}

TEST(Symmetries, EveryCuboidSymmetryMapsCornersOntoCorners) {
  for (const Primitive& p : {Primitive::cuboid(0.1, 0.2, 0.3), Primitive::cuboid(0.1, 0.3, 0.1),
                             Primitive::cuboid(0.2, 0.2, 0.2)}) {
    const auto corners = p.model_points();
    const Symmetries s = symmetries(p);
    EXPECT_TRUE(s.discrete.front().isIdentity());
    for (const auto& S : s.discrete) {
      EXPECT_NEAR(S.determinant(), 1.0, 1e-12);
      for (const auto& c : corners) {
        double best = 1;
        for (const auto& d : corners) best = std::min(best, (S * c - d).norm());
        EXPECT_LT(best, 1e-12);
      }
    }
  }
}

TEST(SymmetricError, FlippedBoxHasZeroError) {
  const Primitive box = Primitive::cuboid(0.06, 0.158, 0.21);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 20; ++k) {
    Pose truth = make_pose({0.1, 0.2, 0.3}, random_rotation(rng));
    for (const auto& S : symmetries(box).discrete) {
      Pose est = truth;
      est.linear() = truth.linear() * S;
      const PoseError e = symmetric_pose_error(box, est, truth);
      EXPECT_LT(e.rotation, 1e-6);
      EXPECT_LT(symmetric_add_distance(box, est, truth), 1e-9);
    }
  }
}

TEST(SymmetricError, SmallRotationIsMeasured) {
  const Primitive box = Primitive::cuboid(0.06, 0.158, 0.21);
  Pose truth = make_pose({0, 0, 0.1}, rot({1, 2, 3}, 0.7));
  // A flip plus a 5 degree error about a random axis gives a 5 degree error.
  Pose est = truth;
  est.linear() = truth.linear() * rot({0, 0, 1}, M_PI) * rot({1, -1, 0.5}, 5 * M_PI / 180);
  est.translation() += Eigen::Vector3d(0.003, -0.004, 0);
  const PoseError e = symmetric_pose_error(box, est, truth);
  EXPECT_NEAR(e.rotation, 5 * M_PI / 180, 1e-9);
  EXPECT_NEAR(e.position, 0.005, 1e-12);
  // A 90 degree turn about z is NOT a symmetry of a box with unequal x and y.
  est = truth;
  est.linear() = truth.linear() * rot({0, 0, 1}, M_PI / 2);
  EXPECT_NEAR(symmetric_pose_error(box, est, truth).rotation, M_PI / 2, 1e-9);
}

TEST(SymmetricError, CylinderIgnoresSpinAndFlip) {
  const Primitive can = Primitive::cylinder(0.033, 0.101);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Pose truth = make_pose({0, 0, 0}, random_rotation(rng));
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    const double tilt = 0.05 * (k + 1) / 20;
    Pose est = truth;
    est.linear() = truth.linear() * rot({0, 0, 1}, u(rng)) *
                   (k % 2 ? rot({1, 0, 0}, M_PI) : Eigen::Matrix3d::Identity()) *
                   rot({std::cos(u(rng)), std::sin(u(rng)), 0}, tilt);
    Eigen::Matrix3d best;
    const double e = symmetric_rotation_error(symmetries(can), est.linear(), truth.linear(), &best);
    EXPECT_NEAR(e, tilt, 1e-9);
    // The reported best symmetry realises that error.
    EXPECT_NEAR(rotation_angle((truth.linear() * best).transpose() * est.linear()), tilt, 1e-9);
    EXPECT_LT(symmetric_add_distance(can, est, truth), tilt * 0.06);
  }
}

TEST(NearestEquivalentPose, UndoesAFlipAndKeepsWhatIsLeft) {
  const Primitive box = Primitive::cuboid(0.06, 0.158, 0.21);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 20; ++k) {
    const Pose reference = make_pose({0.1, 0.0, 0.05}, random_rotation(rng));
    // The target: the reference turned 20 deg about its own z, then written with each of the
    // box's flips; the nearest equivalent is always the 20 deg turn itself.
    const Eigen::Matrix3d turned = reference.linear() * rot({0, 0, 1}, 20 * M_PI / 180);
    for (const auto& S : symmetries(box).discrete) {
      const Pose target = make_pose({0.3, 0.1, 0.05}, turned * S);
      const Pose near = nearest_equivalent_pose(box, reference, target);
      EXPECT_TRUE(near.translation().isApprox(target.translation()));
      EXPECT_NEAR(rotation_angle(near.linear().transpose() * turned), 0, 1e-6);
      // Still the same shape at the same place as the target.
      EXPECT_LT(symmetric_add_distance(box, near, target), 1e-9);
    }
  }
}

TEST(MatchedSizeError, PermutedAxesCompareTheRightEdges) {
  const Primitive truth = Primitive::cuboid(0.03, 0.08, 0.12);
  const Pose tp = make_pose({0, 0, 0}, rot({0, 0, 1}, 0.3));
  // The estimate labels the true y edge as its x and the true x edge as its y.
  const Primitive est = Primitive::cuboid(0.081, 0.029, 0.12);
  const Pose ep = make_pose({0, 0, 0}, tp.linear() * rot({0, 0, 1}, M_PI / 2));
  const Eigen::Vector3d err = matched_size_error(truth, tp, est, ep);
  EXPECT_NEAR(err.x(), -0.001, 1e-12);
  EXPECT_NEAR(err.y(), 0.001, 1e-12);
  EXPECT_NEAR(err.z(), 0.0, 1e-12);
}

}  // namespace
}  // namespace shelfplan
