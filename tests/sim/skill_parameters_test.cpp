// HFVC skill parameter files: a contact must lie on the object's surface with the surface's
// outward normal, and the object at the subgoal must be inside the shelf; otherwise InputError
// with file, line and field. Also SkillRunner's option checks (NaN noise, synthesis period 0).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "geometry/catalogue.h"
#include "geometry/input_error.h"
#include "shelfplan/source_dir.h"
#include "sim/skill_parameters.h"
#include "sim/skill_runner.h"
#include "sim/standard_scenes.h"

namespace shelfplan {
namespace {

// The demo task's gelatin box: yaw 90 deg, 1 mm from the left wall.
struct Demo {
  Primitive box = find_catalogue_entry("gelatin_box")->primitive;
  Shelf shelf = standard_world_spec().shelf;
  Pose start = Pose::Identity();
  Demo() {
    start.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    start.translation() << 0.05, 0.285, 0.0365;
  }
};

std::string write_params(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("shelfplan_params_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

InputError load_error(const std::string& text) {
  const Demo d;
  const std::string path = write_params(text);
  try {
    load_hfvc_parameters(path, d.start, d.box, d.shelf);
  } catch (const InputError& e) {
    std::filesystem::remove(path);
    return e;
  }
  std::filesystem::remove(path);
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", 0, 0, "", "");
}

TEST(SkillParameters, TheDemoParametersLoad) {
  const Demo d;
  const auto params =
      load_hfvc_parameters(std::string(SHELFPLAN_SOURCE_DIR) + "/problems/execute/demo_hfvc.yaml",
                           d.start, d.box, d.shelf);
  EXPECT_EQ(params.size(), 3u);
}

TEST(SkillParameters, AContactInsideTheObjectIsRefused) {
  const InputError e = load_error(
      "hfvc:\n  - contact: {point: [0.0, 0.0, 0.0], normal: [0, 1, 0]}\n"
      "    subgoal_offset: {position: [0.05, 0.0, 0.0]}\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.field(), "hfvc[0].contact");
  EXPECT_NE(e.message().find("mm from the object's surface"), std::string::npos) << e.what();
}

TEST(SkillParameters, AContactFarOutsideTheObjectIsRefused) {
  const InputError e = load_error(
      "hfvc:\n  - contact: {point: [0.0, 0.5, 0.0], normal: [0, 1, 0]}\n"
      "    subgoal_offset: {position: [0.05, 0.0, 0.0]}\n");
  EXPECT_NE(e.message().find("from the object's surface"), std::string::npos) << e.what();
}

TEST(SkillParameters, ANormalThatIsNotTheSurfacesIsRefused) {
  // On the +y face, but pointing into the object.
  const InputError e = load_error(
      "hfvc:\n  - contact: {point: [0.0, 0.0425, 0.0], normal: [0, -1, 0]}\n"
      "    subgoal_offset: {position: [0.05, 0.0, 0.0]}\n");
  EXPECT_NE(e.message().find("outward surface normal"), std::string::npos) << e.what();
}

TEST(SkillParameters, ASubgoalOutsideTheShelfIsRefused) {
  // The box stands 1 mm from the left wall; 5 cm further left is inside the wall.
  const InputError e = load_error(
      "hfvc:\n  - contact: {point: [0.0, 0.0425, 0.0], normal: [0, 1, 0]}\n"
      "    subgoal_offset: {position: [0.0, 0.05, 0.0]}\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "hfvc[0].subgoal_offset");
  EXPECT_NE(e.message().find("outside the shelf's free space"), std::string::npos) << e.what();
  // Below the floor.
  const InputError below = load_error(
      "hfvc:\n  - contact: {point: [0.0, 0.0425, 0.0], normal: [0, 1, 0]}\n"
      "    subgoal: {position: [0.0, 0.0, -0.1]}\n");
  EXPECT_EQ(below.field(), "hfvc[0].subgoal");
}

TEST(SkillRunnerOptions, NanNegativeOrHugeNoisePeriodZeroAndBadLockAreInputErrors) {
  for (double bad : {std::nan(""), -0.01, std::numeric_limits<double>::infinity(), 1e308}) {
    SkillOptions o;
    o.pose_noise_position = bad;
    EXPECT_THROW(SkillRunner::check_options(o), InputError) << bad;
    o = SkillOptions{};
    o.pose_noise_rotation = bad;
    EXPECT_THROW(SkillRunner::check_options(o), InputError) << bad;
  }
  SkillOptions o;
  o.synthesis_period = 0;
  EXPECT_THROW(SkillRunner::check_options(o), InputError);
  for (double bad : {std::nan(""), -1.0, std::numeric_limits<double>::infinity()}) {
    o = SkillOptions{};
    o.closed_finger_lock_force = bad;
    EXPECT_THROW(SkillRunner::check_options(o), InputError) << bad;
  }
  EXPECT_NO_THROW(SkillRunner::check_options(SkillOptions{}));
}

}  // namespace
}  // namespace shelfplan
