#pragma once
// The learned HFVC precondition model (appendix B.4): p(success | point cloud, parameter), and
// for the `dyn` variant the reached pose. Batched: one call scores every parameter of a state;
// the environment encoding and the parameter-free part of the object encoding are computed once
// per call. libtorch stays behind a pimpl: this header includes no torch.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/segment_label.h"
#include "optim/precondition/model_options.h"

namespace shelfplan::precondition {

// One state as the planner sees it. Points are in the WORLD frame (the model re-centres them on
// the object itself). Environment points carry their perceived segment (floor, back, ...); object
// points are all kObject. Any number of points >= 1 per set: the model subsamples (or repeats)
// to its own point counts with a fixed seed, so the same state always gives the same scores.
struct StateCloud {
  std::vector<Eigen::Vector3f> object_points;
  std::vector<Eigen::Vector3f> environment_points;
  std::vector<SegmentLabel> environment_segments;  // one per environment point
  Pose object_pose = Pose::Identity();             // perceived object pose, world frame
};

// One HFVC parameter: the subgoal (object pose in the WORLD frame) and the robot-object contact
// point and its inward-or-outward normal as stored by the skills (OBJECT frame).
struct HfvcParameter {
  Pose subgoal = Pose::Identity();
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d contact_normal = Eigen::Vector3d::UnitZ();
};

enum class ModelStatus : uint8_t {
  kOk = 0,
  kMissing,       // no such file / unreadable
  kTruncated,     // shorter than its header says
  kBadMagic,      // not a shelfplan precondition model
  kBadVersion,    // a format version this build does not read
  kBadChecksum,   // bytes changed after writing
  kIncompatible,  // header and weights disagree (variant, sizes), or an unknown variant
  kBadInput,      // score(): empty point set, mismatched segment count, non-finite values
  kNotLoaded,     // score() before a successful load()
};
const char* to_string(ModelStatus status);

struct ModelResult {
  ModelStatus status = ModelStatus::kOk;
  std::string message;
  bool ok() const { return status == ModelStatus::kOk; }
};

struct ScoreResult {
  ModelStatus status = ModelStatus::kOk;
  std::string message;
  std::vector<double> p;      // calibrated p(preconditions satisfied), one per parameter
  std::vector<Pose> reached;  // dyn only: predicted reached object pose (world), one per parameter
  bool ok() const { return status == ModelStatus::kOk; }
};

// What the file header says about a model (also written by training).
struct ModelInfo {
  ModelVariant variant = ModelVariant::kFull;
  ModelSizes sizes;
  double threshold = 0.5;  // decision threshold on the calibrated p, chosen on validation data
  // Platt scaling of the raw logit, fitted on validation data: p = sigmoid(a * logit + b).
  double calibration_a = 1.0, calibration_b = 0.0;
  std::vector<float> param_mean, param_std;  // normalisation of the parameter features
  std::string trained_on;                    // free text: dataset, examples, seed, time
};

class PreconditionModel {
 public:
  PreconditionModel();
  ~PreconditionModel();
  PreconditionModel(PreconditionModel&&) noexcept;
  PreconditionModel& operator=(PreconditionModel&&) noexcept;

  // Reads a model file; a missing, truncated, corrupt or incompatible file gives its status and
  // a message naming the file (never an exception or a crash). On failure the model is unloaded.
  ModelResult load(const std::string& path);
  // Writes through a temporary name and a rename.
  ModelResult save(const std::string& path) const;
  bool loaded() const;
  // The first member's header; its threshold is the ensemble's.
  const ModelInfo& info() const;
  // Networks whose scores are averaged: 1 for a trained model, more for an ensemble.
  int members() const;

  // An ensemble of `models` (each loaded, one variant): score() gives sigmoid of the mean of the
  // members' calibrated logits (dyn: and the reached pose from the mean of their predicted
  // deltas), and the decision threshold is the mean of the models'. The mean of probabilities
  // was measured too: less sharp than its members (ECE 0.053 against 0.049 for three seeds on
  // data/test3, docs/learning.md), so logits. On failure `refused` (if given) receives the
  // index of the model that was refused.
  static ModelResult ensemble(std::vector<PreconditionModel> models, PreconditionModel* out,
                              size_t* refused = nullptr);

  // p for every parameter of one state, in one batched forward pass per member.
  ScoreResult score(const StateCloud& state, const std::vector<HfvcParameter>& params) const;

  // Threads torch may use (default 1: the planner and gen-data run several processes).
  static void set_threads(int threads);

  // Internal: the trainer builds models through this (defined in the torch translation units).
  struct Impl;
  explicit PreconditionModel(std::unique_ptr<Impl> impl);
  Impl& impl() const { return *members_.front(); }  // the first member: what training trains

 private:
  std::vector<std::unique_ptr<Impl>> members_;
};

// The shipped model, the default of every --model option.
std::string default_model_path();

}  // namespace shelfplan::precondition
