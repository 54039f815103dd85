#pragma once
// Variants and sizes of the precondition network (no torch here).
#include <cstdint>
#include <optional>
#include <string>

namespace shelfplan::precondition {

// full: the parameter is appended to every object point (the reference's model).
// no-params: the same network without the parameter (the reference's ablation).
// dyn: full plus a head predicting the reached pose (appendix D.4).
enum class ModelVariant : uint8_t { kFull = 0, kNoParams = 1, kDyn = 2 };
const char* to_string(ModelVariant variant);
std::optional<ModelVariant> parse_variant(const std::string& name);

// Per-point features of the network.
inline constexpr int kPositionFeatures = 3;
inline constexpr int kSegmentFeatures = 9;  // one-hot SegmentLabel
// Parameter features: subgoal translation (3), subgoal rotation as its first two columns (6),
// contact point (3) and normal (3), all in the object-centred world-aligned frame.
inline constexpr int kParamFeatures = 15;
// Positions are divided by this (metres) so that they are O(1).
inline constexpr double kPositionScale = 0.1;

// PointNet++-style set abstraction, one branch for the object and one for the environment:
//   per point     h0 = relu(W0 [x, segment, parameter])                      (point_width)
//   grouping      FPS picks `centers` of the points, each groups its `neighbours` nearest
//                 (indices depend only on positions: computed outside the weights)
//   local         f1 = max over the group of relu(W1 h0_j + W1x (x_j - c))    (group_width)
//   per centre    f2 = relu(W2 f1)                                          (center_width)
//   global        g  = max over centres of relu(W3 f2 + W3x c)              (global_width)
//   head          MLP [g_object, g_env(, parameter)] -> head_width -> head_width/2 -> logit
//                 (+6 for dyn)
struct ModelSizes {
  int object_points = 256;
  int environment_points = 256;
  int centers = 32;
  int neighbours = 16;
  // Widths measured to fit the budgets on this 2-core machine (docs/learning.md).
  int point_width = 16;
  int group_width = 32;
  int center_width = 64;
  int global_width = 64;
  int head_width = 64;
  // The parameter also enters the head directly (full and dyn; no-params has none). Without it
  // the parameter reaches the head only through the object branch's max-pooling, which keeps
  // per channel the one point where it fires: the subgoal's size and the contact's place
  // survive only as far as they change that maximum. Model files without the field predate it
  // and load as false.
  bool param_to_head = true;
  // The object branch groups the object's points together with the environment's (its
  // `object_points + environment_points`: centres farthest-point sampled on the object, their
  // neighbours from both; the environment branch is unchanged), so a centre where the object
  // meets the floor or a wall sees both sides of it, with the parameter on every point; the
  // segment one-hot tells them apart. Without it the object branch never
  // sees where the walls are except through the head. Full and no-params only (the dyn head's
  // targets are the object's points). Files without the field load as false.
  bool joint_cloud = false;

  bool operator==(const ModelSizes&) const = default;
  // Empty when valid, else what is wrong.
  std::string validate() const;
};

// Empty when the variant can use these sizes, else why not.
std::string check_variant_sizes(ModelVariant variant, const ModelSizes& sizes);

}  // namespace shelfplan::precondition
