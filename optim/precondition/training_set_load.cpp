// Training examples from the dataset files of `gen-data`, read through the data engineer's
// reader (optim/precondition/dataset.h): no second reader here.
#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>

#include "optim/precondition/dataset.h"
#include "optim/precondition/training_set.h"

namespace shelfplan::precondition {
namespace {

// A seeded subsample of `idx` of at most `keep` entries (order kept).
std::vector<size_t> thin(std::vector<size_t> idx, int keep, std::mt19937_64& rng) {
  if (static_cast<int>(idx.size()) <= keep) return idx;
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(keep);
  std::sort(idx.begin(), idx.end());
  return idx;
}

// TrainingExample::outcome: the first fault names a faulted run whatever its status.
std::string outcome_name(const ExecutionRecord& ex) {
  return ex.faults.empty() ? ex.status : "fault: " + ex.faults.front();
}

}  // namespace

void append_dataset(const Dataset& data, const std::string& source, const LoadOptions& options,
                    TrainingSet* out, LoadSummary* summary) {
  std::vector<int64_t> scene_row(data.scenes.size(), -1);
  for (size_t s = 0; s < data.scenes.size(); ++s) {
    const SceneRecord& rec = data.scenes[s];
    summary->scenes++;
    std::vector<size_t> obj, env;
    for (size_t i = 0; i < rec.points.size(); ++i) {
      const auto label = static_cast<SegmentLabel>(rec.segment[i]);
      if (label == SegmentLabel::kObject)
        obj.push_back(i);
      else if (label != SegmentLabel::kNone && label != SegmentLabel::kRobot)
        env.push_back(i);
    }
    // The planner scores only states that perception could fit: train on the same.
    if (rec.perception_status != "ok" || obj.empty() || env.empty()) {
      summary->skipped_scenes++;
      continue;
    }
    std::mt19937_64 rng(options.seed ^ (rec.scene_index * 0x9e3779b97f4a7c15ull));
    obj = thin(obj, options.max_object_points, rng);
    env = thin(env, options.max_environment_points, rng);
    TrainingScene scene;
    for (size_t i : obj) scene.state.object_points.push_back(rec.points[i]);
    for (size_t i : env) {
      scene.state.environment_points.push_back(rec.points[i]);
      scene.state.environment_segments.push_back(static_cast<SegmentLabel>(rec.segment[i]));
    }
    scene.state.object_pose = rec.perceived_pose;
    scene.scale = rec.object_scale;
    scene.near_wall = rec.near_wall;
    scene.object = rec.object;
    scene.source = source + " scene " + std::to_string(rec.scene_index);
    scene_row[s] = static_cast<int64_t>(out->scenes.size());
    out->scenes.push_back(std::move(scene));
  }
  for (const ExecutionRecord& ex : data.executions) {
    summary->executions++;
    if (ex.skill != "hfvc" || ex.scene >= scene_row.size() || scene_row[ex.scene] < 0) continue;
    if (options.keep && !options.keep(data.info, ex)) {
      summary->dropped++;
      continue;
    }
    TrainingExample e;
    e.scene = static_cast<uint32_t>(scene_row[ex.scene]);
    e.param.subgoal = ex.subgoal;
    e.param.contact_point = ex.contact_point;
    e.param.contact_normal = ex.contact_normal;
    if (!(e.param.contact_normal.norm() > 0)) continue;
    // DESIGN.md's label also asks for half the way to the subgoal; shards made before the
    // simulator applied that rule carry the ADDs to apply it here (a no-op on newer shards).
    e.label = ex.label &&
              !(ex.add_start_to_subgoal > 0 && ex.add_to_subgoal > 0.5 * ex.add_start_to_subgoal);
    e.reached = ex.reached_pose;
    e.type = ex.type;
    e.outcome = outcome_name(ex);
    out->examples.push_back(std::move(e));
    summary->hfvc_examples++;
  }
}

LoadSummary load_training_dir(const std::string& dir, TrainingSet* out,
                              const LoadOptions& options) {
  LoadSummary summary;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    summary.ok = false;
    summary.message = dir + ": not a directory";
    return summary;
  }
  const std::vector<std::string> files = dataset_shard_files(dir);
  if (files.empty()) {
    summary.ok = false;
    summary.message = dir + ": no dataset shards (shard-*-of-*.h5)";
    return summary;
  }
  for (const std::string& f : files) {
    Dataset data;
    const DatasetStatus st = read_dataset(f, &data);
    if (!st.ok) {
      summary.ok = false;
      summary.message = st.message;
      return summary;
    }
    append_dataset(data, std::filesystem::path(f).filename().string(), options, out, &summary);
    summary.files++;
  }
  return summary;
}

LoadSummary load_training_dirs(const std::vector<std::string>& dirs, TrainingSet* out,
                               const LoadOptions& options) {
  LoadSummary all;
  for (const std::string& dir : dirs) {
    const LoadSummary s = load_training_dir(dir, out, options);
    if (!s.ok) return s;
    all.files += s.files;
    all.scenes += s.scenes;
    all.executions += s.executions;
    all.hfvc_examples += s.hfvc_examples;
    all.skipped_scenes += s.skipped_scenes;
    all.dropped += s.dropped;
  }
  return all;
}

}  // namespace shelfplan::precondition
