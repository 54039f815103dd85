// `shelfplan bench-model [--model MODEL] [--data DIR]`: speed of batched precondition scoring,
// the planner's call (all parameters of one state in one call). Times whole calls (subsampling,
// grouping, both encoders and the head) and prints the median per batch size.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "engine/cli/command.h"
#include "engine/cli/model_options.h"
#include "engine/cli/output.h"
#include "geometry/cpu_clock.h"
#include "geometry/input_error.h"
#include "optim/precondition/precondition_model.h"
#include "optim/precondition/trainer.h"
#include "optim/precondition/training_set.h"

namespace shelfplan::cli {
namespace {

using namespace precondition;

// Without --data: a box in front of a back wall, sampled on its faces and on the shelf planes
// (the sizes of a perceived cloud after the loader's subsample), so the timing needs no dataset.
StateCloud procedural_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  StateCloud s;
  const Eigen::Vector3d half(0.03, 0.05, 0.08), centre(0.1, 0.0, 0.08);
  s.object_pose = make_pose(centre);
  for (int i = 0; i < 2048; ++i) {
    Eigen::Vector3d p(u(rng) * half.x(), u(rng) * half.y(), u(rng) * half.z());
    p[i % 3] = (i % 2 ? 1 : -1) * half[i % 3];
    s.object_points.push_back((centre + p).cast<float>());
  }
  for (int i = 0; i < 4096; ++i) {
    const bool wall = i % 3 == 0;
    s.environment_points.emplace_back(wall ? 0.2f : float(0.2 * u(rng)), float(0.3 * u(rng)),
                                      wall ? float(0.175 * (u(rng) + 1)) : 0.0f);
    s.environment_segments.push_back(wall ? SegmentLabel::kBack : SegmentLabel::kFloor);
  }
  return s;
}

std::vector<HfvcParameter> random_params(const Pose& object, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<HfvcParameter> out;
  for (int i = 0; i < n; ++i) {
    HfvcParameter p;
    p.subgoal = object;
    p.subgoal.translation() += Eigen::Vector3d(0.08 * u(rng), 0.08 * u(rng), 0);
    p.subgoal.linear() =
        Eigen::AngleAxisd(0.5 * u(rng), Eigen::Vector3d::UnitZ()) * object.linear();
    p.contact_point = Eigen::Vector3d(0.03 * u(rng), 0.05 * u(rng), 0.08 * u(rng));
    p.contact_normal = p.contact_point.normalized();
    out.push_back(p);
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

class BenchModelCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--model", model_, "Model file (default: the shipped model)");
    app.add_option("--data", data_,
                   "Take the states from these shards (default: a procedural scene)");
    app.add_option("--threads", threads_, "Torch threads")->check(CLI::Range(1, 64));
    app.add_option("--repeat", repeat_, "Timed calls per batch size")->check(CLI::Range(3, 100000));
    app.add_option("--train-examples", train_examples_,
                   "Also time one training epoch on this many procedural examples (random "
                   "labels; a speed measurement only, the model is thrown away)")
        ->check(CLI::Range(0, 1000000));
    app.add_flag("--fresh", fresh_,
                 "Do not load a model: time a network of --variant and the size options whose "
                 "weights come from the timed training epoch (speed does not depend on weights)");
    app.add_option("--variant", variant_, "With --fresh: full | no-params | dyn")
        ->check(CLI::IsMember({"full", "no-params", "dyn"}));
    add_size_options(app, &sizes_);
    app.add_option("--batches", batches_, "Parameters per call (one row each)")
        ->delimiter(',')
        ->check(CLI::Range(1, 100000));
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    PreconditionModel::set_threads(threads_);
    PreconditionModel model;
    nlohmann::json training = nullptr;
    if (fresh_) {
      if (const std::string bad = sizes_.validate(); !bad.empty())
        throw InputError("", 0, 0, "--sizes", bad);
      ModelInfo info;
      info.variant = *parse_variant(variant_);
      info.sizes = sizes_;
      if (train_examples_ == 0) train_examples_ = 1024;
      training = time_training(info, common, progress, &model);
      model_ = "(fresh)";
    } else if (const ModelResult r = model.load(model_); !r.ok()) {
      throw InputError(model_, 0, 0, "--model", r.message);
    } else if (train_examples_ > 0) {
      PreconditionModel scratch;
      training = time_training(model.info(), common, progress, &scratch);
    }
    std::mt19937_64 rng(common.seed);
    std::vector<StateCloud> states;
    if (!data_.empty()) {
      TrainingSet set;
      const LoadSummary load = load_training_dir(data_, &set);
      if (!load.ok) throw InputError(data_, 0, 0, "--data", load.message);
      for (size_t i = 0; i < set.scenes.size() && states.size() < 16; ++i)
        states.push_back(set.scenes[i].state);
      if (states.empty()) throw InputError(data_, 0, 0, "--data", "no usable scene");
    } else {
      states.push_back(procedural_state(rng));
    }
    using Clock = std::chrono::steady_clock;
    nlohmann::json rows = nlohmann::json::array();
    std::printf("model %s (%s), %d thread(s), %d calls per row, %zu state(s) (%s)\n",
                model_.c_str(), to_string(model.info().variant), threads_, repeat_, states.size(),
                data_.empty() ? "procedural" : data_.c_str());
    // Wall time depends on what else runs on the machine; CPU time of this process does not.
    std::printf("%8s %12s %12s %16s %12s %18s\n", "batch", "median ms", "min ms", "median scores/s",
                "median CPU ms", "scores per CPU-s");
    for (int batch : batches_) {
      std::vector<double> ms, cpu_ms;
      for (int k = 0; k < repeat_ + 1; ++k) {
        const StateCloud& s = states[k % states.size()];
        const auto params = random_params(s.object_pose, batch, rng);
        const auto t0 = Clock::now();
        const double c0 = process_cpu_seconds();
        const ScoreResult r = model.score(s, params);
        const double dc = 1000 * (process_cpu_seconds() - c0);
        const double dt = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (!r.ok()) throw InputError(model_, 0, 0, "--model", r.message);
        if (k > 0) ms.push_back(dt), cpu_ms.push_back(dc);  // the first call warms up
        progress.step(k + 1, repeat_ + 1, "batch " + std::to_string(batch));
      }
      progress.done();
      const double med = median(ms), lo = *std::min_element(ms.begin(), ms.end());
      const double cpu = median(cpu_ms);
      std::printf("%8d %12.3f %12.3f %16.0f %12.3f %18.0f\n", batch, med, lo, batch / (med / 1000),
                  cpu, batch / (cpu / 1000));
      rows.push_back({{"batch", batch},
                      {"median_ms", med},
                      {"min_ms", lo},
                      {"median_scores_per_s", batch / (med / 1000)},
                      {"median_cpu_ms", cpu},
                      {"scores_per_cpu_s", batch / (cpu / 1000)}});
    }
    if (!common.json_path.empty())
      write_json_file(common.json_path, {{"training", training},
                                         {"model", model_},
                                         {"variant", to_string(model.info().variant)},
                                         {"threads", threads_},
                                         {"repeat", repeat_},
                                         {"states", data_.empty() ? "procedural" : data_},
                                         {"rows", rows}});
    return kExitOk;
  }

 private:
  // One epoch of training with the model's variant and sizes on procedural states.
  nlohmann::json time_training(const ModelInfo& info, const CommonOptions& common,
                               const Progress& progress, PreconditionModel* out) const {
    std::mt19937_64 rng(common.seed + 1);
    TrainingSet set;
    for (int s = 0; s < std::max(1, train_examples_ / 16); ++s) {
      set.scenes.push_back(
          {procedural_state(rng), Eigen::Vector3d::Ones(), false, "procedural", ""});
      for (const HfvcParameter& p : random_params(set.scenes.back().state.object_pose, 16, rng))
        set.examples.push_back(
            {static_cast<uint32_t>(s), p, rng() % 2 == 0, p.subgoal, "procedural", ""});
    }
    TrainOptions o;
    o.variant = info.variant;
    o.sizes = info.sizes;
    o.epochs = 1;
    o.threads = threads_;
    o.seed = common.seed;
    o.on_batch = [&](int, size_t done, size_t total, double) {
      if (done % 640 < 64 || done == total) progress.step(done, total, "training epoch");
    };
    const TrainResult r = train_model(set, set, o, out);
    progress.done();
    if (!r.ok()) throw InputError("", 0, 0, "--train-examples", r.message);
    const double rate = set.examples.size() / r.epochs[0].seconds;
    std::printf(
        "training   %zu examples, 1 epoch (+ validation on the same) in %.1f s: %.0f "
        "examples/s, %d thread(s)\n",
        set.examples.size(), r.epochs[0].seconds, rate, threads_);
    return {{"examples", set.examples.size()},
            {"epoch_seconds", r.epochs[0].seconds},
            {"examples_per_s", rate}};
  }

  int train_examples_ = 0;
  bool fresh_ = false;
  std::string variant_ = "full";
  ModelSizes sizes_;
  std::string model_ = default_model_path(), data_;
  int threads_ = 1, repeat_ = 30;
  std::vector<int> batches_ = {1, 16, 64, 256, 736};
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(BenchModelCommand, "bench-model",
                           "Speed of batched precondition scoring (median scores per second)")

}  // namespace shelfplan::cli
