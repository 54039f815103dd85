// The outline pictures draw: every segment lies on the primitive's surface edges, a cuboid has
// its 12 edges (each of one side's length), a cylinder two closed rims and 4 side lines.
#include "geometry/primitive_outline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shelfplan {
namespace {

TEST(PrimitiveOutline, CuboidHasItsTwelveEdgesAtThePose) {
  const Primitive box = Primitive::cuboid(0.1, 0.2, 0.3);
  const Pose pose = make_pose({0.5, -0.1, 0.2},
                              Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  const std::vector<Segment3> s = primitive_outline(box, pose);
  ASSERT_EQ(s.size(), 12u);
  int by_length[3] = {0, 0, 0};
  for (const auto& [a, b] : s) {
    const double len = (b - a).norm();
    for (int k = 0; k < 3; ++k) by_length[k] += std::abs(len - box.size[k]) < 1e-12;
    // Both ends are corners: |local coordinate| = half the size on every axis.
    for (const Eigen::Vector3d& p : {a, b}) {
      const Eigen::Vector3d local = pose.inverse() * p;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(local[k]), box.size[k] / 2, 1e-12);
    }
  }
  EXPECT_EQ(by_length[0], 4);
  EXPECT_EQ(by_length[1], 4);
  EXPECT_EQ(by_length[2], 4);
}

TEST(PrimitiveOutline, CylinderHasTwoRimsAndFourSideLines) {
  const Primitive can = Primitive::cylinder(0.04, 0.12);
  const Pose pose = make_pose({0.1, 0.2, 0.06});
  const std::vector<Segment3> s = primitive_outline(can, pose, 24);
  ASSERT_EQ(s.size(), 2u * 24 + 4);
  int sides = 0;
  double rim_length = 0;
  for (const auto& [a, b] : s) {
    const Eigen::Vector3d la = pose.inverse() * a, lb = pose.inverse() * b;
    EXPECT_NEAR(la.head<2>().norm(), 0.04, 1e-12);  // on the mantle
    EXPECT_NEAR(lb.head<2>().norm(), 0.04, 1e-12);
    if (std::abs(la.z() - lb.z()) > 1e-9) {
      ++sides;
      EXPECT_NEAR(std::abs(la.z() - lb.z()), 0.12, 1e-12);
    } else {
      EXPECT_NEAR(std::abs(la.z()), 0.06, 1e-12);
      rim_length += (b - a).norm();
    }
  }
  EXPECT_EQ(sides, 4);
  // Two 24-gon rims: close to 2 * 2 pi r.
  EXPECT_NEAR(rim_length, 2 * 24 * 2 * 0.04 * std::sin(M_PI / 24), 1e-12);
}

}  // namespace
}  // namespace shelfplan
