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

TEST(Perception, EmptySceneIsAStatusNotACrash) {
  LabelledCloud empty;
  const PerceptionResult r = perceive(empty);
  EXPECT_EQ(r.status, PerceptionStatus::kNoEnvironment);
  EXPECT_FALSE(r.message.empty());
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
