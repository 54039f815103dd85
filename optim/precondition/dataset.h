#pragma once
// The precondition dataset: one HDF5 file per shard of `shelfplan gen-data`, holding scenes
// (point cloud with segment labels and cameras, true and perceived primitive, scene metadata)
// and the skill executions tried from each scene (parameter, D.2 type, label, outcome).
// The on-disk layout (columns, codes, attributes) is documented in docs/data.md so that the
// files open from h5py without shelfplan. This header includes neither HDF5 nor torch.
//
// Conventions: SI units; poses are world poses (shelf frame, geometry/shelf.h) stored as
// [x, y, z, qw, qx, qy, qz] with qw >= 0; contact points and grasps are in the frame of the
// PERCEIVED primitive (the frame the parameter was generated in).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"

namespace shelfplan {

inline constexpr const char* kDatasetFormat = "shelfplan-precondition-dataset";
inline constexpr int kDatasetVersion = 1;

// What made a file: identical for every shard of one run except shard_index and the scene range.
struct DatasetInfo {
  uint64_t seed = 0;          // gen-data --seed
  uint64_t scenes_total = 0;  // gen-data --scenes (over all shards)
  uint32_t shard_index = 0, shard_count = 1;
  uint64_t scene_begin = 0, scene_end = 0;  // global scene indices [begin, end) in this shard
  uint32_t per_scene = 0;                   // executions sampled per scene (--per-scene)
  // The generator's settings as one JSON object (deterministic text), for merge-data to check
  // that all shards come from the same run.
  std::string generator;
};

struct CameraRecord {
  std::string name;
  Pose pose = Pose::Identity();  // optical frame (z forward, x right, y down) to world
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
};

struct PlaneRecord {  // a perceived shelf plane: normal . x >= offset in free space
  std::string name;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
};

struct SceneRecord {
  uint64_t scene_index = 0;  // global index in the run (0 .. scenes_total-1)
  uint64_t seed = 0;         // the scene's own seed (derived from the run seed and scene_index)
  // Scene.
  std::string shelf_type;  // geometry/shelf.h shelf_type_names()
  Eigen::Vector3d shelf_inner_size = Eigen::Vector3d::Zero();
  double shelf_wall_thickness = 0, shelf_friction = 0;
  std::string object;  // catalogue name
  Eigen::Vector3d object_scale = Eigen::Vector3d::Ones();
  double object_mass = 0;
  std::string region;  // geometry/shelf.h FloorRegion: middle, near_back, ...
  bool near_wall = false;
  bool axis_aligned = false;
  std::string stable_pose;  // the start's stable pose name (Primitive::stable_poses)
  // Ground truth and perception.
  Primitive true_primitive;
  Pose true_pose = Pose::Identity();
  std::string perception_status;  // geometry/perception.h to_string(PerceptionStatus)
  Primitive perceived_primitive;
  Pose perceived_pose = Pose::Identity();
  std::vector<PlaneRecord> planes;
  // Point cloud (world frame), possibly subsampled from the fused views (cloud_points_total).
  std::vector<Eigen::Vector3f> points;
  std::vector<uint8_t> segment;        // perception's SegmentLabel per point
  std::vector<uint8_t> truth_segment;  // the renderer's SegmentLabel per point
  std::vector<uint8_t> camera;         // index into `cameras` of the view that saw the point
  uint32_t cloud_points_total = 0;
  std::vector<CameraRecord> cameras;
  // Parameters generated for this scene (executions are a sample of them).
  uint32_t hfvc_parameters = 0, pick_place_parameters = 0;
};

// One execution: a parameter run from the scene's saved start state, and its outcome.
struct ExecutionRecord {
  uint32_t scene = 0;           // row of its scene in Dataset::scenes
  std::string skill;            // "hfvc" or "pick_place"
  int32_t parameter_index = 0;  // index in the scene's generated list of that skill
  std::string type;             // D.2 type: front|top|side - slide|push|pivot|topple; "pick_place"
  // HFVC: robot-object contact (perceived object frame, outward normal). Zero for pick-place.
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d contact_normal = Eigen::Vector3d::Zero();
  Pose subgoal = Pose::Identity();  // world; pick-place: the placement
  // Pick-place: TCP pose in the perceived object frame, and the grasp's width and depth.
  // Identity / zero for HFVC.
  Pose grasp = Pose::Identity();
  double grasp_width = 0, grasp_depth = 0;
  // Outcome (sim/outcome.h).
  bool label = false;               // preconditions_satisfied
  std::string status;               // completed, no_approach, no_contact, fault
  std::vector<std::string> faults;  // sim/outcome.h to_string(Fault) of each fault
  std::string message;
  Pose reached_pose = Pose::Identity();
  double add_to_subgoal = 0, add_start_to_subgoal = 0;  // m
  double up_axis_angle = 0;                             // rad
  double sim_time_s = 0;                                // simulated seconds
  // gen-data --repeats: preconditions_satisfied of the same parameter run again from jittered
  // starts (engine/data/gen_data.h GenDataOptions::repeats). Empty without; the same length
  // for every execution of a file.
  std::vector<uint8_t> repeat_labels;
};

struct Dataset {
  DatasetInfo info;
  std::vector<SceneRecord> scenes;
  std::vector<ExecutionRecord> executions;
};

struct DatasetWriteOptions {
  int deflate_level = 6;
  size_t chunk_rows = 4096;  // rows per chunk of the long columns
  // Called after the temporary file is complete and synced, before the rename (tests use it
  // to simulate a crash at the worst moment; a throw there must leave nothing behind).
  std::function<void()> before_rename;
};

struct DatasetStatus {
  bool ok = true;
  std::string message;  // names the file and the field
};

// Writes `data` to `path` atomically: a temporary file in the same directory, fsync, rename,
// fsync of the directory. On any failure nothing is left at `path` or at the temporary name.
// The bytes depend only on `data` (no timestamps), so equal data gives identical files.
DatasetStatus write_dataset(const std::string& path, const Dataset& data,
                            const DatasetWriteOptions& options = {});

struct DatasetReadOptions {
  bool clouds = true;  // false: skip points/segments/cameras (statistics need only the rest)
};

// Reads and validates a file (format, version, column lengths, offsets, codes, checksums);
// status.ok false with a message naming the file and the field for anything wrong.
DatasetStatus read_dataset(const std::string& path, Dataset* data,
                           const DatasetReadOptions& options = {});
// Only the file's attributes.
DatasetStatus read_dataset_info(const std::string& path, DatasetInfo* info);

// The shard files of a gen-data directory (shard-IIIII-of-KKKKK.h5), sorted by name.
std::vector<std::string> dataset_shard_files(const std::string& directory);

// Pose <-> [x, y, z, qw, qx, qy, qz] (qw >= 0), the stored form.
void pose_to_row(const Pose& pose, double row[7]);
Pose pose_from_row(const double row[7]);

}  // namespace shelfplan
