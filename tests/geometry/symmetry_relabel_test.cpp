#include <gtest/gtest.h>

#include "geometry/symmetry.h"

namespace shelfplan {
namespace {

TEST(RelabelAxes, PermutedEstimateMatchesTheTruth) {
  const Primitive truth = Primitive::cuboid(0.03, 0.08, 0.12);
  Pose tp = Pose::Identity();
  tp.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The same box described with its axes cycled (x <- y <- z) and a 1 degree error.
  Primitive est = Primitive::cuboid(0.08, 0.12, 0.03);
  Pose ep = tp;
  Eigen::Matrix3d cycle;
  cycle << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // columns: new x = old y, new y = old z, new z = old x
  ep.linear() = tp.linear() * cycle *
                Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  relabel_axes_like(tp, &est, &ep);
  EXPECT_LT((est.size - truth.size).norm(), 1e-12);
  EXPECT_NEAR(symmetric_pose_error(truth, ep, tp).rotation, M_PI / 180, 1e-9);
  EXPECT_NEAR(ep.linear().determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace shelfplan
