#include "geometry/contact_grid.h"

#include <gtest/gtest.h>

#include <map>

namespace shelfplan {
namespace {

void expect_on_surface_with_outward_normals(const Primitive& p) {
  for (const SurfacePoint& s : contact_grid(p)) {
    EXPECT_NEAR(surface_signed_distance(p, s.point), 0.0, 1e-12) << s.face;
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-12);
    // Outward: stepping along the normal leaves the solid, stepping against it enters.
    EXPECT_GT(surface_signed_distance(p, s.point + 1e-4 * s.normal), 0.5e-4);
    EXPECT_LT(surface_signed_distance(p, s.point - 1e-4 * s.normal), -0.5e-4);
    // And it is the normal of the face the point lies on.
    const SurfacePoint c = closest_surface_point(p, s.point + 1e-5 * s.normal);
    EXPECT_LT((c.normal - s.normal).norm(), 1e-9) << s.face;
  }
}

TEST(ContactGrid, CuboidHas24PointsFourPerFace) {
  const Primitive box = Primitive::cuboid(0.06, 0.158, 0.21);
  const auto grid = contact_grid(box);
  ASSERT_EQ(grid.size(), 24u);
  std::map<std::string, int> per_face;
  for (const auto& s : grid) ++per_face[s.face];
  EXPECT_EQ(per_face.size(), 6u);
  for (const auto& [face, n] : per_face) EXPECT_EQ(n, 4) << face;
  expect_on_surface_with_outward_normals(box);
}

TEST(ContactGrid, CylinderHas46Points) {
  const Primitive can = Primitive::cylinder(0.033, 0.101);
  const auto grid = contact_grid(can);
  ASSERT_EQ(grid.size(), 46u);
  std::map<std::string, int> per_face;
  for (const auto& s : grid) ++per_face[s.face];
  EXPECT_EQ(per_face["side"], 36);
  EXPECT_EQ(per_face["z+"], 5);
  EXPECT_EQ(per_face["z-"], 5);
  expect_on_surface_with_outward_normals(can);
}

TEST(ContactGrid, PointsAreDistinctAndCentred) {
  for (const Primitive& p :
       {Primitive::cuboid(0.05, 0.075, 0.05), Primitive::cylinder(0.05, 0.14)}) {
    const auto grid = contact_grid(p);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < grid.size(); ++i) {
      mean += grid[i].point / grid.size();
      for (size_t j = 0; j < i; ++j) EXPECT_GT((grid[i].point - grid[j].point).norm(), 1e-3);
    }
    // An even layout is symmetric: its points average to the centroid.
    EXPECT_LT(mean.norm(), 1e-12);
  }
}

TEST(ContactGrid, CuboidPointsAreCellCentresOfEachFace) {
  const Primitive box = Primitive::cuboid(0.04, 0.08, 0.12);
  for (const auto& s : contact_grid(box)) {
    const Eigen::Vector3d tangential = s.point - s.point.dot(s.normal) * s.normal;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(s.normal[a]) < 0.5) {
        EXPECT_NEAR(std::abs(tangential[a]), box.size[a] / 4, 1e-12);
      }
    }
  }
}

TEST(SurfaceDistance, MatchesAnalyticValues) {
  const Primitive box = Primitive::cuboid(0.2, 0.4, 0.6);
  EXPECT_NEAR(surface_signed_distance(box, {0, 0, 0}), -0.1, 1e-12);
  EXPECT_NEAR(surface_signed_distance(box, {0.4, 0, 0}), 0.3, 1e-12);
  EXPECT_NEAR(surface_signed_distance(box, {0.1 + 0.3, 0.2 + 0.4, 0}), 0.5, 1e-12);
  const Primitive can = Primitive::cylinder(0.1, 0.4);
  EXPECT_NEAR(surface_signed_distance(can, {0, 0, 0}), -0.1, 1e-12);
  EXPECT_NEAR(surface_signed_distance(can, {0, 0, 0.5}), 0.3, 1e-12);
  EXPECT_NEAR(surface_signed_distance(can, {0.3, 0, 0}), 0.2, 1e-12);
}

}  // namespace
}  // namespace shelfplan
