// The task's shelf friction is the object-shelf friction Bullet uses.
#include "engine/task_world.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/task_problem.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

// Deceleration of the object sliding on the floor from 0.4 m/s, in units of g.
double sliding_friction(const std::string& shelf_friction) {
  const TaskProblem task = parse_task_problem(
      "shelf: {type: full, friction: " + shelf_friction +
          "}\n"
          "object: {primitive: {type: cuboid, size: [0.06, 0.10, 0.08]}, mass: 0.3}\n"
          "start: {position: [-0.12, 0.0]}\ngoal: {position: [0.0, 0.0]}\n",
      "friction.yaml");
  World world(task_world_spec(task));
  WorldState s = world.save();
  s.object_linear_velocity << 0.4, 0, 0;
  world.restore(s);
  for (int k = 0; k < 10; ++k) world.step();  // contacts settle
  const double v0 = world.object_linear_velocity().x(), t0 = world.time();
  for (int k = 0; k < 30; ++k) world.step();
  const double v1 = world.object_linear_velocity().x();
  EXPECT_GT(v1, 0.05) << "still sliding";
  return (v0 - v1) / (world.time() - t0) / 9.81;
}

TEST(TaskWorld, TheTasksShelfFrictionIsTheObjectShelfFrictionInBullet) {
  EXPECT_NEAR(sliding_friction("0.2"), 0.2, 0.02);
  EXPECT_NEAR(sliding_friction("0.6"), 0.6, 0.04);
}

}  // namespace
}  // namespace shelfplan
