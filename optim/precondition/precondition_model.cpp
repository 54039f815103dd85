// The network, its serialisation and batched scoring: one of the two translation units of this
// folder that include torch (the other is trainer.cpp).
#include <malloc.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <optional>
#include <sstream>

#include "optim/precondition/model_file.h"
#include "optim/precondition/torch_network.h"

namespace shelfplan::precondition {
namespace {

namespace nn = torch::nn;

nn::Linear linear(int in, int out, bool bias = true) {
  return nn::Linear(nn::LinearOptions(in, out).bias(bias));
}

constexpr int kPointInputs = kPositionFeatures + kSegmentFeatures;
// Scoring subsamples each state with this seed, so a state always gets the same scores.
constexpr uint64_t kScoreSeed = 0x5eed;
constexpr int64_t kScoreChunk = 32;

// glibc hands large blocks back to the kernel on free, so every forward pass faulted its
// tensors in again (a quarter of the scoring time in page faults, measured with perf). Keep
// freed memory in the heap instead; process-wide, set once by the first model.
void keep_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  });
}

// Rows of `values` (B x N x C) picked by `index` (S x M x K, S = 1 or B): B x M x K x C.
torch::Tensor gather_points(const torch::Tensor& values, const torch::Tensor& index) {
  const int64_t B = values.size(0), C = values.size(2);
  const int64_t M = index.size(1), K = index.size(2);
  if (index.size(0) == 1) return values.index_select(1, index.reshape({-1})).view({B, M, K, C});
  const torch::Tensor idx = index.reshape({B, M * K, 1}).expand({B, M * K, C});
  return torch::gather(values, 1, idx).view({B, M, K, C});
}

}  // namespace

CloudTensors stack_clouds(const std::vector<const EncodedCloud*>& clouds) {
  const int64_t S = static_cast<int64_t>(clouds.size());
  const EncodedCloud& first = *clouds.front();
  const int64_t N = first.points, M = first.centers, K = first.neighbours;
  CloudTensors t;
  t.features = torch::empty({S, N, kPointInputs});
  t.neighbour = torch::empty({S, M, K}, torch::kInt64);
  t.relative = torch::empty({S, M, K, 3});
  t.center_position = torch::empty({S, M, 3});
  for (int64_t s = 0; s < S; ++s) {
    const EncodedCloud& c = *clouds[s];
    std::memcpy(t.features[s].data_ptr<float>(), c.features.data(), c.features.size() * 4);
    std::memcpy(t.neighbour[s].data_ptr<int64_t>(), c.neighbour.data(), c.neighbour.size() * 8);
    std::memcpy(t.relative[s].data_ptr<float>(), c.relative.data(), c.relative.size() * 4);
    std::memcpy(t.center_position[s].data_ptr<float>(), c.center_position.data(),
                c.center_position.size() * 4);
  }
  return t;
}

BranchImpl::BranchImpl(int param_features, const ModelSizes& s) : param_features_(param_features) {
  l0x_ = register_module("l0x", linear(kPointInputs, s.point_width));
  if (param_features_ > 0)
    l0p_ = register_module("l0p", linear(param_features_, s.point_width, false));
  l1h_ = register_module("l1h", linear(s.point_width, s.group_width, false));
  l1x_ = register_module("l1x", linear(3, s.group_width));
  l2_ = register_module("l2", linear(s.group_width, s.center_width));
  l3f_ = register_module("l3f", linear(s.center_width, s.global_width, false));
  l3x_ = register_module("l3x", linear(3, s.global_width));
}

torch::Tensor BranchImpl::forward(const CloudTensors& in, const torch::Tensor& params) {
  torch::Tensor h0 = l0x_(in.features);                          // S x N x C0
  if (param_features_ > 0) h0 = h0 + l0p_(params).unsqueeze(1);  // B x N x C0
  h0 = torch::relu(h0);
  // W1 applied per point before grouping (linear, so the same as applying it per group member).
  const torch::Tensor g = gather_points(l1h_(h0), in.neighbour);        // B x M x K x C1
  const torch::Tensor f1 = torch::relu(g + l1x_(in.relative)).amax(2);  // B x M x C1
  const torch::Tensor f2 = torch::relu(l2_(f1));                        // B x M x C2
  return torch::relu(l3f_(f2) + l3x_(in.center_position)).amax(1);      // B x C3
}

NetworkImpl::NetworkImpl(ModelVariant variant, const ModelSizes& s) : variant_(variant) {
  object_ =
      register_module("object", Branch(variant == ModelVariant::kNoParams ? 0 : kParamFeatures, s));
  environment_ = register_module("environment", Branch(0, s));
  param_to_head_ = s.param_to_head && variant != ModelVariant::kNoParams;
  h1_ = register_module(
      "h1", linear(2 * s.global_width + (param_to_head_ ? kParamFeatures : 0), s.head_width));
  h2_ = register_module("h2", linear(s.head_width, s.head_width / 2));
  out_ = register_module("out", linear(s.head_width / 2, outputs()));
  if (outputs() > 1) {  // dyn starts at the subgoal: a zero delta
    torch::NoGradGuard guard;
    out_->weight.slice(0, 1).zero_();
    out_->bias.slice(0, 1).zero_();
  }
}

torch::Tensor NetworkImpl::forward(const CloudTensors& object, const CloudTensors& environment,
                                   const torch::Tensor& params) {
  return head(object, encode_environment(environment), params);
}

torch::Tensor NetworkImpl::encode_environment(const CloudTensors& environment) {
  return environment_(environment, torch::Tensor());
}

torch::Tensor NetworkImpl::head(const CloudTensors& object,
                                const torch::Tensor& environment_feature,
                                const torch::Tensor& params) {
  const int64_t B = params.size(0);
  torch::Tensor go = variant_ == ModelVariant::kNoParams ? object_(object, torch::Tensor())
                                                         : object_(object, params);
  torch::Tensor ge = environment_feature;
  go = go.expand({B, go.size(1)});
  ge = ge.expand({B, ge.size(1)});
  const torch::Tensor in =
      param_to_head_ ? torch::cat({go, ge, params}, 1) : torch::cat({go, ge}, 1);
  const torch::Tensor h = torch::relu(h2_(torch::relu(h1_(in))));
  return out_(h);
}

torch::Tensor axis_angle_to_matrix(const torch::Tensor& w) {
  const torch::Tensor theta2 = (w * w).sum(1, true).clamp_min(1e-12);  // B x 1
  const torch::Tensor theta = theta2.sqrt();
  const torch::Tensor x = w.select(1, 0), y = w.select(1, 1), z = w.select(1, 2);
  const torch::Tensor zero = torch::zeros_like(x);
  const torch::Tensor K = torch::stack({zero, -z, y, z, zero, -x, -y, x, zero}, 1).view({-1, 3, 3});
  // sin(t)/t and (1 - cos t)/t^2, with their series near 0 for smooth gradients.
  const torch::Tensor small = theta < 1e-4;
  const torch::Tensor a = torch::where(small, 1 - theta2 / 6, torch::sin(theta) / theta);
  const torch::Tensor b = torch::where(small, 0.5 - theta2 / 24, (1 - torch::cos(theta)) / theta2);
  const torch::Tensor I = torch::eye(3, w.options()).unsqueeze(0);
  return I + a.view({-1, 1, 1}) * K + b.view({-1, 1, 1}) * torch::bmm(K, K);
}

PreconditionModel::Impl::Impl(const ModelInfo& model_info) : info(model_info) {
  keep_freed_memory();
  if (info.param_mean.size() != kParamFeatures) info.param_mean.assign(kParamFeatures, 0.0f);
  if (info.param_std.size() != kParamFeatures) info.param_std.assign(kParamFeatures, 1.0f);
  net = Network(info.variant, info.sizes);
  param_mean = torch::from_blob(info.param_mean.data(), {1, kParamFeatures}).clone();
  param_std = torch::from_blob(info.param_std.data(), {1, kParamFeatures}).clone();
}

torch::Tensor PreconditionModel::Impl::param_tensor(
    const Pose& object_pose, const std::vector<HfvcParameter>& params) const {
  torch::Tensor t = torch::empty({static_cast<int64_t>(params.size()), kParamFeatures});
  float* out = t.data_ptr<float>();
  for (size_t i = 0; i < params.size(); ++i) {
    const auto f = parameter_features(object_pose, params[i]);
    std::copy(f.begin(), f.end(), out + i * kParamFeatures);
  }
  return (t - param_mean) / param_std;
}

torch::Tensor PreconditionModel::Impl::raw(const StateCloud& state,
                                           const std::vector<HfvcParameter>& params) const {
  return raw(encode_state(state, info.sizes, kScoreSeed), state.object_pose, params);
}

torch::Tensor PreconditionModel::Impl::raw(const EncodedState& e, const Pose& object_pose,
                                           const std::vector<HfvcParameter>& params) const {
  const CloudTensors obj = stack_clouds({&e.object}), env = stack_clouds({&e.environment});
  const torch::Tensor ge = net->encode_environment(env);  // once per state
  const torch::Tensor all = param_tensor(object_pose, params);
  // Chunks of parameters keep the per-point tensors small (cache-sized, no page faults).
  std::vector<torch::Tensor> out;
  for (int64_t begin = 0; begin < all.size(0); begin += kScoreChunk)
    out.push_back(
        net->head(obj, ge, all.slice(0, begin, std::min(all.size(0), begin + kScoreChunk))));
  return out.size() == 1 ? out[0] : torch::cat(out, 0);
}

std::string PreconditionModel::Impl::weights() const {
  std::ostringstream out;
  torch::save(net, out);
  return out.str();
}

ModelResult PreconditionModel::Impl::load_weights(const std::string& bytes,
                                                  const std::string& path) {
  // torch's loader replaces tensors whatever their shape: compare against a fresh network.
  std::vector<std::vector<int64_t>> shapes;
  for (const auto& p : net->named_parameters()) shapes.push_back(p.value().sizes().vec());
  try {
    std::istringstream in(bytes);
    torch::load(net, in);
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    return {ModelStatus::kIncompatible, path + ": weights do not load: " + what};
  }
  size_t i = 0;
  for (const auto& p : net->named_parameters()) {
    if (i >= shapes.size() || p.value().sizes().vec() != shapes[i])
      return {
          ModelStatus::kIncompatible,
          path + ": weights do not match the header's variant and sizes (tensor " + p.key() + ")"};
    if (!torch::isfinite(p.value()).all().item<bool>())
      return {ModelStatus::kIncompatible, path + ": weight " + p.key() + " is not finite"};
    ++i;
  }
  if (i != shapes.size())
    return {ModelStatus::kIncompatible,
            path + ": weights have fewer tensors than the header's sizes"};
  net->eval();
  return {};
}

namespace {

std::string mixed_variants(ModelVariant first, ModelVariant other) {
  return std::string("an ensemble of ") + to_string(first) + " and " + to_string(other) +
         " members";
}

}  // namespace

PreconditionModel::PreconditionModel() = default;
PreconditionModel::~PreconditionModel() = default;
PreconditionModel::PreconditionModel(PreconditionModel&&) noexcept = default;
PreconditionModel& PreconditionModel::operator=(PreconditionModel&&) noexcept = default;
PreconditionModel::PreconditionModel(std::unique_ptr<Impl> impl) {
  members_.push_back(std::move(impl));
}

bool PreconditionModel::loaded() const { return !members_.empty(); }

int PreconditionModel::members() const { return static_cast<int>(members_.size()); }

const ModelInfo& PreconditionModel::info() const {
  static const ModelInfo kNone;
  return members_.empty() ? kNone : members_.front()->info;
}

void PreconditionModel::set_threads(int threads) { torch::set_num_threads(std::max(1, threads)); }

ModelResult PreconditionModel::load(const std::string& path) {
  members_.clear();
  std::vector<ModelRecord> records;
  ModelResult r = read_model_file(path, &records);
  if (!r.ok()) return r;
  std::vector<std::unique_ptr<Impl>> members;
  for (const ModelRecord& record : records) {
    if (record.info.variant != records.front().info.variant)
      return {ModelStatus::kIncompatible,
              path + ": " + mixed_variants(records.front().info.variant, record.info.variant)};
    auto impl = std::make_unique<Impl>(record.info);
    r = impl->load_weights(record.weights, path);
    if (!r.ok()) return r;
    members.push_back(std::move(impl));
  }
  members_ = std::move(members);
  return {};
}

ModelResult PreconditionModel::save(const std::string& path) const {
  if (members_.empty()) return {ModelStatus::kNotLoaded, "save: no model"};
  std::vector<ModelRecord> records;
  for (const auto& m : members_) records.push_back({m->info, m->weights()});
  return write_model_file(path, records);
}

ModelResult PreconditionModel::ensemble(std::vector<PreconditionModel> models,
                                        PreconditionModel* out, size_t* refused) {
  if (models.empty()) return {ModelStatus::kNotLoaded, "ensemble: no models"};
  double threshold = 0;
  for (size_t i = 0; i < models.size(); ++i) {
    const PreconditionModel& m = models[i];
    if (refused) *refused = i;
    if (!m.loaded()) return {ModelStatus::kNotLoaded, "ensemble: a model is not loaded"};
    if (m.info().variant != models.front().info().variant)
      return {ModelStatus::kIncompatible,
              "ensemble: " + mixed_variants(models.front().info().variant, m.info().variant)};
    threshold += m.info().threshold / static_cast<double>(models.size());
  }
  PreconditionModel e;
  for (PreconditionModel& m : models)
    for (auto& member : m.members_) e.members_.push_back(std::move(member));
  e.members_.front()->info.threshold = threshold;
  *out = std::move(e);
  return {};
}

ScoreResult PreconditionModel::score(const StateCloud& state,
                                     const std::vector<HfvcParameter>& params) const {
  ScoreResult r;
  if (members_.empty()) return {ModelStatus::kNotLoaded, "score: no model loaded", {}, {}};
  const std::string bad = check_state(state);
  if (!bad.empty()) return {ModelStatus::kBadInput, "score: " + bad, {}, {}};
  if (params.empty()) return r;
  for (const HfvcParameter& p : params)
    if (!p.subgoal.matrix().allFinite() || !p.contact_point.allFinite() ||
        !(p.contact_normal.norm() > 0))
      return {
          ModelStatus::kBadInput, "score: a parameter is not finite or has a zero normal", {}, {}};
  torch::InferenceMode guard;
  const int64_t B = static_cast<int64_t>(params.size());
  torch::Tensor p = torch::zeros({B}, torch::kDouble), delta = torch::zeros({B, 6});
  // Members of one size share the subsampled, grouped state (the costly part of the encoding).
  std::optional<EncodedState> encoded;
  const ModelSizes* encoded_sizes = nullptr;
  for (const auto& m : members_) {
    if (!encoded_sizes || !(m->info.sizes == *encoded_sizes)) {
      encoded = encode_state(state, m->info.sizes, kScoreSeed);
      encoded_sizes = &m->info.sizes;
    }
    const torch::Tensor out = m->raw(*encoded, state.object_pose, params);
    p += out.select(1, 0).to(torch::kDouble) * m->info.calibration_a + m->info.calibration_b;
    if (m->info.variant == ModelVariant::kDyn) delta += out.slice(1, 1, 7);
  }
  const double n = static_cast<double>(members_.size());
  p = torch::sigmoid(p / n).contiguous();
  r.p.assign(p.data_ptr<double>(), p.data_ptr<double>() + p.numel());
  if (info().variant == ModelVariant::kDyn) {
    delta = (delta / n).contiguous();
    for (int64_t i = 0; i < B; ++i)
      r.reached.push_back(dyn_reached_pose(params[i].subgoal, delta[i].data_ptr<float>()));
  }
  return r;
}

}  // namespace shelfplan::precondition
