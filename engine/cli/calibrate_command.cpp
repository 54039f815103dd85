// `shelfplan calibrate RUNS_DIR [--method M]`: fits the Platt recalibration of the learned
// model's HFVC probabilities (engine/planner/probability_calibration.h) on the run records an
// `eval --runs RUNS_DIR` wrote: every executed HFVC action's predicted p against whether its
// preconditions held. Fit on a calibration suite, never on the suite it will be evaluated on.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/planner/probability_calibration.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

struct Outcomes {
  std::vector<double> p;
  std::vector<bool> satisfied;
  int records = 0;
};

// A record of an uncalibrated run: its predicted p are the model's own.
void read_record(const std::string& path, Outcomes* out) {
  std::ifstream in(path);
  nlohmann::json rec;
  try {
    in >> rec;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, 0, "record", std::string("not JSON: ") + e.what());
  }
  if (!rec.is_object() || !rec.contains("actions") || !rec["actions"].is_array())
    throw InputError(path, 0, 0, "actions", "not a `shelfplan solve --json` run record");
  if (rec.contains("p_calibration") && rec["p_calibration"] != nlohmann::json({1.0, 0.0}))
    throw InputError(path, 0, 0, "p_calibration",
                     "the run was already calibrated; fit on runs without --p-calibration");
  for (const nlohmann::json& a : rec["actions"]) {
    if (a.value("skill", "") != "hfvc" || !a.value("executed", false)) continue;
    if (!a.contains("predicted_p") || !a["predicted_p"].is_number())
      throw InputError(path, 0, 0, "actions.predicted_p", "missing or not a number");
    out->p.push_back(a["predicted_p"].get<double>());
    out->satisfied.push_back(a.value("preconditions_satisfied", false));
  }
  ++out->records;
}

// Outcomes by predicted-p decile, before and after the fit.
void print_table(const Outcomes& o, const ProbabilityCalibration& c) {
  std::printf("| predicted p | actions | mean p | satisfied | mean calibrated p |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: |\n");
  for (int k = 0; k < 10; ++k) {
    int n = 0, s = 0;
    double sp = 0, sc = 0;
    for (size_t i = 0; i < o.p.size(); ++i) {
      if (std::min(static_cast<int>(o.p[i] * 10), 9) != k) continue;
      ++n;
      s += o.satisfied[i];
      sp += o.p[i];
      sc += c(o.p[i]);
    }
    if (n == 0) continue;
    std::printf("| %.1f-%.1f | %d | %.2f | %.2f | %.2f |\n", k / 10.0, (k + 1) / 10.0, n, sp / n,
                static_cast<double>(s) / n, sc / n);
  }
}

class CalibrateCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("runs", dir_, "Directory of run records (`eval --runs DIR`)")->required();
    app.add_option("--method", method_, "Whose records: task_*__METHOD.json (default: ours)");
  }

  int run(const CommonOptions& common) override {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir_)) throw InputError(dir_, 0, 0, "runs", "not a directory");
    std::vector<std::string> files;
    const std::string suffix = "__" + method_ + ".json";
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (name.size() > suffix.size() && name.ends_with(suffix)) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(dir_, 0, 0, "runs", "no run records *" + suffix + " in it");
    Outcomes o;
    for (const std::string& f : files) read_record(f, &o);
    Progress(common.quiet)
        .line("read " + std::to_string(o.records) + " run records, " + std::to_string(o.p.size()) +
              " executed HFVC actions");
    const CalibrationFit fit = fit_calibration(o.p, o.satisfied);
    if (!common.json_path.empty()) {
      nlohmann::json j = {{"records", o.records},
                          {"method", method_},
                          {"samples", fit.samples},
                          {"satisfied", fit.positives},
                          {"status", to_string(fit.status)},
                          {"message", fit.message},
                          {"p_calibration", {fit.calibration.scale, fit.calibration.offset}},
                          {"log_loss_before", fit.log_loss_before},
                          {"log_loss_after", fit.log_loss_after}};
      write_json_file(common.json_path, j);
    }
    if (!fit.ok()) {
      std::printf("calibrate  %s: %s\n", to_string(fit.status), fit.message.c_str());
      return kExitTaskFailed;
    }
    print_table(o, fit.calibration);
    std::printf("\ncalibrate  %d actions (%d satisfied) from %d records of %s\n", fit.samples,
                fit.positives, o.records, method_.c_str());
    std::printf("log loss   %.4f -> %.4f nats per action\n", fit.log_loss_before,
                fit.log_loss_after);
    std::printf("use        --p-calibration %.4f,%.4f\n", fit.calibration.scale,
                fit.calibration.offset);
    return kExitOk;
  }

 private:
  std::string dir_, method_ = "ours";
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(CalibrateCommand, "calibrate",
                           "Fit the learned model's probability calibration on eval run records")

}  // namespace shelfplan::cli
