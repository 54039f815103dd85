// `shelfplan bench-perception --count N --seed S [--noise SIGMA]`: perception accuracy and
// speed over random scenes (geometry/perception_bench.h does the work; this file parses and
// prints a table).
#include <cstdio>
#include <map>

#include "engine/cli/command.h"
#include "engine/cli/option_checks.h"
#include "engine/cli/output.h"
#include "geometry/perception_bench.h"

namespace shelfplan::cli {
namespace {

nlohmann::json quantiles_json(const Quantiles& q) {
  return {{"median", q.median}, {"p95", q.p95}, {"max", q.max}};
}

class BenchPerceptionCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--count", count_, "Number of random scenes")->check(integer_in(1, 1000000));
    app.add_option("--noise", noise_, "Depth noise sigma in metres (0 = none, no dropout)")
        ->check(number_in(0, kMaxDepthNoiseSigma));
    app.add_flag("--cases", print_cases_, "Print one line per scene");
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    PerceptionBenchOptions o;
    o.count = count_;
    o.seed = common.seed_given ? common.seed : 1;
    o.noise_sigma = noise_;
    const PerceptionBenchReport rep =
        run_perception_bench(o, [&](int done, int total, const PerceptionBenchCase& c) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "%s on %s shelf: %.1f mm, %.2f deg", c.object.c_str(),
                        c.shelf_type.c_str(), c.errors.position_mm, c.errors.rotation_deg);
          progress.step(done, total, buf);
        });
    progress.done();
    if (print_cases_) {
      std::printf("%4s %-16s %-12s %-5s %-12s %-9s %-9s %8s %8s %8s %8s\n", "#", "object", "shelf",
                  "pose", "region", "truth", "estimate", "pos_mm", "rot_deg", "dim_mm", "cpu_ms");
      for (const auto& c : rep.cases)
        std::printf(
            "%4d %-16s %-12s %-5s %-12s %-9s %-9s %8.2f %8.2f %8.2f %8.1f%s\n", c.index,
            c.object.c_str(), c.shelf_type.c_str(), c.stable_pose.c_str(), c.region.c_str(),
            to_string(c.truth.type),
            c.status == PerceptionStatus::kOk ? to_string(c.estimate.type) : "-",
            c.errors.position_mm, c.errors.rotation_deg, c.errors.max_dimension_mm, 1000 * c.cpu_s,
            c.status == PerceptionStatus::kOk ? ""
                                              : (std::string("  ") + to_string(c.status)).c_str());
      std::printf("\n");
    }
    std::printf(
        "perception benchmark: %d scenes, seed %llu, depth noise %.4f m, 3 cameras 320x240\n",
        o.count, static_cast<unsigned long long>(o.seed), o.noise_sigma);
    std::printf("%-28s %10s %10s %10s\n", "", "median", "p95", "max");
    auto row = [](const char* name, const Quantiles& q, double scale) {
      std::printf("%-28s %10.2f %10.2f %10.2f\n", name, q.median * scale, q.p95 * scale,
                  q.max * scale);
    };
    // Errors exist only for scenes with an estimate; with none, there is nothing to print (a
    // row of zeros once read as perfect accuracy).
    const int estimated = o.count - rep.failures;
    if (estimated > 0) {
      row("position error (mm)", rep.position_mm, 1);
      row("rotation error (deg)", rep.rotation_deg, 1);
      row("max dimension error (mm)", rep.dimension_mm, 1);
    } else {
      std::printf("%-28s %10s %10s %10s  (no scene was perceived)\n", "errors", "-", "-", "-");
    }
    row("time per scene, CPU (ms)", rep.cpu_time_s, 1000);
    row("  render 3 views, CPU (ms)", rep.render_cpu_s, 1000);
    row("  segment, CPU (ms)", rep.segment_cpu_s, 1000);
    row("  fit, CPU (ms)", rep.fit_cpu_s, 1000);
    row("time per scene, wall (ms)", rep.time_s, 1000);
    row("  render 3 views, wall (ms)", rep.render_s, 1000);
    row("  segment, wall (ms)", rep.segment_s, 1000);
    row("  fit, wall (ms)", rep.fit_s, 1000);
    std::printf("type accuracy                %9.1f %%\n", 100 * rep.type_accuracy);
    std::printf("failures (no estimate)       %10d of %d%s\n", rep.failures, o.count,
                rep.failures ? "  (errors above are over the perceived scenes only)" : "");
    // Per object, so that a weak object is visible.
    std::map<std::string, std::vector<double>> per_object;
    std::map<std::string, int> per_object_right;
    for (const auto& c : rep.cases) {
      per_object[c.object].push_back(c.errors.position_mm);
      per_object_right[c.object] += c.errors.type_correct;
    }
    std::printf("\n%-18s %6s %12s %8s\n", "object", "scenes", "median_mm", "type_ok");
    for (const auto& [name, v] : per_object)
      std::printf("%-18s %6zu %12.2f %8d\n", name.c_str(), v.size(), quantiles(v).median,
                  per_object_right[name]);

    if (!common.json_path.empty()) {
      // null, not 0, when no scene was perceived.
      auto err = [&](double v) { return estimated > 0 ? nlohmann::json(v) : nlohmann::json(); };
      nlohmann::json cases = nlohmann::json::array();
      for (const auto& c : rep.cases)
        cases.push_back({{"object", c.object},
                         {"shelf", c.shelf_type},
                         {"stable_pose", c.stable_pose},
                         {"region", c.region},
                         {"status", to_string(c.status)},
                         {"type_correct", c.errors.type_correct},
                         {"position_error_mm", c.errors.position_mm},
                         {"rotation_error_deg", c.errors.rotation_deg},
                         {"max_dimension_error_mm", c.errors.max_dimension_mm},
                         {"time_s", c.render_s + c.perceive_s},
                         {"cpu_time_s", c.cpu_s},
                         {"render_cpu_s", c.render_cpu_s},
                         {"segment_cpu_s", c.segment_cpu_s},
                         {"fit_cpu_s", c.fit_cpu_s}});
      write_json_file(common.json_path,
                      {{"scenes", o.count},
                       {"seed", o.seed},
                       {"noise_sigma", o.noise_sigma},
                       {"perceived", estimated},
                       {"median_position_error_mm", err(rep.position_mm.median)},
                       {"p95_position_error_mm", err(rep.position_mm.p95)},
                       {"median_rotation_error_deg", err(rep.rotation_deg.median)},
                       {"p95_rotation_error_deg", err(rep.rotation_deg.p95)},
                       {"median_dimension_error_mm", err(rep.dimension_mm.median)},
                       {"p95_dimension_error_mm", err(rep.dimension_mm.p95)},
                       {"type_accuracy", rep.type_accuracy},
                       {"failures", rep.failures},
                       {"median_time_s", rep.time_s.median},
                       {"p95_time_s", rep.time_s.p95},
                       {"median_cpu_time_s", rep.cpu_time_s.median},
                       {"p95_cpu_time_s", rep.cpu_time_s.p95},
                       {"median_render_time_s", rep.render_s.median},
                       {"median_segment_time_s", rep.segment_s.median},
                       {"median_fit_time_s", rep.fit_s.median},
                       {"median_render_cpu_s", rep.render_cpu_s.median},
                       {"median_segment_cpu_s", rep.segment_cpu_s.median},
                       {"median_fit_cpu_s", rep.fit_cpu_s.median},
                       {"position_error_mm",
                        estimated > 0 ? quantiles_json(rep.position_mm) : nlohmann::json()},
                       {"rotation_error_deg",
                        estimated > 0 ? quantiles_json(rep.rotation_deg) : nlohmann::json()},
                       {"cases", cases}});
    }
    if (rep.failures > 0) {
      std::fprintf(stderr, "perception failed on %d of %d scenes (see --cases)\n", rep.failures,
                   o.count);
      return kExitTaskFailed;
    }
    return kExitOk;
  }

 private:
  int count_ = 100;
  double noise_ = 0.001;
  bool print_cases_ = false;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(BenchPerceptionCommand, "bench-perception",
                           "Perception accuracy and speed over random scenes")

}  // namespace shelfplan::cli
