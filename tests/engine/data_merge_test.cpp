// merge-data's checks on synthetic shards, the shard partition and the scene sampler.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/data/gen_data.h"
#include "engine/data/merge.h"
#include "engine/data/scene_sampler.h"

namespace shelfplan {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("shelfplan_merge_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A shard as gen-data would write it, with one scene and one execution per scene.
void write_shard(const fs::path& dir, uint64_t seed, uint64_t scenes, uint32_t index,
                 uint32_t count, const std::string& name = "") {
  const ShardRange r = shard_range(scenes, index, count);
  Dataset d;
  d.info = {seed, scenes, index, count, r.begin, r.end, 1, "{\"run\":1}"};
  for (uint64_t g = r.begin; g < r.end; ++g) {
    SceneRecord s;
    s.scene_index = g;
    s.object = "gelatin_box";
    s.points = {Eigen::Vector3f(0, 0, 0)};
    s.segment = s.truth_segment = {1};
    s.camera = {0};
    s.cameras.resize(1);
    d.scenes.push_back(s);
    ExecutionRecord e;
    e.scene = static_cast<uint32_t>(d.scenes.size() - 1);
    e.skill = "hfvc";
    e.type = "front_push";
    e.status = "completed";
    e.label = g % 2 == 0;
    d.executions.push_back(e);
  }
  const fs::path path = dir / (name.empty() ? shard_file_name(index, count) : name);
  ASSERT_TRUE(write_dataset(path.string(), d).ok);
}

bool mentions(const MergeReport& r, const std::string& what) {
  for (const std::string& p : r.problems)
    if (p.find(what) != std::string::npos) return true;
  return false;
}

TEST(MergeData, CompleteRunPassesAndIsIndexed) {
  const fs::path dir = temp_dir("ok");
  for (uint32_t i = 0; i < 3; ++i) write_shard(dir, 5, 7, i, 3);
  const MergeReport r = check_shards(dir.string());
  for (const auto& p : r.problems) ADD_FAILURE() << p;
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.shards.size(), 3u);
  EXPECT_EQ(r.scenes, 7u);
  EXPECT_EQ(r.executions, 7u);
  EXPECT_EQ(r.satisfied, 4u);  // scenes 0, 2, 4, 6
  const nlohmann::json j = merge_index_json(r);
  EXPECT_EQ(j["shards"].size(), 3u);
  EXPECT_EQ(j["shards"][1]["scene_begin"], 2);
  fs::remove_all(dir);
}

TEST(MergeData, MissingShardIsNamed) {
  const fs::path dir = temp_dir("missing");
  write_shard(dir, 5, 8, 0, 4);
  write_shard(dir, 5, 8, 2, 4);
  write_shard(dir, 5, 8, 3, 4);
  const MergeReport r = check_shards(dir.string());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r, "missing: 1 of 4 shards (1)"));
  fs::remove_all(dir);
}

TEST(MergeData, CorruptAndTruncatedShardsAreRefused) {
  const fs::path dir = temp_dir("corrupt");
  for (uint32_t i = 0; i < 2; ++i) write_shard(dir, 5, 4, i, 2);
  const fs::path victim = dir / shard_file_name(1, 2);
  const auto size = fs::file_size(victim);
  fs::resize_file(victim, size / 2);
  MergeReport r = check_shards(dir.string());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r, "corrupt: " + victim.string()));
  fs::remove_all(dir);
}

TEST(MergeData, DuplicatedRenamedAndForeignShardsAreRefused) {
  {
    const fs::path dir = temp_dir("dup");
    for (uint32_t i = 0; i < 2; ++i) write_shard(dir, 5, 4, i, 2);
    // Shard 0's content under shard 1's name: duplicated scenes, wrong name.
    fs::copy_file(dir / shard_file_name(0, 2), dir / shard_file_name(1, 2),
                  fs::copy_options::overwrite_existing);
    const MergeReport r = check_shards(dir.string());
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(mentions(r, "named as shard 1 of 2"));
    EXPECT_TRUE(mentions(r, "duplicated: scene 0"));
    fs::remove_all(dir);
  }
  {
    const fs::path dir = temp_dir("seed");
    write_shard(dir, 5, 4, 0, 2);
    write_shard(dir, 6, 4, 1, 2);  // another run's seed
    const MergeReport r = check_shards(dir.string());
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(mentions(r, "seed 6, other shards have 5"));
    fs::remove_all(dir);
  }
  {
    const fs::path dir = temp_dir("count");
    write_shard(dir, 5, 4, 0, 2);
    write_shard(dir, 5, 4, 1, 2);
    write_shard(dir, 5, 4, 1, 4);  // the same run split another way
    const MergeReport r = check_shards(dir.string());
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(mentions(r, "shard count 4, other shards have 2"));
    fs::remove_all(dir);
  }
  const fs::path empty = temp_dir("empty");
  EXPECT_FALSE(check_shards(empty.string()).ok);
  fs::remove_all(empty);
}

TEST(ShardRange, PartitionCoversEverySceneOnce) {
  for (uint64_t n : {1ull, 7ull, 10ull, 1000ull})
    for (uint32_t k = 1; k <= std::min<uint64_t>(n, 9); ++k) {
      uint64_t next = 0;
      for (uint32_t i = 0; i < k; ++i) {
        const ShardRange r = shard_range(n, i, k);
        EXPECT_EQ(r.begin, next);
        EXPECT_GE(r.end, r.begin + n / k);
        next = r.end;
      }
      EXPECT_EQ(next, n);
    }
  EXPECT_EQ(shard_file_name(3, 16), "shard-00003-of-00016.h5");
  EXPECT_NE(scene_seed(1, 0), scene_seed(1, 1));
  EXPECT_NE(scene_seed(1, 0), scene_seed(2, 0));
  EXPECT_EQ(scene_seed(1, 5), scene_seed(1, 5));
}

TEST(SceneSampler, ScenesAreValidAndFollowTheProbabilities) {
  SceneSamplerOptions o;
  std::mt19937_64 rng(3);
  int near = 0, aligned = 0, n = 400, wall_capable = 0;
  for (int i = 0; i < n; ++i) {
    const SampledScene s = sample_scene(o, rng);
    ASSERT_EQ(placement_violation(s.shelf, s.object.primitive, s.pose), "") << i;
    const Eigen::Vector3d scale = s.object.scale;
    EXPECT_GE(scale.minCoeff(), 0.6);
    EXPECT_LE(scale.maxCoeff(), 1.3);
    const double d = distance_to_nearest_wall(s.shelf, s.object.primitive, s.pose);
    EXPECT_EQ(s.near_wall, d <= o.near_wall_distance);
    if (s.region != "middle") {
      EXPECT_TRUE(s.near_wall) << s.region << " on " << s.shelf.type << " at " << d;
    }
    const bool has_wall = s.shelf.walls.back || s.shelf.walls.left || s.shelf.walls.right;
    wall_capable += has_wall;
    near += s.region != "middle";
    aligned += s.axis_aligned;
  }
  // 0.7 of the scenes whose shelf has a wall start near one; 0.7 are axis-aligned (±4 sigma).
  EXPECT_NEAR(static_cast<double>(near) / wall_capable, 0.7, 0.1);
  EXPECT_NEAR(static_cast<double>(aligned) / n, 0.7, 0.1);
  std::mt19937_64 a(9), b(9);
  EXPECT_TRUE(sample_scene(o, a).pose.isApprox(sample_scene(o, b).pose, 0));
}

}  // namespace
}  // namespace shelfplan
