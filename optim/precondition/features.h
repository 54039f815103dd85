#pragma once
// The network's inputs, computed without torch: point subsampling, the object-centred frame,
// farthest-point sampling and kNN grouping (they depend only on positions, not on the weights),
// and the parameter features.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "optim/precondition/model_options.h"
#include "optim/precondition/precondition_model.h"

namespace shelfplan::precondition {

// One point set after subsampling and grouping; flat row-major arrays.
struct EncodedCloud {
  int points = 0, centers = 0, neighbours = 0;
  std::vector<float> features;          // points x (3 + 9): scaled position, segment one-hot
  std::vector<int64_t> neighbour;       // centers x neighbours: point indices
  std::vector<float> relative;          // centers x neighbours x 3: x_j - c (scaled)
  std::vector<float> center_position;   // centers x 3 (scaled)
  std::vector<float> position() const;  // points x 3, the first three feature columns
};

struct EncodedState {
  EncodedCloud object, environment;
  Pose object_pose = Pose::Identity();  // the frame's origin is its position, axes world-aligned
};

// Empty string when `state` is usable, else what is wrong with it.
std::string check_state(const StateCloud& state);

// Subsamples (seeded; with repeats when a set has fewer points than the model wants) and
// groups both point sets. Precondition: check_state(state) is empty, sizes valid.
EncodedState encode_state(const StateCloud& state, const ModelSizes& sizes, uint64_t seed);

// The 15 parameter features (model_options.h), not normalised.
std::array<float, kParamFeatures> parameter_features(const Pose& object_pose,
                                                     const HfvcParameter& param);

// Farthest-point sampling of `count` of the rows of `xyz` (n x 3), starting at row 0.
std::vector<int> farthest_point_sample(const std::vector<float>& xyz, int n, int count);

// Targets of the dyn head for one example: y = the object points rotated as at the subgoal
// (centred), z = the same points at the reached pose, relative to the subgoal position; both
// scaled like positions, points x 3. The predicted reached pose is (exp(w) R_sg, p_sg + t) with
// (t, w) the head's output, and its ADD is mean |exp(w) y + t - z|.
void dyn_targets(const EncodedCloud& object, const Pose& object_pose, const Pose& subgoal,
                 const Pose& reached, std::vector<float>* y, std::vector<float>* z);
// The reached pose from the head's output (t scaled like positions, w axis-angle).
Pose dyn_reached_pose(const Pose& subgoal, const float output[6]);

}  // namespace shelfplan::precondition
