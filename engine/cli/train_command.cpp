// `shelfplan train --data DIR --out MODEL`: trains the HFVC precondition model on gen-data shards
// (optim/precondition/trainer.h); the reference's scale split for validation, the best epoch
// kept (saved whenever it improves, so an interrupted run leaves the best so far), a loss curve.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "engine/cli/command.h"
#include "engine/cli/gnuplot.h"
#include "engine/cli/model_options.h"
#include "engine/cli/output.h"
#include "engine/data/label_history.h"
#include "geometry/input_error.h"
#include "optim/precondition/trainer.h"

namespace shelfplan::cli {
namespace {

using namespace precondition;

std::string pct(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%5.1f %%", 100 * x);
  return b;
}

class TrainCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--data", dirs_, "Directories of gen-data shards (shard-*-of-*.h5)")->required();
    add_output_file(app, "--out", out_, "Model file to write (.spm)")->required();
    app.add_option("--variant", variant_, "full | no-params | dyn")
        ->check(CLI::IsMember({"full", "no-params", "dyn"}));
    app.add_option("--epochs", options_.epochs, "Training epochs")->check(CLI::Range(1, 1000));
    app.add_option("--batch", options_.batch_size, "Examples per batch")
        ->check(CLI::Range(1, 4096));
    app.add_option("--lr", options_.learning_rate, "Adam learning rate")
        ->check(CLI::Range(1e-6, 1.0));
    app.add_option("--weight-decay", options_.weight_decay, "Adam weight decay")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--lr-schedule", schedule_,
                   "constant | cosine (from --lr down to --final-lr-fraction of it)")
        ->check(CLI::IsMember({to_string(LearningRateSchedule::kConstant),
                               to_string(LearningRateSchedule::kCosine)}));
    app.add_option("--final-lr-fraction", options_.final_lr_fraction,
                   "cosine: the last epoch's learning rate over --lr")
        ->check(CLI::Range(1e-4, 1.0));
    app.add_option("--threads", options_.threads, "Torch threads")->check(CLI::Range(1, 64));
    app.add_option("--held-out", held_out_,
                   "Fraction of examples held out for validation (extreme object scales)")
        ->check(CLI::Range(0.01, 0.5));
    add_output_file(app, "--loss-png", loss_png_,
                    "Loss curve PNG (default: MODEL without .spm + _loss.png)");
    app.add_option("--max-examples", max_examples_,
                   "Use at most this many training examples (0 = all; for quick runs)");
    app.add_option("--max-per-scene", max_per_scene_,
                   "Use at most this many examples of each scene, chosen with --seed (0 = all)")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--current-labels-only", current_only_,
                 "Drop the HFVC examples of older shards whose label the current generator would "
                 "not give (every HFVC label before gen-data behaviour 11, topples before 13)");
    add_size_options(app, &options_.sizes);
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    for (const std::string& d : dirs_) data_ += (data_.empty() ? "" : " ") + d;
    options_.variant = *parse_variant(variant_);
    options_.lr_schedule = *parse_lr_schedule(schedule_);  // CLI::IsMember checked the name
    options_.seed = common.seed;
    if (loss_png_.empty()) {
      std::string base = out_;
      if (base.size() > 4 && base.substr(base.size() - 4) == ".spm") base.resize(base.size() - 4);
      loss_png_ = base + "_loss.png";
      check_output_file(loss_png_, "--loss-png");  // the default is known only now
    }
    if (const std::string bad = options_.sizes.validate(); !bad.empty())
      throw InputError("", 0, 0, "--sizes", bad);
    if (const std::string bad = check_variant_sizes(options_.variant, options_.sizes); !bad.empty())
      throw InputError("", 0, 0, "--joint-cloud", bad);
    TrainingSet all;
    progress.line("reading " + data_);
    LoadOptions load_options;
    if (current_only_)
      load_options.keep = [](const DatasetInfo& info, const ExecutionRecord& ex) {
        return hfvc_label_current(info, ex);
      };
    const LoadSummary load = load_training_dirs(dirs_, &all, load_options);
    if (!load.ok) throw InputError(data_, 0, 0, "--data", load.message);
    cap_examples_per_scene(&all, max_per_scene_, common.seed);
    if (max_examples_ > 0 && all.examples.size() > max_examples_)
      all.examples.resize(max_examples_);
    TrainingSet train, validation;
    split_by_scale(all, held_out_, &train, &validation);
    if (train.examples.empty() || validation.examples.empty())
      throw InputError(data_, 0, 0, "--data", "too few HFVC examples to split");
    progress.line("examples: " + std::to_string(train.examples.size()) + " train (" +
                  std::to_string(train.positives()) + " positive), " +
                  std::to_string(validation.examples.size()) + " validation (" +
                  std::to_string(validation.positives()) + " positive), from " +
                  std::to_string(load.files) + " shards, " + std::to_string(load.scenes) +
                  " scenes (" + std::to_string(load.skipped_scenes) + " skipped)" +
                  (current_only_
                       ? "; " + std::to_string(load.dropped) + " examples with stale labels dropped"
                       : ""));
    char about[512];
    std::snprintf(about, sizeof about,
                  "%s: %zu shards, %zu scenes, %zu train examples (%zu positive); seed %llu, "
                  "batch %d, lr %g (%s)%s",
                  data_.c_str(), load.files, load.scenes, train.examples.size(), train.positives(),
                  static_cast<unsigned long long>(options_.seed), options_.batch_size,
                  options_.learning_rate, schedule_.c_str(),
                  current_only_ ? "; current labels only" : "");
    options_.trained_on = about;
    const auto wall = std::chrono::steady_clock::now();
    std::vector<EpochReport> reports;
    std::string save_error;
    options_.on_batch = [&](int epoch, size_t done, size_t total, double loss) {
      if (done % (options_.batch_size * 20) < static_cast<size_t>(options_.batch_size) ||
          done == total) {
        char b[128];
        std::snprintf(b, sizeof b, "epoch %d/%d  %zu/%zu examples  loss %.4f", epoch,
                      options_.epochs, done, total, loss);
        progress.step(done, total, b);
      }
    };
    options_.on_epoch = [&](const EpochReport& r, const PreconditionModel& best) {
      progress.done();
      reports.push_back(r);
      char b[256];
      std::snprintf(
          b, sizeof b, "epoch %3d/%d  train loss %.4f acc %s  val loss %.4f acc %s%s  %.1f s%s",
          r.epoch, options_.epochs, r.train_loss, pct(r.train_accuracy).c_str(), r.validation_loss,
          pct(r.validation_accuracy).c_str(),
          options_.variant == ModelVariant::kDyn
              ? ("  val ADD " + std::to_string(r.validation_add_m * 100).substr(0, 5) + " cm")
                    .c_str()
              : "",
          r.seconds, r.best ? "  * best, saved" : "");
      progress.line(b);
      if (r.best) {
        const ModelResult s = best.save(out_);
        if (!s.ok()) save_error = s.message;
      }
    };
    PreconditionModel model;
    const TrainResult result = train_model(train, validation, options_, &model);
    if (!result.ok()) throw InputError(data_, 0, 0, "--data", result.message);
    if (!save_error.empty()) throw InputError(out_, 0, 0, "--out", save_error);
    if (const ModelResult s = model.save(out_); !s.ok())
      throw InputError(out_, 0, 0, "--out", s.message);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    const std::string plot_error = plot_loss(result.epochs);
    std::printf("model        %s (%s, %.2f MB)\n", out_.c_str(), to_string(options_.variant),
                std::filesystem::file_size(out_) / 1e6);
    std::printf("examples     %zu train, %zu validation\n", train.examples.size(),
                validation.examples.size());
    std::printf("best epoch   %d of %d: val loss %.4f, val accuracy %s\n", result.best_epoch,
                options_.epochs, result.epochs[result.best_epoch - 1].validation_loss,
                pct(result.epochs[result.best_epoch - 1].validation_accuracy).c_str());
    std::printf("calibration  p = sigmoid(%.4f * logit + %.4f), threshold %.2f\n",
                model.info().calibration_a, model.info().calibration_b, model.info().threshold);
    std::printf("time         %.1f s training (%d thread(s)), %.1f s in all\n", result.seconds,
                options_.threads, seconds);
    std::printf("loss curve   %s\n", plot_error.empty() ? loss_png_.c_str() : plot_error.c_str());
    if (!common.json_path.empty()) {
      nlohmann::json epochs = nlohmann::json::array();
      for (const EpochReport& r : result.epochs)
        epochs.push_back({{"epoch", r.epoch},
                          {"train_loss", r.train_loss},
                          {"train_accuracy", r.train_accuracy},
                          {"validation_loss", r.validation_loss},
                          {"validation_accuracy", r.validation_accuracy},
                          {"validation_add_m", r.validation_add_m},
                          {"seconds", r.seconds}});
      write_json_file(common.json_path, {{"model", out_},
                                         {"variant", to_string(options_.variant)},
                                         {"train_examples", train.examples.size()},
                                         {"validation_examples", validation.examples.size()},
                                         {"best_epoch", result.best_epoch},
                                         {"threshold", model.info().threshold},
                                         {"training_seconds", result.seconds},
                                         {"threads", options_.threads},
                                         {"epochs", epochs}});
    }
    return kExitOk;
  }

 private:
  std::string plot_loss(const std::vector<EpochReport>& epochs) const {
    PlotSpec spec;
    spec.title = "precondition model (" + variant_ + "): loss per epoch";
    spec.xlabel = "epoch";
    spec.ylabel = "class-balanced BCE";
    PlotSeries tr{"train", {}, {}, "linespoints lw 2 pt 7"},
        va{"validation", {}, {}, "linespoints lw 2 pt 5"};
    for (const EpochReport& r : epochs) {
      tr.x.push_back(r.epoch), tr.y.push_back(r.train_loss);
      va.x.push_back(r.epoch), va.y.push_back(r.validation_loss);
    }
    spec.series = {tr, va};
    return plot_png(loss_png_, spec);
  }

  std::vector<std::string> dirs_;
  std::string data_, out_, variant_ = "full", loss_png_, schedule_ = "constant";
  double held_out_ = 0.1;
  size_t max_examples_ = 0;
  int max_per_scene_ = 0;
  bool current_only_ = false;
  TrainOptions options_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(TrainCommand, "train",
                           "Train the HFVC precondition model on gen-data shards")

}  // namespace shelfplan::cli
