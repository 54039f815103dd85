// Per-solve time of every backend on QPs of HFVC size (6–60 variables), the speed target
// (the fastest backend ≤ 50 µs median per solve; Ipopt's overhead beside it).
//
//   build/bench/solvers_bench --benchmark_filter=n:30
//   build/bench/solvers_bench --benchmark_filter=hfvc/    (the exported HFVC force QPs)
//
// The QPs are generated with a fixed seed to look like HFVC force QPs: a strictly convex
// objective (a tracking term plus a small regulariser), ~n/4 equality rows (balance equations),
// ~n/2 inequality rows (friction pyramid faces, with slack at a known feasible point) and
// bounds (non-negative normal forces) on a third of the variables; some rows are active at the
// optimum. Each benchmark checks that the solve succeeds, so a failing backend shows as an
// error row rather than a fast time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "optim/qp_file.h"
#include "optim/solver_registry.h"
#include "shelfplan/source_dir.h"
#include "tests/optim/hfvc_like_qp.h"

namespace shelfplan {
namespace {

using testing::hfvc_like_qp;

void BM_Solve(benchmark::State& state, const Solver* solver, int n) {
  const QuadraticProgram qp = hfvc_like_qp(n, 1234 + n);
  SolverOptions options;
  options.tolerance = 1e-8;
  const SolverResult first = solver->solve(qp, options);
  if (!first.ok()) {
    state.SkipWithError((std::string(to_string(first.status)) + ": " + first.message).c_str());
    return;
  }
  for (auto _ : state) {
    SolverResult r = solver->solve(qp, options);
    benchmark::DoNotOptimize(r.x.data());
  }
  state.counters["primal"] = first.residuals.primal;
  state.counters["dual"] = first.residuals.dual;
  state.counters["iters"] = first.iterations;
}

// One exported HFVC force QP (problems/qp/hfvc/). Infeasible ones are timed too (proving
// infeasibility is part of the synthesis' cost); the status is the benchmark's label.
void BM_SolveFile(benchmark::State& state, const Solver* solver, const std::string& path) {
  const QuadraticProgram qp = read_qp_file(path).qp;
  SolverOptions options;
  options.tolerance = 1e-8;
  const SolverResult first = solver->solve(qp, options);
  if (first.status == SolverStatus::kUnsupported) {
    state.SkipWithError(("unsupported: " + first.message).c_str());
    return;
  }
  for (auto _ : state) {
    SolverResult r = solver->solve(qp, options);
    benchmark::DoNotOptimize(r.x.data());
  }
  state.SetLabel(to_string(first.status));
  state.counters["n"] = qp.num_variables();
  state.counters["iters"] = first.iterations;
}

const bool kRegistered = [] {
  std::vector<std::string> files;
  const std::filesystem::path dir =
      std::filesystem::path(SHELFPLAN_SOURCE_DIR) / "problems/qp/hfvc";
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (is_qp_file(e.path().string())) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const Solver* s : all_solvers())
    for (const std::string& f : files)
      benchmark::RegisterBenchmark(
          ("hfvc/" + s->name() + "/" + std::filesystem::path(f).stem().string()).c_str(),
          BM_SolveFile, s, f)
          ->Unit(benchmark::kMicrosecond)
          ->MinTime(0.1)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
  for (const Solver* s : all_solvers())
    for (int n : {6, 12, 30, 60})
      benchmark::RegisterBenchmark(("solve/" + s->name() + "/n:" + std::to_string(n)).c_str(),
                                   BM_Solve, s, n)
          ->Unit(benchmark::kMicrosecond)
          ->MinTime(0.2)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
  return true;
}();

}  // namespace
}  // namespace shelfplan

BENCHMARK_MAIN();
