#include "engine/planner/task_suite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "engine/data/scene_sampler.h"
#include "engine/task_problem.h"
#include "geometry/scene.h"

namespace shelfplan {
namespace {

TEST(TaskSuite, TasksLoadAreTaggedAndSeeded) {
  const std::vector<SuiteTask> a = generate_suite(3, 60), b = generate_suite(3, 60);
  ASSERT_EQ(a.size(), 60u);
  std::map<std::string, int> tags;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].yaml, b[i].yaml);  // same seed, same suite
    const TaskProblem t = parse_task_problem(a[i].yaml, a[i].file_name);
    EXPECT_EQ(t.tags, a[i].tags);
    EXPECT_TRUE(placement_violation(t.shelf, t.object.primitive, t.start).empty());
    EXPECT_TRUE(placement_violation(t.shelf, t.object.primitive, t.goal).empty());
    for (const std::string& tag : t.tags) ++tags[tag];
  }
  // Near a wall with p = 0.7 each: wall->wall ~49 %, middle->middle ~9 %.
  EXPECT_GT(tags["wall->wall"], tags["middle->middle"]);
  EXPECT_GT(tags["same-stable-pose"], 10);
  EXPECT_GT(tags["different-stable-pose"], 10);
  EXPECT_NE(generate_suite(4, 1)[0].yaml, a[0].yaml);
}

TEST(TaskProblem, DescriptionAndTagsAreOptional) {
  const std::string base = generate_suite(1, 1)[0].yaml;
  const TaskProblem t = parse_task_problem(base, "t.yaml");
  EXPECT_FALSE(t.description.empty());
  EXPECT_EQ(t.tags.size(), 2u);
  EXPECT_THROW(parse_task_problem(base + "tags2: [x]\n", "t.yaml"), std::exception);
}

}  // namespace
}  // namespace shelfplan

namespace shelfplan {
namespace {

TEST(TaskSuite, ANearWallStartTouchesTheWall) {
  // Within 1 mm (+ the task file's rounding), below the HFVC contact tolerance of 2 mm: the
  // wall is a contact of the synthesis, as in gen-data's scenes.
  int near = 0;
  for (const SuiteTask& s : generate_suite(5, 40)) {
    if (std::find(s.tags.begin(), s.tags.end(), "wall->wall") == s.tags.end() &&
        std::find(s.tags.begin(), s.tags.end(), "wall->middle") == s.tags.end())
      continue;
    ++near;
    const TaskProblem t = parse_task_problem(s.yaml, s.file_name);
    const double d = distance_to_nearest_wall(t.shelf, t.object.primitive, t.start);
    EXPECT_GE(d, -1e-4) << s.file_name;
    EXPECT_LE(d, 0.0015) << s.file_name;
  }
  EXPECT_GT(near, 10);
}

}  // namespace
}  // namespace shelfplan
