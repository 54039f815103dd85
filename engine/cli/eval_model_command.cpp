// `shelfplan eval-model --data DIR [--model MODEL]`: the precondition model on held-out shards:
// accuracy, precision, recall at the model's threshold, calibration, threshold curves and the
// breakdowns of the reference's figures 10-11 (optim/precondition/evaluation.h).
#include <cstdio>
#include <filesystem>
#include <optional>

#include "engine/cli/command.h"
#include "engine/cli/gnuplot.h"
#include "engine/cli/output.h"
#include "geometry/input_error.h"
#include "optim/precondition/evaluation.h"

namespace shelfplan::cli {
namespace {

using namespace precondition;

nlohmann::json metrics_json(const BinaryMetrics& m) {
  return {{"examples", m.examples},
          {"positives", m.positives},
          {"accuracy", m.accuracy},
          {"precision", m.precision},
          {"recall", m.recall},
          {"tnr", m.tnr},
          {"tp", m.tp},
          {"fp", m.fp},
          {"tn", m.tn},
          {"fn", m.fn}};
}

void print_row(const std::string& name, const BinaryMetrics& m, int width = 18) {
  std::printf("  %-*s %7zu %6.1f %%  %6.1f %%  %6.1f %%  %6.1f %%  %6.1f %%\n", width, name.c_str(),
              m.examples, 100.0 * m.positives / std::max<size_t>(1, m.examples), 100 * m.accuracy,
              100 * m.precision, 100 * m.recall, 100 * m.tnr);
}

class EvalModelCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--data", dirs_,
                   "Directories of gen-data shards (shard-*-of-*.h5), from a seed the model never "
                   "saw")
        ->required();
    app.add_option("--model", model_, "Model file (default: the shipped model)");
    add_output_directory(
        app, "--png", png_dir_,
        "Write reliability.png, tpr_tnr.png, precision_recall.png, breakdown.png here");
    app.add_option("--threads", threads_, "Torch threads")->check(CLI::Range(1, 64));
    app.add_option("--prevalence", prevalence_,
                   "Also report the metrics reweighted to this share of positives, at the Bayes "
                   "threshold for it (the reference's data: about 0.47)")
        ->check(CLI::Range(0.01, 0.99));
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    for (const std::string& d : dirs_) data_ += (data_.empty() ? "" : " ") + d;
    PreconditionModel::set_threads(threads_);
    PreconditionModel model;
    if (const ModelResult r = model.load(model_); !r.ok())
      throw InputError(model_, 0, 0, "--model", r.message);
    TrainingSet set;
    progress.line("reading " + data_);
    const LoadSummary load = load_training_dirs(dirs_, &set);
    if (!load.ok) throw InputError(data_, 0, 0, "--data", load.message);
    if (set.examples.empty()) throw InputError(data_, 0, 0, "--data", "no HFVC executions");
    progress.line("scoring " + std::to_string(set.examples.size()) + " examples of " +
                  std::to_string(set.scenes.size()) + " scenes");
    std::vector<ScoredExample> scored;
    std::string message;
    if (!score_set(model, set, &scored, &message)) throw InputError(data_, 0, 0, "--data", message);
    const Evaluation e = evaluate(scored, model.info().threshold);
    print(e, model, load);
    std::optional<ReweightedMetrics> rw;
    if (prevalence_ > 0) {
      if (e.overall.positives == 0 || e.overall.positives == e.overall.examples)
        throw InputError(data_, 0, 0, "--prevalence", "needs positive and negative examples");
      rw = reweighted_metrics(scored, prevalence_);
      std::printf(
          "\nreweighted to %.0f %% positives: threshold %.3f  accuracy %.1f %%  precision %.1f "
          "%%  recall %.1f %%  tnr %.1f %%\n",
          100 * rw->prevalence, rw->threshold, 100 * rw->accuracy, 100 * rw->precision,
          100 * rw->recall, 100 * rw->tnr);
    }
    if (!png_dir_.empty()) plots(e);
    if (!common.json_path.empty()) {
      nlohmann::json j = to_json(e, model);
      if (rw)
        j["reweighted"] = {{"prevalence", rw->prevalence}, {"threshold", rw->threshold},
                           {"accuracy", rw->accuracy},     {"precision", rw->precision},
                           {"recall", rw->recall},         {"tnr", rw->tnr}};
      write_json_file(common.json_path, j);
    }
    return kExitOk;
  }

 private:
  void print(const Evaluation& e, const PreconditionModel& model, const LoadSummary& load) const {
    const BinaryMetrics& m = e.overall;
    std::printf("model       %s (%s)\n", model_.c_str(), to_string(model.info().variant));
    std::printf("data        %s: %zu shards, %zu scenes (%zu skipped), %zu HFVC examples\n",
                data_.c_str(), load.files, load.scenes, load.skipped_scenes, m.examples);
    std::printf("threshold   %.2f\n", e.threshold);
    std::printf("accuracy    %.1f %%\n", 100 * m.accuracy);
    std::printf("precision   %.1f %%\n", 100 * m.precision);
    std::printf("recall      %.1f %%\n", 100 * m.recall);
    std::printf("tnr         %.1f %%\n", 100 * m.tnr);
    std::printf("positives   %.1f %% of the examples\n",
                100.0 * m.positives / std::max<size_t>(1, m.examples));
    std::printf("ece         %.4f (10 bins)   brier %.4f   auc %.4f\n", e.ece, e.brier, e.auc);
    if (e.add_examples)
      std::printf("dyn ADD     %.2f cm predicted vs %.2f cm subgoal, over %zu positives\n",
                  100 * e.add_predicted_m, 100 * e.add_subgoal_m, e.add_examples);
    std::printf("\n  %-18s %7s %8s %9s %9s %9s %9s\n", "segment", "n", "pos", "accuracy",
                "precision", "recall", "tnr");
    for (const auto& [k, v] : e.by_region) print_row(k, v);
    for (const auto& [k, v] : e.by_type) print_row(k, v);
    if (!e.by_outcome.empty()) {
      std::printf("\n  %-30s %7s %8s %9s %9s %9s %9s   (by how the run ended)\n", "outcome", "n",
                  "pos", "accuracy", "precision", "recall", "tnr");
      for (const auto& [k, v] : e.by_outcome) print_row(k, v, 30);
    }
    std::printf("\n  reliability: p bin, examples, mean p, positive rate\n");
    for (const ReliabilityBin& b : e.reliability)
      if (b.count)
        std::printf("  [%.1f, %.1f) %7zu  %.3f  %.3f\n", b.lo, b.hi, b.count, b.mean_p,
                    b.positive_rate);
  }

  nlohmann::json to_json(const Evaluation& e, const PreconditionModel& model) const {
    nlohmann::json by_type, by_region, by_outcome, bins = nlohmann::json::array(),
                                                   curve = nlohmann::json::array();
    for (const auto& [k, v] : e.by_type) by_type[k] = metrics_json(v);
    for (const auto& [k, v] : e.by_region) by_region[k] = metrics_json(v);
    for (const auto& [k, v] : e.by_outcome) by_outcome[k] = metrics_json(v);
    for (const ReliabilityBin& b : e.reliability)
      bins.push_back({{"lo", b.lo},
                      {"hi", b.hi},
                      {"count", b.count},
                      {"mean_p", b.mean_p},
                      {"positive_rate", b.positive_rate}});
    for (const CurvePoint& c : e.curve)
      curve.push_back({{"threshold", c.threshold},
                       {"tpr", c.tpr},
                       {"tnr", c.tnr},
                       {"precision", c.precision},
                       {"recall", c.recall}});
    nlohmann::json j = {{"model", model_},
                        {"variant", to_string(model.info().variant)},
                        {"data", data_},
                        {"examples", e.overall.examples},
                        {"positives", e.overall.positives},
                        {"accuracy", e.overall.accuracy},
                        {"precision", e.overall.precision},
                        {"recall", e.overall.recall},
                        {"tnr", e.overall.tnr},
                        {"threshold", e.threshold},
                        {"ece", e.ece},
                        {"brier", e.brier},
                        {"auc", e.auc},
                        {"by_type", by_type},
                        {"by_region", by_region},
                        {"by_outcome", by_outcome},
                        {"reliability", bins},
                        {"curve", curve}};
    if (e.add_examples)
      j["dyn"] = {{"add_predicted_m", e.add_predicted_m},
                  {"add_subgoal_m", e.add_subgoal_m},
                  {"positives", e.add_examples}};
    return j;
  }

  void plots(const Evaluation& e) const {
    ensure_output_directory(png_dir_, "--png");
    const std::string square =
        "set size square\nset xrange [0:1]\nset yrange [0:1]\nset key bottom right";
    PlotSpec rel{"reliability diagram (ECE " + std::to_string(e.ece).substr(0, 6) + ")",
                 "predicted p",
                 "observed success rate",
                 {},
                 square,
                 700,
                 700};
    PlotSeries bins{"model", {}, {}, "linespoints lw 2 pt 7"};
    for (const ReliabilityBin& b : e.reliability)
      if (b.count) bins.x.push_back(b.mean_p), bins.y.push_back(b.positive_rate);
    rel.series = {bins, {"perfect calibration", {0, 1}, {0, 1}, "lines dt 2 lc rgb 'gray'"}};
    PlotSpec roc{"true positive rate vs true negative rate", "TNR", "TPR", {}, square, 700, 700};
    PlotSpec pr{"precision vs recall", "recall", "precision", {}, square, 700, 700};
    PlotSeries r1{"model", {}, {}, "lines lw 2"}, r2{"model", {}, {}, "lines lw 2"};
    for (const CurvePoint& c : e.curve) {
      r1.x.push_back(c.tnr), r1.y.push_back(c.tpr);
      r2.x.push_back(c.recall), r2.y.push_back(c.precision);
    }
    const BinaryMetrics& m = e.overall;
    roc.series = {r1,
                  {"threshold " + std::to_string(e.threshold).substr(0, 4),
                   {m.tnr},
                   {m.recall},
                   "points pt 7 ps 2"}};
    pr.series = {r2,
                 {"threshold " + std::to_string(e.threshold).substr(0, 4),
                  {m.recall},
                  {m.precision},
                  "points pt 7 ps 2"}};
    // Figure 11: precision and recall per segment, one labelled point each.
    PlotSpec seg{"precision vs recall by segment (threshold " +
                     std::to_string(e.threshold).substr(0, 4) + ")",
                 "recall",
                 "precision",
                 {},
                 square + "\nset key outside right",
                 1000,
                 700};
    for (const auto* group : {&e.by_region, &e.by_type})
      for (const auto& [k, v] : *group)
        if (v.examples)
          seg.series.push_back({k + " (" + std::to_string(v.examples) + ")",
                                {v.recall},
                                {v.precision},
                                "points pt 7 ps 2"});
    for (const auto& [name, spec] : {std::pair{"reliability.png", &rel},
                                     {"tpr_tnr.png", &roc},
                                     {"precision_recall.png", &pr},
                                     {"breakdown.png", &seg}}) {
      const std::string err = plot_png(png_dir_ + "/" + name, *spec);
      if (!err.empty()) throw InputError(png_dir_, 0, 0, "--png", err);
    }
  }

  std::vector<std::string> dirs_;
  std::string data_, model_ = default_model_path(), png_dir_;
  int threads_ = 1;
  double prevalence_ = 0;  // --prevalence; 0: not asked
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(EvalModelCommand, "eval-model",
                           "Evaluate the precondition model on held-out gen-data shards")

}  // namespace shelfplan::cli
