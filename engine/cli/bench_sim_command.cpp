// `shelfplan bench-sim`: speed of HFVC executions (simulation + control + synthesis).
#include <cstdio>

#include "engine/cli/command.h"
#include "engine/cli/option_checks.h"
#include "engine/cli/output.h"
#include "sim/sim_bench.h"

namespace shelfplan::cli {
namespace {

class BenchSimCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--executions", executions_, "Front-push executions to time")
        ->check(integer_in(1, 10000));
    app.add_option("--synthesis-period", period_, "Control steps per re-synthesis (>= 1)")
        ->check(integer_in(1, 100000));
    app.add_option("--solver-residual-threshold", world_.solver_residual_threshold,
                   "Bullet's early-exit residual (0 = all iterations every step)")
        ->check(non_negative());
  }
  int run(const CommonOptions& common) override {
    SkillOptions options;
    if (!common.solver.empty()) options.hfvc.solver = common.solver;
    options.synthesis_period = period_;
    const SimBenchResult r = run_sim_bench(executions_, options, world_);
    std::printf("executions                 %d (%d preconditions satisfied)\n", r.executions,
                r.successes);
    std::printf("hfvc solver                %s, synthesis every %d step(s), %.3f ms each\n",
                r.solver.c_str(), period_, r.synthesis_ms);
    std::printf("simulated                  %.2f s in %.2f CPU s (%.2f wall s)\n", r.sim_time_s,
                r.cpu_time_s, r.wall_time_s);
    std::printf("realtime factor            %.1f x (whole executions, planning included)\n",
                r.realtime_factor);
    std::printf("hfvc phase realtime factor %.1f x (estimated)\n", r.hfvc_phase_realtime_factor);
    std::printf("executions per CPU second  %.3f (%.3f counting a %.1f ms restore before each)\n",
                r.executions_per_cpu_s, r.executions_per_cpu_s_with_restore, r.restore_ms);
    std::printf("bare world step            %.1f us CPU\n", r.step_us);
    if (!common.json_path.empty())
      write_json_file(common.json_path,
                      {{"executions", r.executions},
                       {"successes", r.successes},
                       {"solver", r.solver},
                       {"synthesis_period", period_},
                       {"solver_residual_threshold", world_.solver_residual_threshold},
                       {"synthesis_ms", r.synthesis_ms},
                       {"sim_time_s", r.sim_time_s},
                       {"cpu_time_s", r.cpu_time_s},
                       {"wall_time_s", r.wall_time_s},
                       {"realtime_factor", r.realtime_factor},
                       {"hfvc_phase_realtime_factor", r.hfvc_phase_realtime_factor},
                       {"executions_per_cpu_s", r.executions_per_cpu_s},
                       {"executions_per_cpu_s_with_restore", r.executions_per_cpu_s_with_restore},
                       {"restore_ms", r.restore_ms},
                       {"step_us", r.step_us}});
    return kExitOk;
  }

 private:
  int executions_ = 5, period_ = 1;
  WorldOptions world_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(BenchSimCommand, "bench-sim", "Speed of simulated HFVC executions")

}  // namespace shelfplan::cli
