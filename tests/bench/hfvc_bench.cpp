// HFVC synthesis time per backend on the canonical problems (problems/hfvc/*.yaml).
//
//   hfvc_bench [--benchmark_filter=REGEX] [--benchmark_min_time=0.2]
//
// Two cases per (problem, solver):
//   once/<problem>/<solver>  synthesize_hfvc(): contact classification + velocity QP + force
//                            direction + force QP, cold (no warm start): a first control step;
//   step/<problem>/<solver>  HfvcSynthesizer::synthesize() on a fixed mode with the previous
//                            step's solution as warm start: the 1 kHz control-loop cost.
// Counters: ok (1 when the command is ok), and the mean time of each stage in µs. Problems
// with second-order cones run again as <name>_pyramid with 8-sided friction pyramids.
// Google Benchmark reports means; `--benchmark_repetitions=K --benchmark_report_aggregates_only`
// gives medians. docs/hfvc.md has the table and the command that made it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "optim/hfvc/hfvc_problem.h"
#include "optim/solver_registry.h"
#include "shelfplan/source_dir.h"

namespace {

using namespace shelfplan;

std::vector<HfvcProblemFile> canonical_problems() {
  std::vector<std::string> paths;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(SHELFPLAN_SOURCE_DIR) + "/problems/hfvc"))
    if (e.path().extension() == ".yaml") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<HfvcProblemFile> out;
  for (const std::string& p : paths) {
    out.push_back(load_hfvc_problem(p));
    // A second-order-cone problem also runs with 8-sided pyramids, so that the backends
    // without cones (shelfplan-gi, cgal-exact, clp) are timed on every problem.
    if (out.back().options.force.cone_model == ConeModel::kSecondOrder) {
      HfvcProblemFile pyr = out.back();
      pyr.problem.name += "_pyramid";
      pyr.options.force.cone_model = ConeModel::kPyramid;
      pyr.options.force.pyramid_sides = 8;
      out.push_back(pyr);
    }
  }
  return out;
}

void set_counters(benchmark::State& state, const HfvcCommand& c, const HfvcDiagnostics& sum,
                  double n) {
  state.counters["ok"] = c.ok() ? 1 : 0;
  state.counters["contacts_us"] = 1e6 * sum.time_contacts_s / n;
  state.counters["velocity_qp_us"] = 1e6 * sum.time_velocity_qp_s / n;
  state.counters["force_qp_us"] = 1e6 * sum.time_force_qp_s / n;
  state.counters["total_us"] = 1e6 * sum.time_total_s / n;
}

void accumulate(HfvcDiagnostics* sum, const HfvcDiagnostics& d) {
  sum->time_contacts_s += d.time_contacts_s;
  sum->time_velocity_qp_s += d.time_velocity_qp_s;
  sum->time_force_qp_s += d.time_force_qp_s;
  sum->time_total_s += d.time_total_s;
}

void register_all() {
  static const std::vector<HfvcProblemFile> problems = canonical_problems();
  for (const Solver* solver : all_solvers()) {
    if (!solver->available()) continue;
    for (const HfvcProblemFile& f : problems) {
      HfvcOptions options = f.options;
      options.solver = solver->name();
      const std::string tail = f.problem.name + "/" + solver->name();
      benchmark::RegisterBenchmark(("once/" + tail).c_str(), [&f,
                                                              options](benchmark::State& state) {
        HfvcCommand c;
        HfvcDiagnostics sum;
        sum.time_total_s = 0;
        double n = 0;
        for (auto _ : state) {
          c = synthesize_hfvc(f.problem, options);
          accumulate(&sum, c.diagnostics);
          ++n;
        }
        set_counters(state, c, sum, n);
      })->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("step/" + tail).c_str(), [&f,
                                                              options](benchmark::State& state) {
        HfvcSynthesizer synth(f.problem, options);
        HfvcCommand c = synth.synthesize(f.problem.current);
        HfvcDiagnostics sum;
        double n = 0;
        for (auto _ : state) {
          c = synth.synthesize(f.problem.current);
          accumulate(&sum, c.diagnostics);
          ++n;
        }
        set_counters(state, c, sum, n);
      })->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
