// gen-data's repeats (GenDataOptions::repeats): the same parameter run again from jittered
// starts, to measure how repeatable a label is.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/data/gen_data.h"

namespace shelfplan {
namespace {

void expect_same_first_run(const ExecutionRecord& a, const ExecutionRecord& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.parameter_index, b.parameter_index);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_TRUE(a.reached_pose.isApprox(b.reached_pose, 0)) << "reached poses differ";
}

// Repeats draw from a stream of their own, so the first runs are those of a run without them;
// with no jitter a repeat is the first run again in a freshly built world, so its label is
// the first label (the labels are a function of the state, not of the world's history).
TEST(GenDataRepeats, FirstRunsAreUnchangedAndUnjitteredRepeatsReproduceThem) {
  GenDataOptions plain;
  plain.seed = 5;
  plain.per_scene = 2;
  plain.pick_place_fraction = 0;
  GenDataOptions repeated = plain;
  repeated.repeats = 2;
  repeated.repeat_jitter_position = 0;
  repeated.repeat_jitter_rotation_deg = 0;
  int compared = 0;
  for (uint64_t i = 0; i < 3 && compared < 4; ++i) {
    SceneRecord s0, s1;
    std::vector<ExecutionRecord> r0, r1;
    generate_scene(plain, i, 0, &s0, &r0);
    generate_scene(repeated, i, 0, &s1, &r1);
    ASSERT_EQ(r0.size(), r1.size());
    for (size_t k = 0; k < r0.size(); ++k) {
      SCOPED_TRACE("scene " + std::to_string(i) + " " + r0[k].type + ": " + r0[k].message);
      expect_same_first_run(r0[k], r1[k]);
      EXPECT_TRUE(r0[k].repeat_labels.empty());
      ASSERT_EQ(r1[k].repeat_labels.size(), 2u);
      for (uint8_t l : r1[k].repeat_labels) EXPECT_EQ(l != 0, r1[k].label);
      ++compared;
    }
  }
  EXPECT_GE(compared, 4);
  EXPECT_GT(generator_json(repeated).size(), generator_json(plain).size());
  EXPECT_EQ(generator_json(plain).find("repeats"), std::string::npos)
      << "a run without repeats must keep the identity it always had";
}

// An object 0.5-1.5 mm from the back wall: every jittered start stays out of the wall, the
// offsets along the wall and the turns have the configured spread, and the offsets across it
// lean away from the wall (the draws into it are refused).
TEST(GenDataRepeats, JitteredStartsStayOutOfTheWallWithTheConfiguredSpread) {
  SceneSamplerOptions so;
  so.near_wall_probability = 1;
  so.axis_aligned_probability = 1;
  so.shelf_types = {"back"};
  so.objects = {"sugar_box"};
  std::mt19937_64 rng(3);
  const SampledScene scene = sample_scene(so, rng);
  ASSERT_EQ(scene.region, "near_back");
  GenDataOptions o;
  o.repeat_jitter_position = 0.001;
  o.repeat_jitter_rotation_deg = 1.0;
  double sum_y = 0, sum_y2 = 0, sum_x = 0, sum_yaw2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const Pose p = jittered_start(scene, o, rng);
    ASSERT_EQ(placement_violation(scene.shelf, scene.object.primitive, p), "");
    const Eigen::Vector3d d = p.translation() - scene.pose.translation();
    EXPECT_EQ(d.z(), 0);
    const Eigen::Matrix3d R = p.linear() * scene.pose.linear().transpose();
    sum_yaw2 += std::pow(std::atan2(R(1, 0), R(0, 0)), 2);
    sum_x += d.x();
    sum_y += d.y();
    sum_y2 += d.y() * d.y();
  }
  EXPECT_NEAR(sum_y / n, 0, 1e-4);
  EXPECT_NEAR(std::sqrt(sum_y2 / n), 0.001, 1e-4);
  // Turns that swing a corner into the wall are refused too, so the spread is below sigma.
  EXPECT_GT(std::sqrt(sum_yaw2 / n), 0.5 * M_PI / 180);
  EXPECT_LT(std::sqrt(sum_yaw2 / n), 1.1 * M_PI / 180);
  EXPECT_LT(sum_x / n, -2e-4) << "offsets into the back wall (+x) should have been refused";
}

}  // namespace
}  // namespace shelfplan
