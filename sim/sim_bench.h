#pragma once
// The speed benchmark behind `shelfplan bench-sim`: repeated HFVC front-push executions from a
// restored snapshot (simulation + control + synthesis every step), and bare stepping.
#include <string>

#include "sim/skill_options.h"
#include "sim/world.h"

namespace shelfplan {

struct SimBenchResult {
  int executions = 0;
  double sim_time_s = 0, cpu_time_s = 0, wall_time_s = 0;
  double realtime_factor = 0;       // simulated seconds per CPU second, whole executions
  double executions_per_cpu_s = 0;  // labelled executions per CPU second
  double restore_ms = 0;            // CPU per restore of the start snapshot
  // The same counting the restore before each execution (what making training data costs).
  double executions_per_cpu_s_with_restore = 0;
  double hfvc_phase_realtime_factor = 0;  // contact-to-stop part only
  double synthesis_ms = 0;                // mean wall time per synthesis
  double step_us = 0;                     // mean CPU time per bare world step (robot + box resting)
  int successes = 0;                      // preconditions satisfied
  std::string solver;
};

SimBenchResult run_sim_bench(int executions, const SkillOptions& options,
                             const WorldOptions& world_options = {});

}  // namespace shelfplan
