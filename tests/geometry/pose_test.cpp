#include "geometry/pose.h"

#include <gtest/gtest.h>

#include <random>

namespace shelfplan {
namespace {

Vector6d random_twist(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector6d xi;
  for (int i = 0; i < 6; ++i) xi[i] = u(rng);
  return xi;
}

TEST(Se3, ExpLogRoundTrip) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1000; ++k) {
    const Vector6d xi = random_twist(rng, 1.0);
    if (xi.tail<3>().norm() > 3.0) continue;
    EXPECT_LT((se3_log(se3_exp(xi)) - xi).norm(), 1e-9);
  }
}

TEST(Se3, SmallAnglesAreAccurate) {
  Vector6d xi;
  xi << 0.1, -0.2, 0.3, 1e-9, -2e-9, 3e-9;
  EXPECT_LT((se3_log(se3_exp(xi)) - xi).norm(), 1e-12);
}

// Angles where the closed forms cancel: 1e-7 .. 1e-1 rad, relative error stays at rounding.
TEST(Se3, LogIsAccurateAcrossSmallAngles) {
  for (double angle = 1e-7; angle < 0.2; angle *= 3.7) {
    Vector6d xi;
    xi << 0.3, -0.2, 0.1, 0, 0, 0;
    xi.tail<3>() = angle * Eigen::Vector3d(1, 2, -2).normalized();
    const Vector6d back = se3_log(se3_exp(xi));
    EXPECT_LT((back.head<3>() - xi.head<3>()).norm() / xi.head<3>().norm(), 1e-12) << angle;
    EXPECT_LT((back.tail<3>() - xi.tail<3>()).norm(), 1e-15 + 1e-12 * angle) << angle;
  }
}

TEST(Se3, ExpOfPureTranslationMoves) {
  Vector6d xi = Vector6d::Zero();
  xi.head<3>() << 1, 2, 3;
  EXPECT_TRUE(se3_exp(xi).translation().isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(Se3, AdjointMapsTwistsConsistently) {
  // T exp(xi) T^-1 = exp(Ad_T xi)
  std::mt19937_64 rng(3);
  const Pose T = se3_exp(random_twist(rng, 1.0));
  const Vector6d xi = random_twist(rng, 0.5);
  const Pose lhs = T * se3_exp(xi) * T.inverse();
  const Pose rhs = se3_exp(adjoint(T) * xi);
  EXPECT_LT((lhs.matrix() - rhs.matrix()).norm(), 1e-9);
}

TEST(PoseDistance, TranslationPlusHalfAngle) {
  Pose a = Pose::Identity(), b = Pose::Identity();
  b.translation() << 0.3, 0.4, 0;
  b.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(pose_distance(a, b), 0.5 + 0.25, 1e-12);
}

TEST(Add, MeanPointDistance) {
  Pose a = Pose::Identity(), b = Pose::Identity();
  b.translation() << 0, 0, 0.02;
  EXPECT_NEAR(add_distance(a, b, {{1, 0, 0}, {0, 1, 0}}), 0.02, 1e-12);
}

}  // namespace
}  // namespace shelfplan
