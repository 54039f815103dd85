#include "sim/sim_bench.h"

#include "geometry/cpu_clock.h"
#include "sim/hfvc_skill.h"
#include "sim/panda.h"
#include "sim/standard_scenes.h"

namespace shelfplan {

SimBenchResult run_sim_bench(int executions, const SkillOptions& options,
                             const WorldOptions& world_options) {
  const WorldSpec spec = push_box_world_spec();
  World world(spec, world_options);
  SimBenchResult r;
  r.solver = options.hfvc.solver.empty() ? "ipopt" : options.hfvc.solver;
  // Bare stepping.
  {
    const RobotModel& m = world.model();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.num_dofs());
    const double c0 = process_cpu_seconds();
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
      world.set_joint_torques(m.inverse_dynamics(spec.robot_base, world.q(), world.qd(), zero,
                                                 world.options().gravity));
      world.step();
    }
    r.step_us = 1e6 * (process_cpu_seconds() - c0) / n;
  }
  World fresh(spec, world_options);
  const WorldState start = fresh.save();
  double hfvc_sim = 0, hfvc_cpu = 0, synth = 0, restore_cpu = 0;
  long syntheses = 0;
  for (int i = 0; i < executions; ++i) {
    const double r0 = process_cpu_seconds();
    fresh.restore(start);
    restore_cpu += process_cpu_seconds() - r0;
    // 4-6 cm straight in. Subgoals off to the side (the old bench's up to 2 cm) make the force
    // QP infeasible once the remaining error turns sideways, so those timed mostly the 0.2 s to
    // the synthesis fault instead of a whole push.
    const HfvcParameter p = front_push_parameter(spec, 0.04 + 0.01 * (i % 3));
    const Outcome o = execute_hfvc(fresh, p, options);
    r.executions++;
    r.sim_time_s += o.sim_time_s;
    r.cpu_time_s += o.cpu_time_s;
    r.wall_time_s += o.wall_time_s;
    r.successes += o.preconditions_satisfied;
    synth += o.synthesis_time_s;
    syntheses += o.syntheses;
    if (o.contact_time_s >= 0) {
      // Approximate the HFVC phase's CPU share by its share of synthesis + steps.
      hfvc_sim += o.sim_time_s - o.contact_time_s;
      hfvc_cpu += o.synthesis_time_s + (o.sim_time_s - o.contact_time_s) * r.step_us * 1e-3;
    }
  }
  r.realtime_factor = r.cpu_time_s > 0 ? r.sim_time_s / r.cpu_time_s : 0;
  r.executions_per_cpu_s = r.cpu_time_s > 0 ? r.executions / r.cpu_time_s : 0;
  r.restore_ms = r.executions > 0 ? 1e3 * restore_cpu / r.executions : 0;
  r.executions_per_cpu_s_with_restore =
      r.cpu_time_s + restore_cpu > 0 ? r.executions / (r.cpu_time_s + restore_cpu) : 0;
  r.hfvc_phase_realtime_factor = hfvc_cpu > 0 ? hfvc_sim / hfvc_cpu : 0;
  r.synthesis_ms = syntheses > 0 ? 1e3 * synth / static_cast<double>(syntheses) : 0;
  return r;
}

}  // namespace shelfplan
