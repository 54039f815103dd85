// The training loop: the second translation unit of this folder that includes torch.
#include "optim/precondition/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include "optim/precondition/torch_network.h"

namespace shelfplan::precondition {
namespace {

using Clock = std::chrono::steady_clock;

// Examples of a set grouped by scene, in scene order (the scoring path: one call per state).
std::map<uint32_t, std::vector<size_t>> by_scene(const TrainingSet& set) {
  std::map<uint32_t, std::vector<size_t>> groups;
  for (size_t i = 0; i < set.examples.size(); ++i) groups[set.examples[i].scene].push_back(i);
  return groups;
}

std::vector<HfvcParameter> params_of(const TrainingSet& set, const std::vector<size_t>& idx) {
  std::vector<HfvcParameter> out;
  out.reserve(idx.size());
  for (size_t i : idx) out.push_back(set.examples[i].param);
  return out;
}

// Mean and standard deviation of the parameter features over the training examples.
void parameter_normalisation(const TrainingSet& set, ModelInfo* info) {
  std::vector<double> sum(kParamFeatures, 0), sq(kParamFeatures, 0);
  for (const TrainingExample& ex : set.examples) {
    const auto f = parameter_features(set.scenes[ex.scene].state.object_pose, ex.param);
    for (int k = 0; k < kParamFeatures; ++k) sum[k] += f[k], sq[k] += double(f[k]) * f[k];
  }
  const double n = std::max<double>(1, set.examples.size());
  info->param_mean.resize(kParamFeatures);
  info->param_std.resize(kParamFeatures);
  for (int k = 0; k < kParamFeatures; ++k) {
    const double m = sum[k] / n;
    info->param_mean[k] = static_cast<float>(m);
    info->param_std[k] =
        static_cast<float>(std::max(1e-3, std::sqrt(std::max(0.0, sq[k] / n - m * m))));
  }
}

// One training batch: states subsampled afresh (seeded), parameters, labels, dyn targets.
struct Batch {
  CloudTensors object, environment;
  torch::Tensor params, labels, y, z;  // y, z: B x N x 3 (dyn)
};

Batch make_batch(const TrainingSet& set, const std::vector<size_t>& idx,
                 const PreconditionModel::Impl& impl, bool dyn, std::mt19937_64& rng) {
  std::vector<EncodedState> states;
  states.reserve(idx.size());
  for (size_t i : idx)
    states.push_back(encode_state(set.scenes[set.examples[i].scene].state, impl.info.sizes, rng()));
  std::vector<const EncodedCloud*> obj, env;
  for (const EncodedState& s : states) obj.push_back(&s.object), env.push_back(&s.environment);
  Batch b;
  b.object = stack_clouds(obj);
  b.environment = stack_clouds(env);
  const int64_t B = static_cast<int64_t>(idx.size());
  b.params = torch::empty({B, kParamFeatures});
  b.labels = torch::empty({B});
  const int64_t N = impl.info.sizes.object_points;
  if (dyn) b.y = torch::empty({B, N, 3}), b.z = torch::empty({B, N, 3});
  for (int64_t k = 0; k < B; ++k) {
    const TrainingExample& ex = set.examples[idx[k]];
    const auto f = parameter_features(states[k].object_pose, ex.param);
    std::copy(f.begin(), f.end(), b.params[k].data_ptr<float>());
    b.labels[k] = ex.label ? 1.0f : 0.0f;
    if (dyn) {
      std::vector<float> y, z;
      dyn_targets(states[k].object, states[k].object_pose, ex.param.subgoal, ex.reached, &y, &z);
      std::memcpy(b.y[k].data_ptr<float>(), y.data(), y.size() * 4);
      std::memcpy(b.z[k].data_ptr<float>(), z.data(), z.size() * 4);
    }
  }
  b.params = (b.params - impl.param_mean) / impl.param_std;
  return b;
}

// Mean ADD (in position units) of the predicted reached poses, per example: B.
torch::Tensor dyn_add(const torch::Tensor& out, const torch::Tensor& y, const torch::Tensor& z) {
  const torch::Tensor t = out.slice(1, 1, 4), w = out.slice(1, 4, 7);
  const torch::Tensor R = axis_angle_to_matrix(w);                                  // B x 3 x 3
  const torch::Tensor pred = torch::matmul(y, R.transpose(1, 2)) + t.unsqueeze(1);  // B x N x 3
  return (pred - z).norm(2, 2).mean(1);
}

struct Totals {
  double loss = 0, correct = 0, n = 0, add = 0, positives = 0;
};

void copy_weights(const PreconditionModel::Impl& from, PreconditionModel::Impl* to) {
  torch::NoGradGuard guard;
  auto src = from.net->parameters();
  auto dst = to->net->parameters();
  for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  to->info = from.info;
  to->param_mean = from.param_mean.clone();
  to->param_std = from.param_std.clone();
  to->net->eval();
}

// Validation by the scoring path; fills logits (raw) in example order.
Totals validate(const PreconditionModel::Impl& impl, const TrainingSet& set, double pos_weight,
                std::vector<double>* logits) {
  torch::NoGradGuard guard;
  impl.net->eval();
  Totals t;
  logits->assign(set.examples.size(), 0.0);
  const bool dyn = impl.info.variant == ModelVariant::kDyn;
  for (const auto& [scene, idx] : by_scene(set)) {
    const StateCloud& state = set.scenes[scene].state;
    const torch::Tensor out = impl.raw(state, params_of(set, idx));
    const torch::Tensor labels = torch::empty({static_cast<int64_t>(idx.size())});
    for (size_t k = 0; k < idx.size(); ++k) {
      labels[k] = set.examples[idx[k]].label ? 1.0f : 0.0f;
      (*logits)[idx[k]] = out[k][0].item<float>();
    }
    const torch::Tensor logit = out.select(1, 0);
    t.loss += torch::binary_cross_entropy_with_logits(
                  logit, labels, {}, torch::full({1}, pos_weight), at::Reduction::Sum)
                  .item<double>();
    t.correct += ((logit > 0).to(torch::kFloat) == labels).sum().item<double>();
    t.n += idx.size();
    if (dyn) {
      const EncodedState e = encode_state(state, impl.info.sizes, 0x5eed);
      for (size_t k = 0; k < idx.size(); ++k) {
        const TrainingExample& ex = set.examples[idx[k]];
        if (!ex.label) continue;
        std::vector<float> y, z;
        dyn_targets(e.object, state.object_pose, ex.param.subgoal, ex.reached, &y, &z);
        const int64_t N = e.object.points;
        const torch::Tensor yt = torch::from_blob(y.data(), {1, N, 3});
        const torch::Tensor zt = torch::from_blob(z.data(), {1, N, 3});
        t.add += dyn_add(out.slice(0, k, k + 1), yt, zt).item<double>() * kPositionScale;
        t.positives += 1;
      }
    }
  }
  return t;
}

// Platt calibration and the accuracy-maximising threshold on the validation logits.
void calibrate(const TrainingSet& set, const std::vector<double>& logits, ModelInfo* info) {
  std::vector<bool> labels;
  for (const TrainingExample& ex : set.examples) labels.push_back(ex.label);
  fit_platt(logits, labels, &info->calibration_a, &info->calibration_b);
  double best = -1;
  for (int k = 5; k <= 95; ++k) {
    const double thr = k / 100.0;
    size_t correct = 0;
    for (size_t i = 0; i < logits.size(); ++i) {
      const double p = 1 / (1 + std::exp(-(info->calibration_a * logits[i] + info->calibration_b)));
      correct += (p >= thr) == labels[i];
    }
    // Ties go to the threshold nearest 0.5 (the calibrated decision point).
    const double score = correct - 1e-6 * std::abs(thr - 0.5);
    if (score > best) best = score, info->threshold = thr;
  }
}

std::string check_set(const TrainingSet& set, const char* name) {
  if (set.examples.empty()) return std::string(name) + " set has no examples";
  for (const TrainingExample& ex : set.examples)
    if (ex.scene >= set.scenes.size()) return std::string(name) + " set: example with no scene";
  for (const TrainingScene& s : set.scenes) {
    const std::string bad = check_state(s.state);
    if (!bad.empty()) return std::string(name) + " set, scene " + s.source + ": " + bad;
  }
  return "";
}

}  // namespace

std::vector<double> raw_logits(const PreconditionModel& model, const TrainingSet& set) {
  std::vector<double> logits;
  validate(model.impl(), set, 1.0, &logits);
  return logits;
}

const char* to_string(LearningRateSchedule schedule) {
  return schedule == LearningRateSchedule::kCosine ? "cosine" : "constant";
}

std::optional<LearningRateSchedule> parse_lr_schedule(const std::string& name) {
  for (LearningRateSchedule s : {LearningRateSchedule::kConstant, LearningRateSchedule::kCosine})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

double epoch_learning_rate(const TrainOptions& opt, int epoch) {
  if (opt.lr_schedule == LearningRateSchedule::kConstant || opt.epochs <= 1)
    return opt.learning_rate;
  const double t = static_cast<double>(std::clamp(epoch, 1, opt.epochs) - 1) / (opt.epochs - 1);
  const double lo = opt.learning_rate * opt.final_lr_fraction;
  return lo + 0.5 * (opt.learning_rate - lo) * (1.0 + std::cos(M_PI * t));
}

TrainResult train_model(const TrainingSet& train, const TrainingSet& validation,
                        const TrainOptions& opt, PreconditionModel* model) {
  TrainResult result;
  const auto bad = [&](const std::string& m) {
    result.status = TrainStatus::kBadInput;
    result.message = m;
    return result;
  };
  if (std::string m = opt.sizes.validate(); !m.empty()) return bad("sizes: " + m);
  if (std::string m = check_variant_sizes(opt.variant, opt.sizes); !m.empty())
    return bad("sizes: " + m);
  if (std::string m = check_set(train, "training"); !m.empty()) return bad(m);
  if (std::string m = check_set(validation, "validation"); !m.empty()) return bad(m);
  if (opt.epochs < 1 || opt.batch_size < 1) return bad("epochs and batch size must be >= 1");
  if (!(opt.final_lr_fraction > 0 && opt.final_lr_fraction <= 1))
    return bad("final learning-rate fraction must be in (0, 1]");

  // Same seed -> same model: seeded initialisation, fixed thread count, deterministic kernels.
  torch::manual_seed(opt.seed);
  torch::set_num_threads(std::max(1, opt.threads));
  at::globalContext().setDeterministicAlgorithms(true, false);
  const auto start = Clock::now();

  ModelInfo info;
  info.variant = opt.variant;
  info.sizes = opt.sizes;
  parameter_normalisation(train, &info);
  auto impl = std::make_unique<PreconditionModel::Impl>(info);
  PreconditionModel best(std::make_unique<PreconditionModel::Impl>(info));
  torch::optim::Adam adam(
      impl->net->parameters(),
      torch::optim::AdamOptions(opt.learning_rate).weight_decay(opt.weight_decay));

  const double pos = static_cast<double>(train.positives());
  const double neg = static_cast<double>(train.examples.size()) - pos;
  // Class balance: positives weighted by neg/pos (calibration undoes the shift afterwards).
  const double pos_weight = std::clamp(pos > 0 ? neg / pos : 1.0, 0.05, 20.0);
  const torch::Tensor pos_weight_t = torch::full({1}, pos_weight);
  const bool dyn = opt.variant == ModelVariant::kDyn;
  std::mt19937_64 rng(opt.seed ^ 0x9e3779b97f4a7c15ull);
  std::vector<size_t> order(train.examples.size());
  double best_loss = INFINITY;
  std::vector<double> logits;

  for (int epoch = 1; epoch <= opt.epochs; ++epoch) {
    const auto epoch_start = Clock::now();
    std::iota(order.begin(), order.end(), size_t{0});
    std::shuffle(order.begin(), order.end(), rng);
    for (auto& group : adam.param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(epoch_learning_rate(opt, epoch));
    impl->net->train();
    Totals t;
    for (size_t begin = 0; begin < order.size(); begin += opt.batch_size) {
      const std::vector<size_t> idx(order.begin() + begin,
                                    order.begin() + std::min(order.size(), begin + opt.batch_size));
      const Batch b = make_batch(train, idx, *impl, dyn, rng);
      const torch::Tensor out = impl->net->forward(b.object, b.environment, b.params);
      const torch::Tensor logit = out.select(1, 0);
      torch::Tensor loss =
          torch::binary_cross_entropy_with_logits(logit, b.labels, {}, pos_weight_t);
      if (dyn) {  // ADD on positives only (B.4)
        const torch::Tensor add = dyn_add(out, b.y, b.z);
        loss = loss + opt.dyn_weight * (add * b.labels).sum() / b.labels.sum().clamp_min(1.0);
      }
      adam.zero_grad();
      loss.backward();
      adam.step();
      t.loss += loss.item<double>() * idx.size();
      t.correct += ((logit > 0).to(torch::kFloat) == b.labels).sum().item<double>();
      t.n += idx.size();
      if (opt.on_batch) opt.on_batch(epoch, begin + idx.size(), order.size(), t.loss / t.n);
    }
    const Totals v = validate(*impl, validation, pos_weight, &logits);
    EpochReport r;
    r.epoch = epoch;
    r.train_loss = t.loss / t.n;
    r.train_accuracy = t.correct / t.n;
    r.validation_loss = v.loss / v.n;
    r.validation_accuracy = v.correct / v.n;
    r.validation_add_m = v.positives > 0 ? v.add / v.positives : 0;
    // dyn: the same objective as training (ADD in position units, on positives).
    const double objective =
        r.validation_loss + (dyn ? opt.dyn_weight * r.validation_add_m / kPositionScale : 0.0);
    r.best = objective < best_loss;
    if (r.best) {
      best_loss = objective;
      result.best_epoch = epoch;
      copy_weights(*impl, &best.impl());
      calibrate(validation, logits, &best.impl().info);
      best.impl().info.trained_on = opt.trained_on + (opt.trained_on.empty() ? "" : "; ") +
                                    "epoch " + std::to_string(epoch) + " of " +
                                    std::to_string(opt.epochs);
    }
    r.seconds = std::chrono::duration<double>(Clock::now() - epoch_start).count();
    result.epochs.push_back(r);
    if (opt.on_epoch) opt.on_epoch(r, best);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  *model = std::move(best);
  return result;
}

}  // namespace shelfplan::precondition
