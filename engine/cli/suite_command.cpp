// `shelfplan suite --seed S --count N --out DIR`: random task files drawn like the reference's
// planning experiments (engine/planner/task_suite.h), each tagged with its scenario.
#include <cstdio>
#include <filesystem>
#include <map>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/planner/task_suite.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

class SuiteCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--count", count_, "Number of tasks")->check(CLI::Range(1, 100000))->required();
    add_output_directory(app, "--out", out_, "Output directory (created; task_NNN.yaml)")
        ->required();
    app.add_option("--near-wall", options_.near_wall_probability,
                   "Probability that start / goal is near a wall")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--axis-aligned", options_.axis_aligned_probability,
                   "Probability of an axis-aligned yaw")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--same-stable-pose", options_.same_stable_pose_probability,
                   "Probability that the goal keeps the start's stable pose")
        ->check(CLI::Range(0.0, 1.0));
  }

  int run(const CommonOptions& common) override {
    const uint64_t seed = common.seed_given ? common.seed : 0;
    const std::vector<SuiteTask> tasks = generate_suite(seed, count_, options_);
    ensure_output_directory(out_, "--out");
    std::map<std::string, int> counts;
    for (const SuiteTask& t : tasks) {
      write_text_file(out_ + "/" + t.file_name, t.yaml);
      for (const std::string& tag : t.tags) ++counts[tag];
    }
    std::printf("%zu tasks in %s (seed %llu)\n", tasks.size(), out_.c_str(),
                static_cast<unsigned long long>(seed));
    for (const auto& [tag, n] : counts) std::printf("  %-22s %d\n", tag.c_str(), n);
    if (!common.json_path.empty()) {
      nlohmann::json j = {{"seed", seed}, {"count", tasks.size()}, {"out", out_}};
      j["scenarios"] = counts;
      write_json_file(common.json_path, j);
    }
    return kExitOk;
  }

 private:
  int count_ = 0;
  std::string out_;
  SuiteOptions options_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(SuiteCommand, "suite", "Write a random task suite")

}  // namespace shelfplan::cli
