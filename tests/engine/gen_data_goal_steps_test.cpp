// gen-data's goal steps (GenDataOptions::goal_steps): HFVC subgoals like the planner's
// goal-directed ones, executed and labelled like the grid's.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/data/gen_data.h"

namespace shelfplan {
namespace {

double yaw_between(const Pose& a, const Pose& b) {
  const Eigen::Matrix3d R = b.linear() * a.linear().transpose();
  return std::atan2(R(1, 0), R(0, 0));
}

// Scenes of seed 5 until one is perceived and has goal-step parameters to execute.
TEST(GenDataGoalSteps, OnlyStepsAreExecutedAndEachStaysInItsStablePoseWithinItsLimits) {
  GenDataOptions o;
  o.seed = 5;
  o.scenes = 8;
  o.per_scene = 3;
  o.goal_steps = 6;
  o.goal_steps_only = true;
  int executed = 0;
  for (uint64_t i = 0; i < o.scenes && executed == 0; ++i) {
    SceneRecord scene;
    std::vector<ExecutionRecord> runs;
    generate_scene(o, i, 0, &scene, &runs);
    for (const ExecutionRecord& e : runs) {
      SCOPED_TRACE("scene " + std::to_string(i) + " " + e.type + ": " + e.message);
      ++executed;
      EXPECT_EQ(e.skill, "hfvc");
      EXPECT_EQ(e.type.find("topple"), std::string::npos);
      const Pose& start = scene.perceived_pose;
      // Same stable pose: the object's up axis is where it was.
      const Eigen::Vector3d up_start = start.linear().transpose() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d up_goal = e.subgoal.linear().transpose() * Eigen::Vector3d::UnitZ();
      EXPECT_GT(up_start.dot(up_goal), std::cos(1.0 * M_PI / 180));
      EXPECT_LE(std::abs(yaw_between(start, e.subgoal)), 35.0 * M_PI / 180 + 1e-9);
      Eigen::Vector3d lo, hi;
      world_bounds(scene.perceived_primitive, start, &lo, &hi);
      const double extent = (hi - lo).head<2>().maxCoeff();
      // The shelf fit moves a subgoal off a wall by at most HfvcGenerationOptions::wall_snap.
      EXPECT_LE((e.subgoal.translation() - start.translation()).head<2>().norm(),
                1.5 * extent + 0.005 + 1e-9);
      EXPECT_NEAR(e.subgoal.translation().z(), start.translation().z(), 2e-3);
      // Not one of the grid's steps (along a shelf axis, turned by exactly 0 or 30 deg): a
      // random direction and turn are neither, but for a set of measure zero.
      const Eigen::Vector3d d = e.subgoal.translation() - start.translation();
      const double yaw_deg = std::abs(yaw_between(start, e.subgoal)) * 180 / M_PI;
      const bool grid_turn = std::abs(yaw_deg) < 0.1 || std::abs(yaw_deg - 30) < 0.1;
      const bool grid_move = std::abs(d.x()) < 1e-3 || std::abs(d.y()) < 1e-3;
      EXPECT_FALSE(grid_turn && grid_move) << "a grid subgoal was executed";
    }
  }
  EXPECT_GT(executed, 0) << "no scene of seed 5 had a goal step to execute";
}

}  // namespace
}  // namespace shelfplan
