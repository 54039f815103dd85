#include "geometry/perception.h"

#include <gtest/gtest.h>

#include "geometry/catalogue.h"
#include "geometry/perception_bench.h"
#include "geometry/perception_eval.h"
#include "geometry/scene.h"

namespace shelfplan {
namespace {

struct Case {
  const char* object;
  const char* stable_pose;
  const char* shelf;
  Eigen::Vector2d position;
  double yaw;
};

PerceptionErrors run(const Case& c, const DepthNoise& noise, PerceptionResult* out = nullptr) {
  Shelf shelf;
  shelf.type = c.shelf;
  shelf.walls = walls_of_type(c.shelf);
  const Primitive p = find_catalogue_entry(c.object)->primitive;
  Placement pl;
  pl.position = c.position;
  pl.yaw = c.yaw;
  pl.stable_pose = c.stable_pose;
  const Pose pose = placement_pose(p, pl);
  const Observation obs = observe_scene(shelf, p, pose, noise, 7);
  const PerceptionResult r = perceive(obs.cloud);
  EXPECT_EQ(r.status, PerceptionStatus::kOk) << r.message;
  if (out) *out = r;
  return evaluate_perception(p, pose, r, obs.cloud);
}

TEST(Perception, RecoversABoxWithoutNoise) {
  PerceptionResult r;
  const PerceptionErrors e =
      run({"cracker_box", "z-", "full", {0.02, 0.05}, 0.4}, DepthNoise::none(), &r);
  EXPECT_TRUE(e.type_correct);
  EXPECT_LT(e.position_mm, 2.0);
  EXPECT_LT(e.rotation_deg, 1.0);
  EXPECT_LT(e.max_dimension_mm, 3.0);
  EXPECT_GT(e.object_iou, 0.95);
  // Every shelf surface of a full shelf is found, with the right offsets.
  Shelf shelf;
  ASSERT_EQ(r.planes.size(), shelf.planes().size());
  for (const Plane& truth : shelf.planes()) {
    bool found = false;
    for (const auto& p : r.planes) {
      if (p.plane.name != truth.name) continue;
      found = true;
      EXPECT_GT(p.plane.normal.dot(truth.normal), std::cos(1.0 * M_PI / 180)) << truth.name;
      EXPECT_NEAR(p.plane.offset, truth.offset, 0.002) << truth.name;
    }
    EXPECT_TRUE(found) << truth.name;
  }
}

TEST(Perception, RecoversALyingBoxNearTheWallWithNoise) {
  const PerceptionErrors e =
      run({"sugar_box", "y+", "corner_left", {0.05, 0.2}, 0.0}, DepthNoise{});
  EXPECT_TRUE(e.type_correct);
  EXPECT_LT(e.position_mm, 5.0);
  EXPECT_LT(e.rotation_deg, 3.0);
  EXPECT_LT(e.max_dimension_mm, 8.0);
}

TEST(Perception, RecoversUprightAndLyingCylinders) {
  for (const Case& c : {Case{"master_chef_can", "z-", "full", {0.0, -0.05}, 0.0},
                        Case{"tomato_soup_can", "side", "no_top", {0.05, 0.1}, 0.6}}) {
    const PerceptionErrors e = run(c, DepthNoise{});
    EXPECT_TRUE(e.type_correct) << c.object;
    EXPECT_LT(e.position_mm, 5.0) << c.object;
    EXPECT_LT(e.rotation_deg, 3.0) << c.object;
    EXPECT_LT(e.max_dimension_mm, 5.0) << c.object;
  }
}

TEST(Perception, FindsOnlyTheWallsThatExist) {
  PerceptionResult r;
  run({"pudding_box", "z-", "back", {0.0, 0.0}, 0.3}, DepthNoise{}, &r);
  std::vector<std::string> names;
  for (const auto& p : r.planes) names.push_back(p.plane.name);
  EXPECT_EQ(names, (std::vector<std::string>{"floor", "back"}));
}

// An object a few mm from the edge of a floor-only shelf: its inner face, its top and the
// floor strip beside it once passed as a tilted, thick wall (normal 10-17 degrees off
// horizontal, spread 7 mm), which cut the object short by up to 30 mm (bench-perception seed 11:
// position errors 14.6, 19.2 and 30.3 mm). Walls must be upright and flat.
TEST(Perception, NoFalseWallAtTheEdgeOfAFloorOnlyShelf) {
  struct EdgeCase {
    const char* object;
    const char* stable_pose;
    FloorRegion region;
    double scale;
  };
  int false_walls_without_check = 0;
  for (const EdgeCase& c : {EdgeCase{"mustard_bottle", "y-", FloorRegion::kNearLeft, 1.1},
                            EdgeCase{"foam_brick", "y-", FloorRegion::kCornerLeft, 0.75},
                            EdgeCase{"master_chef_can", "side", FloorRegion::kNearRight, 1.0}}) {
    Shelf shelf;
    shelf.type = "floor";
    shelf.walls = walls_of_type("floor");
    const Primitive p =
        scaled(find_catalogue_entry(c.object)->primitive, Eigen::Vector3d::Constant(c.scale));
    Placement pl;
    pl.stable_pose = c.stable_pose;
    Eigen::Vector3d lo, hi;
    world_bounds(p, placement_pose(p, pl), &lo, &hi);
    pl.position = floor_position(shelf, c.region, 0.5 * (hi - lo).head<2>(), 0.004);
    const Pose pose = placement_pose(p, pl);
    const Observation obs = observe_scene(shelf, p, pose, DepthNoise{}, 11);
    const PerceptionResult r = perceive(obs.cloud);
    ASSERT_EQ(r.status, PerceptionStatus::kOk) << c.object << ": " << r.message;
    ASSERT_EQ(r.planes.size(), 1u) << c.object << ": found " << r.planes.back().plane.name;
    const PerceptionErrors e = evaluate_perception(p, pose, r, obs.cloud);
    EXPECT_TRUE(e.type_correct) << c.object;
    EXPECT_LT(e.position_mm, 3.0) << c.object;
    EXPECT_LT(e.max_dimension_mm, 6.0) << c.object;
    // The same scene without the upright-and-flat test: the case is a real one.
    PerceptionOptions loose;
    loose.environment.max_wall_tilt_deg = 90;
    loose.environment.max_wall_spread = 1;
    false_walls_without_check += perceive(obs.cloud, loose).planes.size() > 1;
  }
  EXPECT_GT(false_walls_without_check, 0);
}

TEST(Perception, EmptySceneIsAStatusNotACrash) {
  LabelledCloud empty;
  const PerceptionResult r = perceive(empty);
  EXPECT_EQ(r.status, PerceptionStatus::kNoEnvironment);
  EXPECT_FALSE(r.message.empty());
}

// Points on one vertical line have no upright box (their projection across gravity is a
// point): a status, not a crash or a zero-size box.
TEST(Perception, SceneWithoutHorizontalExtentIsAStatus) {
  LabelledCloud line;
  for (int i = 0; i < 200; ++i) {
    line.points.emplace_back(0.1, 0.2, 0.001 * i);
    line.truth.push_back(SegmentLabel::kNone);
    line.camera_index.push_back(0);
  }
  line.camera_centers.push_back(Eigen::Vector3d(-1, 0, 0.3));
  const PerceptionResult r = perceive(line);
  EXPECT_EQ(r.status, PerceptionStatus::kNoEnvironment);
  EXPECT_NE(r.message.find("no area across gravity"), std::string::npos) << r.message;
}

TEST(PerceptionBench, SmallRunMeetsTheAccuracyTargets) {
  PerceptionBenchOptions o;
  o.count = 10;  // one of each catalogue object
  o.seed = 3;
  const PerceptionBenchReport rep = run_perception_bench(o);
  EXPECT_EQ(rep.failures, 0);
  EXPECT_GE(rep.type_accuracy, 0.9);
  EXPECT_LT(rep.position_mm.median, 5.0);
  EXPECT_LT(rep.rotation_deg.median, 3.0);
}

}  // namespace
}  // namespace shelfplan
