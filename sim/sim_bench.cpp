#include "sim/sim_bench.h"

#include <ctime>

#include "sim/hfvc_skill.h"
#include "sim/panda.h"
#include "sim/standard_scenes.h"

namespace shelfplan {
namespace {
double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
}  // namespace

SimBenchResult run_sim_bench(int executions, const SkillOptions& options) {
  const WorldSpec spec = push_box_world_spec();
  World world(spec);
  SimBenchResult r;
  r.solver = options.hfvc.solver.empty() ? "ipopt" : options.hfvc.solver;
  // Bare stepping.
  {
    const RobotModel& m = world.model();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.num_dofs());
    const double c0 = cpu_now();
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
      world.set_joint_torques(m.inverse_dynamics(spec.robot_base, world.q(), world.qd(), zero,
                                                 world.options().gravity));
      world.step();
    }
    r.step_us = 1e6 * (cpu_now() - c0) / n;
  }
  World fresh(spec);
  const WorldState start = fresh.save();
  double hfvc_sim = 0, hfvc_cpu = 0, synth = 0;
  long syntheses = 0;
  for (int i = 0; i < executions; ++i) {
    fresh.restore(start);
    const HfvcParameter p = front_push_parameter(spec, 0.04 + 0.01 * (i % 3), 0.01 * ((i % 5) - 2));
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
  r.hfvc_phase_realtime_factor = hfvc_cpu > 0 ? hfvc_sim / hfvc_cpu : 0;
  r.synthesis_ms = syntheses > 0 ? 1e3 * synth / static_cast<double>(syntheses) : 0;
  return r;
}

}  // namespace shelfplan
