#pragma once
// PRIVATE to optim/precondition: the libtorch network and the model's implementation. Only the
// two torch translation units (precondition_model.cpp, trainer.cpp) include this header.
#include <torch/torch.h>

#include <vector>

#include "optim/precondition/features.h"
#include "optim/precondition/precondition_model.h"

namespace shelfplan::precondition {

// The tensors of one point set, for S states (S = 1 when scoring, S = batch when training).
struct CloudTensors {
  torch::Tensor features;         // S x N x 12
  torch::Tensor neighbour;        // S x M x K (int64)
  torch::Tensor relative;         // S x M x K x 3
  torch::Tensor center_position;  // S x M x 3
};

// Stacks encoded clouds (all of the same sizes) into tensors.
CloudTensors stack_clouds(const std::vector<const EncodedCloud*>& clouds);

// One set-abstraction branch (model_options.h has the equations). `param_features` > 0 adds the
// parameter to every point's first layer: W0 [x, s, p] = W0x [x, s] + W0p p, so the per-point
// part is computed once per state and the parameter part once per parameter.
class BranchImpl : public torch::nn::Module {
 public:
  BranchImpl(int param_features, const ModelSizes& sizes);
  // params: B x P (or undefined when param_features == 0; then B = S). Returns B x global_width.
  torch::Tensor forward(const CloudTensors& in, const torch::Tensor& params);

 private:
  int param_features_;
  torch::nn::Linear l0x_{nullptr}, l0p_{nullptr}, l1h_{nullptr}, l1x_{nullptr}, l2_{nullptr},
      l3f_{nullptr}, l3x_{nullptr};
};
TORCH_MODULE(Branch);

class NetworkImpl : public torch::nn::Module {
 public:
  NetworkImpl(ModelVariant variant, const ModelSizes& sizes);
  // Returns B x outputs(): column 0 the logit, columns 1-6 (dyn) the reached-pose delta (t, w).
  // Object and environment tensors have S = 1 or S = B states; params is B x 15, normalised.
  torch::Tensor forward(const CloudTensors& object, const CloudTensors& environment,
                        const torch::Tensor& params);
  // The same in two steps, for scoring: the environment's global feature (1 x global_width,
  // once per state), then object branch and head for a chunk of parameters.
  torch::Tensor encode_environment(const CloudTensors& environment);
  torch::Tensor head(const CloudTensors& object, const torch::Tensor& environment_feature,
                     const torch::Tensor& params);
  int outputs() const { return variant_ == ModelVariant::kDyn ? 7 : 1; }
  ModelVariant variant() const { return variant_; }

 private:
  ModelVariant variant_;
  bool param_to_head_ = false;  // ModelSizes::param_to_head, for full and dyn
  Branch object_{nullptr}, environment_{nullptr};
  torch::nn::Linear h1_{nullptr}, h2_{nullptr}, out_{nullptr};
};
TORCH_MODULE(Network);

// Rotation matrices of axis-angle vectors (B x 3 -> B x 3 x 3), differentiable (Rodrigues).
torch::Tensor axis_angle_to_matrix(const torch::Tensor& w);

struct PreconditionModel::Impl {
  ModelInfo info;
  mutable Network net{nullptr};         // forward() is not const in torch
  torch::Tensor param_mean, param_std;  // 1 x 15

  Impl(const ModelInfo& model_info);  // a freshly initialised network of info's variant/sizes
  // Normalised parameter features, B x 15.
  torch::Tensor param_tensor(const Pose& object_pose,
                             const std::vector<HfvcParameter>& params) const;
  // The network's outputs (B x outputs(), uncalibrated) for all parameters of one state, as
  // score() computes them: the state subsampled with the fixed scoring seed.
  torch::Tensor raw(const StateCloud& state, const std::vector<HfvcParameter>& params) const;
  // The same from a state already encoded with this member's sizes and the scoring seed.
  torch::Tensor raw(const EncodedState& encoded, const Pose& object_pose,
                    const std::vector<HfvcParameter>& params) const;
  std::string weights() const;  // torch::save of the network
  ModelResult load_weights(const std::string& bytes, const std::string& path);
};

}  // namespace shelfplan::precondition
