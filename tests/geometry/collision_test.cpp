#include "geometry/collision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/scene.h"

namespace shelfplan {
namespace {

TEST(Collision, ObjectRestingOnTheFloorIsNotColliding) {
  const Shelf shelf;
  const Primitive box = Primitive::cuboid(0.05, 0.08, 0.1);
  const CollisionResult r = check_object_shelf(shelf, box, make_pose({0, 0, 0.05}));
  EXPECT_FALSE(r.in_collision);
  EXPECT_NEAR(r.distance, 0.0, 1e-6);
  EXPECT_EQ(r.shape_b, "floor");
}

TEST(Collision, DistanceToTheFloorAndWalls) {
  const Shelf shelf;  // inner 0.40 x 0.60 x 0.35, all walls
  const Primitive box = Primitive::cuboid(0.05, 0.08, 0.1);
  CollisionResult r = check_object_shelf(shelf, box, make_pose({0, 0, 0.06}));
  EXPECT_FALSE(r.in_collision);
  EXPECT_NEAR(r.distance, 0.01, 1e-6);
  EXPECT_EQ(r.shape_b, "floor");
  // 7 mm from the left wall (y = 0.3), 2 cm above the floor.
  r = check_object_shelf(shelf, box, make_pose({0, 0.3 - 0.04 - 0.007, 0.07}));
  EXPECT_NEAR(r.distance, 0.007, 1e-6);
  EXPECT_EQ(r.shape_b, "left");
  EXPECT_NEAR(r.point_b.y(), 0.3, 1e-6);
  EXPECT_NEAR(r.point_a.y(), 0.3 - 0.007, 1e-6);
}

TEST(Collision, PenetrationDepthIntoFloorAndWall) {
  const Shelf shelf;
  const Primitive box = Primitive::cuboid(0.05, 0.08, 0.1);
  CollisionResult r = check_object_shelf(shelf, box, make_pose({0, 0, 0.045}));
  EXPECT_TRUE(r.in_collision);
  EXPECT_NEAR(r.penetration_depth, 0.005, 1e-6);
  EXPECT_NEAR(r.distance, -0.005, 1e-6);
  r = check_object_shelf(shelf, box, make_pose({0.2 - 0.025 + 0.003, 0, 0.06}));
  EXPECT_TRUE(r.in_collision);
  EXPECT_EQ(r.shape_b, "back");
  EXPECT_NEAR(r.penetration_depth, 0.003, 1e-6);
}

TEST(Collision, MissingWallDoesNotCollide) {
  Shelf shelf;
  shelf.type = "floor";
  shelf.walls = walls_of_type("floor");
  const Primitive box = Primitive::cuboid(0.05, 0.08, 0.1);
  // Where the left wall would be: free, and the nearest slab is the floor 1 cm below.
  const CollisionResult r = check_object_shelf(shelf, box, make_pose({0, 0.3, 0.06}));
  EXPECT_FALSE(r.in_collision);
  EXPECT_NEAR(r.distance, 0.01, 1e-6);
}

TEST(Collision, LyingCylinderNearTheBackWall) {
  const Shelf shelf;
  const Primitive can = Primitive::cylinder(0.033, 0.101);
  Placement pl;
  pl.stable_pose = "side";  // axis along world x at zero yaw
  pl.position = {0.2 - 0.0505 - 0.02, 0};
  CollisionResult r = check_object_shelf(shelf, can, placement_pose(can, pl));
  EXPECT_FALSE(r.in_collision);
  // Touches the floor (distance ~0), 2 cm from the back wall.
  EXPECT_NEAR(r.distance, 0.0, 1e-5);
  CollisionRequest req;
  r = check_collision({primitive_shape(can, placement_pose(can, pl))}, {shelf_shapes(shelf)[1]},
                      req);
  EXPECT_EQ(r.shape_b, "back");
  EXPECT_NEAR(r.distance, 0.02, 1e-5);
  pl.position.x() += 0.025;  // now 5 mm into the back wall
  r = check_object_shelf(shelf, can, placement_pose(can, pl));
  EXPECT_TRUE(r.in_collision);
  EXPECT_NEAR(r.penetration_depth, 0.005, 2e-4);
}

Pose tcp_pointing_down(double x, double y, double z) {
  Pose p = make_pose({x, y, z});
  p.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return p;
}

TEST(Collision, GripperModelGeometry) {
  const GripperModel g;
  const auto shapes = g.shapes(Pose::Identity());
  ASSERT_EQ(shapes.size(), 3u);
  // Inner finger faces at +-opening/2, fingertips tip_beyond_tcp past the TCP, palm top at the
  // flange.
  EXPECT_NEAR(shapes[1].pose.translation().y() - shapes[1].size.y() / 2, g.opening / 2, 1e-12);
  EXPECT_NEAR(shapes[2].pose.translation().y() + shapes[2].size.y() / 2, -g.opening / 2, 1e-12);
  EXPECT_NEAR(shapes[1].pose.translation().z() + shapes[1].size.z() / 2, g.tip_beyond_tcp, 1e-12);
  EXPECT_NEAR(shapes[0].pose.translation().z() - shapes[0].size.z() / 2, -g.flange_to_tcp, 1e-12);
  EXPECT_NEAR(shapes[0].pose.translation().z() + shapes[0].size.z() / 2, g.finger_base_z(), 1e-12);
}

TEST(Collision, GripperAboveAndAroundAnObject) {
  const GripperModel g;  // opening 8 cm
  const Primitive box = Primitive::cuboid(0.05, 0.05, 0.1);
  const Pose obj = make_pose({0, 0, 0.05});
  // Fingertips 3 cm above the top face of a box wider than the opening (fingers over it).
  const Primitive wide = Primitive::cuboid(0.05, 0.12, 0.1);
  CollisionResult r =
      check_gripper_object(g, tcp_pointing_down(0, 0, 0.1 + g.tip_beyond_tcp + 0.03), wide, obj);
  EXPECT_FALSE(r.in_collision);
  EXPECT_NEAR(r.distance, 0.03, 1e-6);
  // Over the narrow box the fingers pass beside it: the nearest is a finger's inner edge,
  // 1.5 cm sideways and 3 cm up.
  r = check_gripper_object(g, tcp_pointing_down(0, 0, 0.1 + g.tip_beyond_tcp + 0.03), box, obj);
  EXPECT_NEAR(r.distance, std::hypot(0.03, 0.015), 1e-6);
  // Straddling it, fingers 3 cm down its sides: 1.5 cm between each finger and the box, the
  // palm 0.044 - 0.03 + 0.01 = 2.4 cm above it.
  r = check_gripper_object(g, tcp_pointing_down(0, 0, 0.1 - 0.03 + g.tip_beyond_tcp), box, obj);
  EXPECT_FALSE(r.in_collision);
  EXPECT_NEAR(r.distance, 0.015, 1e-6);
  // Closed to 3 cm on a 5 cm box: both fingers penetrate 1 cm.
  GripperModel closed = g;
  closed.opening = 0.03;
  r = check_gripper_object(closed, tcp_pointing_down(0, 0, 0.1 - 0.03 + g.tip_beyond_tcp), box,
                           obj);
  EXPECT_TRUE(r.in_collision);
  EXPECT_NEAR(r.penetration_depth, 0.01, 1e-6);
}

TEST(Collision, GripperAgainstTheShelf) {
  const Shelf shelf;
  const GripperModel g;
  // Pointing down, fingertips 2 cm above the floor: free, 2 cm away.
  CollisionResult r =
      check_gripper_shelf(shelf, g, tcp_pointing_down(0, 0, 0.02 + g.tip_beyond_tcp));
  EXPECT_FALSE(r.in_collision);
  EXPECT_NEAR(r.distance, 0.02, 1e-6);
  EXPECT_EQ(r.shape_b, "floor");
  // Palm (20.4 cm wide along y) pushed 1 cm into the left wall.
  r = check_gripper_shelf(shelf, g, tcp_pointing_down(0, 0.3 - 0.102 + 0.01, 0.2));
  EXPECT_TRUE(r.in_collision);
  EXPECT_EQ(r.shape_a, "palm");
  EXPECT_EQ(r.shape_b, "left");
  EXPECT_NEAR(r.penetration_depth, 0.01, 1e-6);
}

TEST(Collision, FastRejectWithoutDistance) {
  const Shelf shelf;
  CollisionRequest req;
  req.compute_distance = false;
  const CollisionResult r =
      check_object_shelf(shelf, Primitive::cuboid(0.05, 0.05, 0.05), make_pose({0, 0, 0.1}), req);
  EXPECT_FALSE(r.in_collision);
  EXPECT_EQ(r.pairs_checked, 0);
}

}  // namespace
}  // namespace shelfplan
