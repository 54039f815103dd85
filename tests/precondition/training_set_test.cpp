// Training examples from dataset files (through the dataset reader) and the scale split.
#include "optim/precondition/training_set.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "optim/precondition/dataset.h"

namespace shelfplan::precondition {
namespace {

namespace fs = std::filesystem;

// Scene 0: perceived fine (object, floor, back, robot and unlabelled points); scene 1:
// perception failed. Executions: two HFVC on scene 0, one pick-place on 0, one HFVC on 1.
Dataset two_scenes() {
  Dataset d;
  d.info.scenes_total = 2;
  d.info.scene_end = 2;
  for (int i = 0; i < 2; ++i) {
    SceneRecord s;
    s.scene_index = i;
    s.object = "gelatin_box";
    s.object_scale = Eigen::Vector3d(0.61, 1.0, 1.0);
    s.near_wall = i == 0;
    s.perception_status = i ? "fit_failed" : "ok";
    s.perceived_pose = make_pose(Eigen::Vector3d(0.1, 0, 0.03));
    const SegmentLabel labels[] = {SegmentLabel::kObject, SegmentLabel::kFloor, SegmentLabel::kBack,
                                   SegmentLabel::kRobot, SegmentLabel::kNone};
    for (int k = 0; k < 500; ++k) {
      s.points.emplace_back(0.001f * k, 0, 0);
      s.segment.push_back(static_cast<uint8_t>(labels[k % 5]));
      s.truth_segment.push_back(s.segment.back());
      s.camera.push_back(0);
    }
    s.cameras = {{"front", Pose::Identity(), 4, 4, 1, 1, 2, 2}};
    d.scenes.push_back(s);
  }
  const auto exec = [](uint32_t scene, const char* skill, bool label) {
    ExecutionRecord e;
    e.scene = scene;
    e.skill = skill;
    e.type = std::string(skill) == "hfvc" ? "front_push" : "pick_place";
    e.contact_point = Eigen::Vector3d(-0.014, 0, 0);
    e.contact_normal = Eigen::Vector3d(-1, 0, 0);
    e.subgoal = make_pose(Eigen::Vector3d(0.15, 0, 0.03));
    e.reached_pose = make_pose(Eigen::Vector3d(0.14, 0, 0.03));
    e.label = label;
    e.status = "completed";
    return e;
  };
  d.executions = {exec(0, "hfvc", true), exec(0, "hfvc", false), exec(0, "pick_place", true),
                  exec(1, "hfvc", true), exec(0, "hfvc", true)};
  // A success that did not get half way (3 cm left of 4 cm): a failure by DESIGN.md's rule.
  d.executions[4].add_start_to_subgoal = 0.04;
  d.executions[4].add_to_subgoal = 0.03;
  // A faulted run: its outcome is named by the first fault, whatever its status says.
  d.executions[1].status = "fault";
  d.executions[1].faults = {"robot_shelf_collision", "joint_limit"};
  return d;
}

TEST(TrainingSet, LoadsHfvcExamplesOfPerceivedScenesThroughTheReader) {
  const fs::path dir = fs::temp_directory_path() / ("shelfplan_ts_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_TRUE(write_dataset((dir / "shard-00000-of-00001.h5").string(), two_scenes()).ok);
  TrainingSet set;
  const LoadSummary s = load_training_dir(dir.string(), &set);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.files, 1u);
  EXPECT_EQ(s.scenes, 2u);
  EXPECT_EQ(s.skipped_scenes, 1u);  // perception failed: the planner could not score it either
  EXPECT_EQ(s.executions, 5u);
  ASSERT_EQ(set.examples.size(), 3u);  // pick-place and the failed scene's execution left out
  ASSERT_EQ(set.scenes.size(), 1u);
  const TrainingScene& scene = set.scenes[0];
  EXPECT_EQ(scene.state.object_points.size(), 100u);
  EXPECT_EQ(scene.state.environment_points.size(), 200u);  // floor + back, no robot, no none
  for (SegmentLabel l : scene.state.environment_segments)
    EXPECT_TRUE(l == SegmentLabel::kFloor || l == SegmentLabel::kBack);
  EXPECT_TRUE(scene.near_wall);
  EXPECT_TRUE(set.examples[0].label);
  EXPECT_FALSE(set.examples[1].label);
  EXPECT_FALSE(set.examples[2].label);  // relabelled by the half-way rule
  EXPECT_EQ(set.examples[0].type, "front_push");
  EXPECT_EQ(set.examples[0].outcome, "completed");
  EXPECT_EQ(set.examples[1].outcome, "fault: robot_shelf_collision");
  EXPECT_EQ(set.examples[2].outcome, "completed");
  EXPECT_NEAR(set.examples[0].reached.translation().x(), 0.14, 1e-12);
  fs::remove_all(dir);
}

// LoadOptions::keep sees each HFVC execution with its shard's info; what it refuses is counted,
// not loaded (pick-and-place and unperceived scenes are left out before it is asked).
TEST(TrainingSet, TheKeepPredicateDropsAndCountsExamples) {
  Dataset d = two_scenes();
  d.info.generator = "{\"behaviour\":7}";
  d.executions[2].type = "front_topple";  // the pick-and-place record: never asked
  d.executions[0].type = "front_topple";
  LoadOptions o;
  int asked = 0;
  o.keep = [&asked](const DatasetInfo& info, const ExecutionRecord& ex) {
    ++asked;
    EXPECT_EQ(info.generator, "{\"behaviour\":7}");
    return ex.type != "front_topple";
  };
  TrainingSet set;
  LoadSummary s;
  append_dataset(d, "mem", o, &set, &s);
  EXPECT_EQ(asked, 3);
  EXPECT_EQ(s.dropped, 1u);
  ASSERT_EQ(set.examples.size(), 2u);
  for (const TrainingExample& e : set.examples) EXPECT_EQ(e.type, "front_push");
}

TEST(TrainingSet, MissingOrEmptyDirectoryIsAnError) {
  TrainingSet set;
  EXPECT_FALSE(load_training_dir("/nonexistent/shelfplan", &set).ok);
  const fs::path dir =
      fs::temp_directory_path() / ("shelfplan_ts_empty_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const LoadSummary s = load_training_dir(dir.string(), &set);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find(dir.string()), std::string::npos);
  fs::remove_all(dir);
}

TEST(TrainingSet, ScaleSplitHoldsOutTheExtremeScales) {
  TrainingSet all;
  for (int s = 0; s < 20; ++s) {
    TrainingScene scene;
    scene.scale = Eigen::Vector3d(0.95, 0.6 + 0.7 * s / 19.0, 1.0);  // s = 0 and 19 are extreme
    all.scenes.push_back(scene);
    for (int k = 0; k < 5; ++k)
      all.examples.push_back({static_cast<uint32_t>(s), {}, k % 2 == 0, {}, "", ""});
  }
  TrainingSet train, held;
  split_by_scale(all, 0.1, &train, &held);
  EXPECT_EQ(held.examples.size(), 10u);  // 10 % of 100
  EXPECT_EQ(train.examples.size(), 90u);
  ASSERT_EQ(held.scenes.size(), 2u);
  for (const TrainingScene& s : held.scenes)
    EXPECT_TRUE(std::abs(s.scale.y() - 0.6) < 1e-9 || std::abs(s.scale.y() - 1.3) < 1e-9);
  for (const TrainingExample& e : held.examples) EXPECT_LT(e.scene, held.scenes.size());
}

// The cap keeps k examples of every scene that has more, all of those that have fewer, in the
// set's order, and the same seed picks the same ones.
TEST(TrainingSet, CapPerSceneKeepsKOfEachSceneInOrder) {
  TrainingSet all;
  all.scenes.resize(3);
  const int per_scene[] = {6, 2, 4};
  for (uint32_t s = 0; s < 3; ++s)
    for (int k = 0; k < per_scene[s]; ++k) {
      TrainingExample e;
      e.scene = s;
      e.type = std::to_string(s) + "-" + std::to_string(k);
      all.examples.push_back(e);
    }
  TrainingSet a = all, b = all, c = all;
  cap_examples_per_scene(&a, 3, 7);
  cap_examples_per_scene(&b, 3, 7);
  cap_examples_per_scene(&c, 0, 7);
  ASSERT_EQ(a.examples.size(), 3u + 2u + 3u);
  EXPECT_EQ(c.examples.size(), all.examples.size());
  int count[3] = {0, 0, 0};
  for (size_t i = 0; i < a.examples.size(); ++i) {
    ++count[a.examples[i].scene];
    EXPECT_EQ(a.examples[i].type, b.examples[i].type);
    if (i > 0) {  // order kept: scenes ascending, and within a scene the original order
      const auto& p = a.examples[i - 1];
      const auto& q = a.examples[i];
      EXPECT_TRUE(p.scene < q.scene || (p.scene == q.scene && p.type < q.type));
    }
  }
  EXPECT_EQ(count[0], 3);
  EXPECT_EQ(count[1], 2);
  EXPECT_EQ(count[2], 3);
}

}  // namespace
}  // namespace shelfplan::precondition
