#pragma once
// HFVC training examples in memory, as the model sees them: one state per scene (the perceived
// cloud split into object and environment points, the perceived pose) and the executions run
// from it. Built from the `data` engineer's dataset files (optim/precondition/dataset.h) by
// load_training_dir; tests build them directly.
#include <functional>
#include <string>
#include <vector>

#include "optim/precondition/precondition_model.h"

namespace shelfplan {
struct Dataset;
struct DatasetInfo;
struct ExecutionRecord;
}  // namespace shelfplan

namespace shelfplan::precondition {

struct TrainingScene {
  StateCloud state;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // the object's non-uniform scale
  bool near_wall = false;
  std::string object;  // catalogue name
  std::string source;  // file and global scene index, for messages
};

struct TrainingExample {
  uint32_t scene = 0;  // index into TrainingSet::scenes
  HfvcParameter param;
  bool label = false;
  Pose reached = Pose::Identity();  // world
  std::string type;                 // D.2 type, analysis only
  // How the execution ended, analysis only: completed, no_approach, no_contact, or
  // "fault: <first fault>" (sim/outcome.h), so errors can be split by what the model missed.
  std::string outcome;
};

struct TrainingSet {
  std::vector<TrainingScene> scenes;
  std::vector<TrainingExample> examples;
  size_t positives() const;
};

struct LoadSummary {
  bool ok = true;
  std::string message;  // names the file and the field on failure
  size_t files = 0, scenes = 0, executions = 0, hfvc_examples = 0;
  size_t skipped_scenes = 0;  // perception failed or no object / environment points
  size_t dropped = 0;         // HFVC examples LoadOptions::keep refused
};

// Cloud points kept per scene in memory (the model subsamples 256 + 256 of them per example).
struct LoadOptions {
  int max_object_points = 2048, max_environment_points = 4096;
  uint64_t seed = 1;  // the in-memory subsample
  // Which HFVC executions to keep (null: all), e.g. only those whose label the current
  // generator would still give (engine/data/label_history.h).
  std::function<bool(const DatasetInfo&, const ExecutionRecord&)> keep;
};

// Appends the HFVC executions of one dataset (pick-and-place executions are not this model's).
void append_dataset(const Dataset& data, const std::string& source, const LoadOptions& options,
                    TrainingSet* out, LoadSummary* summary);
// Every shard (*.h5) in `dir`, in name order.
LoadSummary load_training_dir(const std::string& dir, TrainingSet* out,
                              const LoadOptions& options = {});

// Several directories (e.g. runs of gen-data with different seeds), appended in order.
LoadSummary load_training_dirs(const std::vector<std::string>& dirs, TrainingSet* out,
                               const LoadOptions& options = {});

// Keeps at most `k` examples of each scene (a seeded choice, the set's order kept): the same
// number of executions spread over more scenes, to ask whether scenes or executions limit the
// model (docs/learning.md). k <= 0 keeps all.
void cap_examples_per_scene(TrainingSet* set, int k, uint64_t seed);

// The reference's split: scenes whose object scale is nearest the ends of [0.6, 1.3] on some
// axis go to `held_out` until it has about `fraction` of the examples; the rest train.
void split_by_scale(const TrainingSet& all, double fraction, TrainingSet* train,
                    TrainingSet* held_out);

}  // namespace shelfplan::precondition
