#include "engine/task_problem.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "geometry/input_error.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

const char* kValid = R"(name: t
shelf:
  type: full
  inner_size: [0.40, 0.60, 0.35]
  wall_thickness: 0.02
  friction: 0.6
object:
  catalogue: gelatin_box
  friction: 0.6
start:
  position: [0.05, 0.285]
  yaw_deg: 90
  stable_pose: z-
goal:
  position: [0.0, 0.0]
  stable_pose: x-
)";

TEST(TaskProblem, ValidFileGivesRestingPoses) {
  const TaskProblem t = parse_task_problem(kValid, "valid.yaml");
  EXPECT_EQ(t.object.name, "gelatin_box");
  EXPECT_NEAR(t.object.mass, 0.097, 1e-12);  // catalogue default
  // Resting on the floor: the lowest point of the object is at z = 0 in both placements.
  for (const Pose& pose : {t.start, t.goal}) {
    Eigen::Vector3d lo, hi;
    world_bounds(t.object.primitive, pose, &lo, &hi);
    EXPECT_NEAR(lo.z(), 0.0, 1e-12);
  }
  // The goal lies on the x- face: object -x points down, so the centre is 14 mm up.
  EXPECT_NEAR(t.goal.translation().z(), 0.014, 1e-12);
  EXPECT_TRUE((t.goal.linear() * Eigen::Vector3d(-1, 0, 0)).isApprox(Eigen::Vector3d(0, 0, -1)));
  // Yaw 90 turns the thin x side towards the left wall: 1 mm gap.
  Eigen::Vector3d lo, hi;
  world_bounds(t.object.primitive, t.start, &lo, &hi);
  EXPECT_NEAR(0.30 - hi.y(), 0.001, 1e-9);
  EXPECT_EQ(t.planner.max_depth, 3);
}

TEST(TaskProblem, DemoFileLoads) {
  const TaskProblem t = load_task_problem(SHELFPLAN_SOURCE_DIR "/problems/tasks/demo.yaml");
  EXPECT_GT(pose_distance(t.start, t.goal), 0.1);
}

// Replaces the first occurrence of `from` in the valid file.
std::string mutate(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(TaskProblem, ShelfFrictionIsTheObjectShelfFriction) {
  // Given once, on the shelf or on the object, it is the one object-shelf coefficient.
  std::string only_shelf = mutate("gelatin_box\n  friction: 0.6\n", "gelatin_box\n");
  only_shelf.replace(only_shelf.find("friction: 0.6"), 13, "friction: 0.2");
  const TaskProblem a = parse_task_problem(only_shelf, "a.yaml");
  EXPECT_DOUBLE_EQ(a.object.friction, 0.2);
  EXPECT_DOUBLE_EQ(a.shelf.friction, 0.2);
  const TaskProblem b = parse_task_problem(mutate("  friction: 0.6\nobject", "object"), "b.yaml");
  EXPECT_DOUBLE_EQ(b.shelf.friction, 0.6);
  EXPECT_DOUBLE_EQ(b.object.friction, 0.6);
}

struct BadCase {
  const char* label;
  std::string text;
  const char* field;       // expected field in the message
  const char* message_re;  // expected wording
  int line;                // expected 1-based line (0 = do not check)
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

class MalformedTaskFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(MalformedTaskFile, IsRejectedWithFileLineAndField) {
  const BadCase& c = GetParam();
  try {
    parse_task_problem(c.text, "bad.yaml");
    FAIL() << c.label << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_TRUE(std::regex_search(e.message(), std::regex(c.message_re))) << e.what();
    if (c.line) {
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex("^bad\\.yaml:[0-9]+:[0-9]+: ")))
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, MalformedTaskFile,
    ::testing::Values(
        BadCase{"unknown_top_key", std::string(kValid) + "colour: red\n", "colour", "unknown key",
                17},
        BadCase{"unknown_nested_key", mutate("  friction: 0.6", "  frction: 0.6"), "shelf.frction",
                "unknown key", 6},
        BadCase{"missing_goal", mutate("goal:\n  position: [0.0, 0.0]\n  stable_pose: x-\n", ""),
                "goal", "missing required field", 0},
        BadCase{"missing_position", mutate("  position: [0.0, 0.0]\n", ""), "goal.position",
                "missing required field", 0},
        BadCase{"wrong_type_number", mutate("friction: 0.6", "friction: slippery"),
                "shelf.friction", "must be a number", 6},
        BadCase{
            "wrong_type_map",
            mutate("object:\n  catalogue: gelatin_box\n  friction: 0.6\n", "object: gelatin_box\n"),
            "object", "must be a mapping", 7},
        BadCase{"negative_size", mutate("[0.40, 0.60, 0.35]", "[0.40, -0.60, 0.35]"),
                "shelf.inner_size[1]", "out of range", 4},
        BadCase{"negative_friction",
                mutate("gelatin_box\n  friction: 0.6", "gelatin_box\n  friction: -0.1"),
                "object.friction", "out of range", 9},
        BadCase{"friction_disagrees",
                mutate("gelatin_box\n  friction: 0.6", "gelatin_box\n  friction: 0.4"),
                "object.friction", "one coefficient", 9},
        BadCase{"wrong_vector_length", mutate("[0.05, 0.285]", "[0.05, 0.285, 0.0]"),
                "start.position", "must have 2 numbers", 11},
        BadCase{"unknown_catalogue", mutate("gelatin_box", "gelatine_box"), "object.catalogue",
                "is not one of", 8},
        BadCase{"unknown_stable_pose", mutate("stable_pose: x-", "stable_pose: w+"),
                "goal.stable_pose", "is not one of", 16},
        BadCase{"unknown_shelf_type", mutate("type: full", "type: bookcase"), "shelf.type",
                "is not one of", 3},
        BadCase{"start_inside_wall", mutate("[0.05, 0.285]", "[0.05, 0.295]"), "start.position",
                "inside a wall", 11},
        BadCase{"object_larger_than_shelf",
                mutate("  catalogue: gelatin_box\n",
                       "  primitive: {type: cuboid, size: [0.2, 0.2, 0.5]}\n"),
                "start.position", "free space", 0},
        BadCase{"goal_off_the_floor", mutate("[0.0, 0.0]", "[0.5, 0.0]"), "goal.position",
                "off the floor", 15},
        BadCase{"cylinder_uneven_scale",
                mutate("  catalogue: gelatin_box\n",
                       "  catalogue: tomato_soup_can\n  scale: [1.0, 1.2, 1.0]\n"),
                "object.scale", "must be equal", 9},
        BadCase{
            "both_catalogue_and_primitive",
            mutate(
                "  catalogue: gelatin_box\n",
                "  catalogue: gelatin_box\n  primitive: {type: cuboid, size: [0.1, 0.1, 0.1]}\n"),
            "object", "exactly one of", 8},
        BadCase{"not_finite", mutate("friction: 0.6", "friction: .nan"), "shelf.friction", "finite",
                6},
        BadCase{"integer_expected", std::string(kValid) + "planner:\n  max_depth: 2.5\n",
                "planner.max_depth", "integer", 18},
        BadCase{"unknown_solver", std::string(kValid) + "solver: gurobi\n", "solver",
                "is not one of", 17},
        BadCase{"syntax_error", mutate("position: [0.05, 0.285]", "position: [0.05, 0.285"), "",
                "YAML syntax", 0}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.label); });

TEST(TaskProblem, MissingFileIsInputError) {
  EXPECT_THROW(load_task_problem("/nonexistent/x.yaml"), InputError);
}

TEST(TaskProblem, EmptyFileIsInputError) {
  EXPECT_THROW(parse_task_problem("", "empty.yaml"), InputError);
}

}  // namespace
}  // namespace shelfplan

namespace shelfplan {
namespace {
// Every shipped task file must load: they are the users' examples.
TEST(TaskProblem, EveryShippedTaskLoads) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(SHELFPLAN_SOURCE_DIR "/problems/tasks")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_task_problem(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 4);
}
}  // namespace
}  // namespace shelfplan
