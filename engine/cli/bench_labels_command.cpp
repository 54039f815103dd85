// `shelfplan bench-labels [--case NAME] [--json OUT]`: runs the hand-designed label check
// (sim/label_bench.h) and prints one row per case and the summary the issue asks for: no
// expected failure satisfied, >= 10 of 12 expected successes satisfied, no satisfied label
// without half-way progress. Exit 1 when a target is missed. `--log DIR` writes each case's
// execution log (every step, as `execute --log`) to DIR/CASE.csv.
#include <cstdio>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "geometry/input_error.h"
#include "sim/label_bench.h"

namespace shelfplan::cli {
namespace {

class BenchLabelsCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--case", only_, "Run only the case with this name");
    add_output_directory(app, "--log", log_dir_, "Directory for one CSV execution log per case");
  }

  int run(const CommonOptions& common) override {
    std::vector<LabelCase> cases = label_bench_cases();
    if (!only_.empty()) {
      std::vector<LabelCase> keep;
      for (const LabelCase& c : cases)
        if (c.name == only_) keep.push_back(c);
      if (keep.empty()) throw InputError("", 0, 0, "--case", "no case named '" + only_ + "'");
      cases = keep;
    }
    SkillOptions options;
    if (!common.solver.empty()) options.hfvc.solver = common.solver;
    if (!log_dir_.empty()) {
      ensure_output_directory(log_dir_, "--log");
      options.log_period = 1;
    }
    const Progress progress(common.quiet);
    std::vector<LabelCaseResult> results;
    nlohmann::json rows = nlohmann::json::array();
    std::printf("%-32s %-13s %-6s %-11s %-5s %8s %8s %6s %7s %6s %s\n", "case", "type", "expect",
                "status", "label", "ADD0 mm", "ADD mm", "prog%", "rest s", "CPU s", "message");
    for (size_t i = 0; i < cases.size(); ++i) {
      progress.step(i + 1, cases.size(), cases[i].name);
      ExecutionLog log;
      results.push_back(run_label_case(cases[i], options, log_dir_.empty() ? nullptr : &log));
      if (!log_dir_.empty())
        write_text_file(log_dir_ + "/" + cases[i].name + ".csv", log.to_csv(), "--log");
      const Outcome& o = results.back().outcome;
      const double prog =
          o.add_start_to_subgoal > 0 ? 100 * (1 - o.add_to_subgoal / o.add_start_to_subgoal) : 0;
      std::string faults;
      for (Fault f : o.faults) faults += std::string(faults.empty() ? "" : ",") + to_string(f);
      std::printf("%-32s %-13s %-6s %-11s %-5s %8.1f %8.1f %6.0f %7.2f %6.2f %s%s%s\n",
                  cases[i].name.c_str(), cases[i].type.c_str(),
                  cases[i].expect_success ? "succ" : "fail", to_string(o.status),
                  o.preconditions_satisfied ? "SAT" : "-", 1e3 * o.add_start_to_subgoal,
                  1e3 * o.add_to_subgoal, prog, o.settle_time_s, o.cpu_time_s,
                  faults.empty() ? "" : ("[" + faults + "] ").c_str(), o.message.c_str(),
                  o.settle_capped ? " (read at the rest cap)" : "");
      std::fflush(stdout);
      rows.push_back({{"case", cases[i].name},
                      {"type", cases[i].type},
                      {"expect_success", cases[i].expect_success},
                      {"status", to_string(o.status)},
                      {"message", o.message},
                      {"preconditions_satisfied", o.preconditions_satisfied},
                      {"add_start_to_subgoal_m", o.add_start_to_subgoal},
                      {"add_to_subgoal_m", o.add_to_subgoal},
                      {"up_axis_angle_rad", o.up_axis_angle},
                      {"touch_point_error_m", o.touch_point_error},
                      {"settle_time_s", o.settle_time_s},
                      {"settle_capped", o.settle_capped},
                      {"sim_time_s", o.sim_time_s},
                      {"cpu_time_s", o.cpu_time_s}});
    }
    progress.done();
    const LabelBenchSummary s = summarize_label_bench(cases, results);
    std::printf("expected successes satisfied   %d / %d\n", s.successes_satisfied,
                s.successes_expected);
    std::printf("expected failures satisfied    %d / %d\n", s.failures_satisfied,
                s.failures_expected);
    std::printf("satisfied without half-way     %d\n", s.satisfied_without_half_way);
    std::printf("median CPU per execution       %.2f s\n", s.median_cpu_s);
    const bool ok = s.failures_satisfied == 0 && s.satisfied_without_half_way == 0 &&
                    (s.successes_expected < 12 || s.successes_satisfied >= 10);
    if (!common.json_path.empty())
      write_json_file(common.json_path,
                      {{"cases", rows},
                       {"successes_expected", s.successes_expected},
                       {"successes_satisfied", s.successes_satisfied},
                       {"failures_expected", s.failures_expected},
                       {"failures_satisfied", s.failures_satisfied},
                       {"satisfied_without_half_way", s.satisfied_without_half_way},
                       {"median_cpu_s", s.median_cpu_s},
                       {"targets_met", ok}});
    return ok ? kExitOk : kExitTaskFailed;
  }

 private:
  std::string only_, log_dir_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(BenchLabelsCommand, "bench-labels",
                           "Hand-designed label check: expected successes and failures")

}  // namespace shelfplan::cli
