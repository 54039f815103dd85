#include "geometry/primitive.h"

#include <gtest/gtest.h>

#include "geometry/catalogue.h"
#include "geometry/scene.h"

namespace shelfplan {
namespace {

// Every stable pose rests: the centroid sits at centre_height, the lowest point of the
// object touches the floor (z = 0), and the named face points down.
TEST(StablePoses, EveryCatalogueObjectRestsOnTheFloor) {
  for (const auto& e : catalogue()) {
    for (const StablePose& s : e.primitive.stable_poses()) {
      EXPECT_LT((s.rotation * s.down - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12) << e.name;
      for (double yaw : {0.0, 0.7, -2.0}) {
        Placement pl;
        pl.stable_pose = s.name;
        pl.yaw = yaw;
        pl.position = {0.01, -0.02};
        const Pose pose = placement_pose(e.primitive, pl);
        EXPECT_NEAR(pose.translation().z(), s.center_height, 1e-12);
        Eigen::Vector3d lo, hi;
        world_bounds(e.primitive, pose, &lo, &hi);
        EXPECT_NEAR(lo.z(), 0.0, 1e-12) << e.name << " " << s.name;
        double lowest = 1;
        for (const auto& m : e.primitive.model_points()) lowest = std::min(lowest, (pose * m).z());
        EXPECT_NEAR(lowest, 0.0, 1e-12) << e.name << " " << s.name;
      }
    }
  }
}

TEST(StablePoses, Counts) {
  EXPECT_EQ(Primitive::cuboid(0.1, 0.2, 0.3).stable_poses().size(), 6u);
  EXPECT_EQ(Primitive::cylinder(0.03, 0.1).stable_poses().size(), 3u);
  const StablePose side = Primitive::cylinder(0.03, 0.1).stable_pose("side");
  EXPECT_NEAR(side.center_height, 0.03, 1e-12);
}

TEST(Catalogue, HasAtLeastEightObjectsAndScalesInRange) {
  EXPECT_GE(catalogue().size(), 8u);
  std::mt19937_64 rng(1);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d s = random_scale(PrimitiveType::kCylinder, rng);
    EXPECT_EQ(s.x(), s.y());
    EXPECT_GE(s.minCoeff(), 0.6);
    EXPECT_LE(s.maxCoeff(), 1.3);
  }
}

}  // namespace
}  // namespace shelfplan
