// The HDF5 dataset: every field survives a write and a read, equal data gives equal bytes, a
// failed write leaves nothing, and damaged files are refused with a message naming them.
#include "optim/precondition/dataset.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace shelfplan {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("shelfplan_dataset_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

Pose random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  return make_pose(Eigen::Vector3d(u(rng), u(rng), u(rng)), q.toRotationMatrix());
}
Eigen::Vector3d random_vec(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {u(rng), u(rng), u(rng)};
}

// Two scenes (the second without points or planes) and three executions, every field distinct.
Dataset sample_dataset() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  Dataset d;
  d.info = {.seed = 7,
            .scenes_total = 10,
            .shard_index = 2,
            .shard_count = 5,
            .scene_begin = 4,
            .scene_end = 6,
            .per_scene = 3,
            .generator = R"({"noise":0.001,"shelf_types":["full","back"]})"};
  for (int i = 0; i < 2; ++i) {
    SceneRecord s;
    s.scene_index = 4 + i;
    s.seed = 0x9e3779b97f4a7c15ull + i;
    s.shelf_type = i ? "back" : "full";
    s.shelf_inner_size = random_vec(rng);
    s.shelf_wall_thickness = u(rng);
    s.shelf_friction = u(rng);
    s.object = i ? "tomato_soup_can" : "gelatin_box";
    s.object_scale = random_vec(rng);
    s.object_mass = u(rng);
    s.region = i ? "middle" : "near_back";
    s.near_wall = i == 0;
    s.axis_aligned = i == 1;
    s.stable_pose = i ? "side" : "z-";
    s.true_primitive = i ? Primitive::cylinder(0.033, 0.1) : Primitive::cuboid(0.03, 0.08, 0.07);
    s.true_pose = random_pose(rng);
    s.perception_status = i ? "fit_failed" : "ok";
    s.perceived_primitive = i ? Primitive::cuboid(0.066, 0.066, 0.1) : Primitive::cuboid(1, 2, 3);
    s.perceived_pose = random_pose(rng);
    s.hfvc_parameters = 100 + i;
    s.pick_place_parameters = 30 + i;
    if (i == 0) {
      s.planes = {{"floor", Eigen::Vector3d::UnitZ(), 0.0},
                  {"back", -Eigen::Vector3d::UnitX(), -0.2}};
      s.cameras = {{"front", random_pose(rng), 320, 240, 260, 261, 159.5, 119.5},
                   {"left", random_pose(rng), 160, 120, 130, 131, 79.5, 59.5}};
      for (int k = 0; k < 5000; ++k) {
        s.points.emplace_back(random_vec(rng).cast<float>());
        s.segment.push_back(static_cast<uint8_t>(k % 9));
        s.truth_segment.push_back(static_cast<uint8_t>((k / 3) % 9));
        s.camera.push_back(static_cast<uint8_t>(k % 2));
      }
      s.cloud_points_total = 123456;
    }
    d.scenes.push_back(s);
  }
  for (int i = 0; i < 3; ++i) {
    ExecutionRecord e;
    e.scene = i == 2 ? 1 : 0;
    e.skill = i == 2 ? "pick_place" : "hfvc";
    e.parameter_index = 17 * i - 1;
    e.type = i == 0 ? "front-push" : i == 1 ? "top-topple" : "pick_place";
    e.contact_point = random_vec(rng);
    e.contact_normal = random_vec(rng).normalized();
    e.subgoal = random_pose(rng);
    e.grasp = random_pose(rng);
    e.grasp_width = u(rng);
    e.grasp_depth = u(rng);
    e.label = i == 1;
    e.status = i == 0 ? "fault" : "completed";
    if (i == 0) e.faults = {"joint_limit", "time_limit"};
    if (i == 2) e.faults = {"time_limit"};
    e.message = i == 0 ? "joint 5 at its limit (ü)" : "";
    e.reached_pose = random_pose(rng);
    e.add_to_subgoal = u(rng);
    e.add_start_to_subgoal = u(rng);
    e.up_axis_angle = u(rng);
    e.sim_time_s = u(rng);
    d.executions.push_back(e);
  }
  return d;
}

void expect_pose(const Pose& a, const Pose& b) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Dataset, RoundTripKeepsEveryField) {
  const fs::path dir = temp_dir("roundtrip");
  const std::string path = (dir / "shard.h5").string();
  const Dataset d = sample_dataset();
  const DatasetStatus w = write_dataset(path, d);
  ASSERT_TRUE(w.ok) << w.message;
  Dataset r;
  const DatasetStatus st = read_dataset(path, &r);
  ASSERT_TRUE(st.ok) << st.message;

  EXPECT_EQ(r.info.seed, d.info.seed);
  EXPECT_EQ(r.info.scenes_total, d.info.scenes_total);
  EXPECT_EQ(r.info.shard_index, d.info.shard_index);
  EXPECT_EQ(r.info.shard_count, d.info.shard_count);
  EXPECT_EQ(r.info.scene_begin, d.info.scene_begin);
  EXPECT_EQ(r.info.scene_end, d.info.scene_end);
  EXPECT_EQ(r.info.per_scene, d.info.per_scene);
  EXPECT_EQ(r.info.generator, d.info.generator);
  ASSERT_EQ(r.scenes.size(), d.scenes.size());
  for (size_t i = 0; i < d.scenes.size(); ++i) {
    const SceneRecord &a = d.scenes[i], &b = r.scenes[i];
    EXPECT_EQ(b.scene_index, a.scene_index);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.shelf_type, a.shelf_type);
    EXPECT_EQ(b.shelf_inner_size, a.shelf_inner_size);
    EXPECT_EQ(b.shelf_wall_thickness, a.shelf_wall_thickness);
    EXPECT_EQ(b.shelf_friction, a.shelf_friction);
    EXPECT_EQ(b.object, a.object);
    EXPECT_EQ(b.object_scale, a.object_scale);
    EXPECT_EQ(b.object_mass, a.object_mass);
    EXPECT_EQ(b.region, a.region);
    EXPECT_EQ(b.near_wall, a.near_wall);
    EXPECT_EQ(b.axis_aligned, a.axis_aligned);
    EXPECT_EQ(b.stable_pose, a.stable_pose);
    EXPECT_EQ(b.true_primitive.type, a.true_primitive.type);
    EXPECT_EQ(b.true_primitive.size, a.true_primitive.size);
    expect_pose(b.true_pose, a.true_pose);
    EXPECT_EQ(b.perception_status, a.perception_status);
    EXPECT_EQ(b.perceived_primitive.type, a.perceived_primitive.type);
    EXPECT_EQ(b.perceived_primitive.size, a.perceived_primitive.size);
    expect_pose(b.perceived_pose, a.perceived_pose);
    EXPECT_EQ(b.hfvc_parameters, a.hfvc_parameters);
    EXPECT_EQ(b.pick_place_parameters, a.pick_place_parameters);
    EXPECT_EQ(b.cloud_points_total, a.cloud_points_total);
    ASSERT_EQ(b.planes.size(), a.planes.size());
    for (size_t k = 0; k < a.planes.size(); ++k) {
      EXPECT_EQ(b.planes[k].name, a.planes[k].name);
      EXPECT_EQ(b.planes[k].normal, a.planes[k].normal);
      EXPECT_EQ(b.planes[k].offset, a.planes[k].offset);
    }
    ASSERT_EQ(b.cameras.size(), a.cameras.size());
    for (size_t k = 0; k < a.cameras.size(); ++k) {
      EXPECT_EQ(b.cameras[k].name, a.cameras[k].name);
      expect_pose(b.cameras[k].pose, a.cameras[k].pose);
      EXPECT_EQ(b.cameras[k].width, a.cameras[k].width);
      EXPECT_EQ(b.cameras[k].height, a.cameras[k].height);
      EXPECT_EQ(b.cameras[k].fx, a.cameras[k].fx);
      EXPECT_EQ(b.cameras[k].fy, a.cameras[k].fy);
      EXPECT_EQ(b.cameras[k].cx, a.cameras[k].cx);
      EXPECT_EQ(b.cameras[k].cy, a.cameras[k].cy);
    }
    EXPECT_EQ(b.points, a.points);  // float32 stored as float32: exact
    EXPECT_EQ(b.segment, a.segment);
    EXPECT_EQ(b.truth_segment, a.truth_segment);
    EXPECT_EQ(b.camera, a.camera);
  }
  ASSERT_EQ(r.executions.size(), d.executions.size());
  for (size_t i = 0; i < d.executions.size(); ++i) {
    const ExecutionRecord &a = d.executions[i], &b = r.executions[i];
    EXPECT_EQ(b.scene, a.scene);
    EXPECT_EQ(b.skill, a.skill);
    EXPECT_EQ(b.parameter_index, a.parameter_index);
    EXPECT_EQ(b.type, a.type);
    EXPECT_EQ(b.contact_point, a.contact_point);
    EXPECT_EQ(b.contact_normal, a.contact_normal);
    expect_pose(b.subgoal, a.subgoal);
    expect_pose(b.grasp, a.grasp);
    EXPECT_EQ(b.grasp_width, a.grasp_width);
    EXPECT_EQ(b.grasp_depth, a.grasp_depth);
    EXPECT_EQ(b.label, a.label);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.faults, a.faults);
    EXPECT_EQ(b.message, a.message);
    expect_pose(b.reached_pose, a.reached_pose);
    EXPECT_EQ(b.add_to_subgoal, a.add_to_subgoal);
    EXPECT_EQ(b.add_start_to_subgoal, a.add_start_to_subgoal);
    EXPECT_EQ(b.up_axis_angle, a.up_axis_angle);
    EXPECT_EQ(b.sim_time_s, a.sim_time_s);
  }

  Dataset light;
  ASSERT_TRUE(read_dataset(path, &light, {.clouds = false}).ok);
  EXPECT_TRUE(light.scenes[0].points.empty());
  EXPECT_EQ(light.scenes[0].planes.size(), 2u);
  EXPECT_EQ(light.executions.size(), 3u);
  DatasetInfo info;
  ASSERT_TRUE(read_dataset_info(path, &info).ok);
  EXPECT_EQ(info.shard_index, 2u);
  fs::remove_all(dir);
}

TEST(Dataset, EmptyDatasetRoundTrips) {
  const fs::path dir = temp_dir("empty");
  const std::string path = (dir / "empty.h5").string();
  Dataset d;
  d.info.scenes_total = 3;
  ASSERT_TRUE(write_dataset(path, d).ok);
  Dataset r;
  const DatasetStatus st = read_dataset(path, &r);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_TRUE(r.scenes.empty());
  EXPECT_TRUE(r.executions.empty());
  fs::remove_all(dir);
}

// gen-data --repeats' labels: an n x R column, read back per execution; files without it read
// as empty; rows of different lengths are refused when written, with nothing left behind.
TEST(Dataset, RepeatLabelsRoundTripAndMustHaveOneLength) {
  const fs::path dir = temp_dir("repeats");
  const std::string path = (dir / "repeats.h5").string();
  Dataset d = sample_dataset();
  ASSERT_GE(d.executions.size(), 2u);
  for (size_t i = 0; i < d.executions.size(); ++i)
    d.executions[i].repeat_labels = {uint8_t(i % 2), 1, uint8_t((i + 1) % 2)};
  ASSERT_TRUE(write_dataset(path, d).ok);
  Dataset r;
  DatasetStatus st = read_dataset(path, &r);
  ASSERT_TRUE(st.ok) << st.message;
  ASSERT_EQ(r.executions.size(), d.executions.size());
  for (size_t i = 0; i < d.executions.size(); ++i)
    EXPECT_EQ(r.executions[i].repeat_labels, d.executions[i].repeat_labels) << "row " << i;

  const std::string plain = (dir / "plain.h5").string();
  ASSERT_TRUE(write_dataset(plain, sample_dataset()).ok);
  st = read_dataset(plain, &r);
  ASSERT_TRUE(st.ok) << st.message;
  for (const ExecutionRecord& e : r.executions) EXPECT_TRUE(e.repeat_labels.empty());

  d.executions.back().repeat_labels.pop_back();
  const std::string bad = (dir / "bad.h5").string();
  st = write_dataset(bad, d);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("repeat_labels"), std::string::npos) << st.message;
  EXPECT_FALSE(fs::exists(bad));
  fs::remove_all(dir);
}

// Every column's raw bytes, summed (H5Ovisit over the file).
herr_t add_storage(hid_t obj, const char* name, const H5O_info_t* info, void* sums) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  const hid_t ds = H5Dopen2(obj, name, H5P_DEFAULT);
  auto* s = static_cast<std::pair<size_t, size_t>*>(sums);
  s->first += H5Dget_storage_size(ds);
  ++s->second;
  H5Dclose(ds);
  return 0;
}

// The format's bookkeeping per column stays small: with the 1.8 format's extendable columns
// each column's chunk B-tree node took ~2.7 KB, 72 % of a two-scene shard.
TEST(Dataset, AShardIsMostlyItsColumns) {
  const fs::path dir = temp_dir("size");
  const std::string path = (dir / "a.h5").string();
  ASSERT_TRUE(write_dataset(path, sample_dataset()).ok);
  std::pair<size_t, size_t> sums{0, 0};  // bytes, columns
  {
    const H5::H5File file(path, H5F_ACC_RDONLY);
    H5Ovisit(file.getId(), H5_INDEX_NAME, H5_ITER_NATIVE, add_storage, &sums);
  }
  ASSERT_GT(sums.second, 40u);
  const double per_column =
      static_cast<double>(fs::file_size(path) - sums.first) / static_cast<double>(sums.second);
  EXPECT_LT(per_column, 1024) << sums.second << " columns, " << sums.first << " bytes of data in "
                              << fs::file_size(path);
  fs::remove_all(dir);
}

TEST(Dataset, EqualDataGivesIdenticalBytes) {
  const fs::path dir = temp_dir("bytes");
  const Dataset d = sample_dataset();
  ASSERT_TRUE(write_dataset((dir / "a.h5").string(), d).ok);
  ::usleep(1100 * 1000);  // a timestamp in the file would now differ by a second
  ASSERT_TRUE(write_dataset((dir / "b.h5").string(), d).ok);
  const std::string a = slurp(dir / "a.h5"), b = slurp(dir / "b.h5");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two writes of the same data differ";
  Dataset changed = d;
  changed.executions[1].label = !changed.executions[1].label;
  ASSERT_TRUE(write_dataset((dir / "c.h5").string(), changed).ok);
  EXPECT_FALSE(a == slurp(dir / "c.h5"));
  fs::remove_all(dir);
}

TEST(Dataset, FailureBeforeRenameLeavesNothing) {
  const fs::path dir = temp_dir("crash");
  const fs::path path = dir / "shard.h5";
  DatasetWriteOptions o;
  o.before_rename = [] { throw std::runtime_error("simulated crash"); };
  const DatasetStatus st = write_dataset(path.string(), sample_dataset(), o);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("simulated crash"), std::string::npos) << st.message;
  EXPECT_TRUE(fs::is_empty(dir)) << "a failed write left a file behind";
  // An existing complete file is not touched by a failed overwrite... and a good write lands.
  ASSERT_TRUE(write_dataset(path.string(), sample_dataset()).ok);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(Dataset, DamagedFilesAreRefusedWithTheirName) {
  const fs::path dir = temp_dir("damaged");
  const fs::path good = dir / "good.h5";
  ASSERT_TRUE(write_dataset(good.string(), sample_dataset()).ok);
  const std::string bytes = slurp(good);

  const fs::path truncated = dir / "truncated.h5";
  std::ofstream(truncated, std::ios::binary).write(bytes.data(), bytes.size() / 2);
  Dataset r;
  DatasetStatus st = read_dataset(truncated.string(), &r);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("truncated.h5"), std::string::npos) << st.message;

  // Flip bytes in the middle of the data (a point chunk): the Fletcher-32 checksum catches it.
  const fs::path flipped = dir / "flipped.h5";
  std::string bad = bytes;
  for (size_t k = bad.size() / 2; k < bad.size() / 2 + 64; ++k) bad[k] = static_cast<char>(~bad[k]);
  std::ofstream(flipped, std::ios::binary).write(bad.data(), bad.size());
  st = read_dataset(flipped.string(), &r);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("flipped.h5"), std::string::npos) << st.message;

  const fs::path text = dir / "text.h5";
  std::ofstream(text) << "not hdf5\n";
  EXPECT_FALSE(read_dataset(text.string(), &r).ok);
  EXPECT_FALSE(read_dataset((dir / "missing.h5").string(), &r).ok);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shelfplan
