// What the skills cost before they move, and what one planned approach costs: the times that
// sim's unit tests used to assert on the wall clock (a shared, noisy machine makes those flaky;
// the tests now check the behaviour: zero simulated steps, a feasible plan).
//
//   sim_bench [--benchmark_filter=REGEX] [--benchmark_repetitions=5
//              --benchmark_report_aggregates_only=true]
//
//   approach_planner/build     HfvcApproachPlanner construction (collision scene of the world)
//   approach_planner/plan      one feasible front-push approach (IK and collision checks)
//   refused_execution/<case>   execute_hfvc of a parameter the skill refuses before moving: a
//                              failed start synthesis, a pre-contact the planner cannot reach
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "sim/hfvc_approach.h"
#include "sim/hfvc_skill.h"
#include "sim/label_bench.h"
#include "sim/motion_planning.h"
#include "sim/standard_scenes.h"

namespace {

using namespace shelfplan;

void approach_build(benchmark::State& state) {
  const World world(push_box_world_spec());
  for (auto _ : state) {
    const HfvcApproachPlanner planner(planning_scene(world), SkillOptions{});
    benchmark::DoNotOptimize(&planner);
  }
}

void approach_plan(benchmark::State& state) {
  const WorldSpec spec = push_box_world_spec();
  const World world(spec);
  const HfvcApproachPlanner planner(planning_scene(world), SkillOptions{});
  const HfvcParameter p = front_push_parameter(spec, 0.05);
  bool feasible = true;
  for (auto _ : state) feasible = planner.plan(p).feasible && feasible;
  state.counters["feasible"] = feasible ? 1 : 0;
}

// The label bench's expected failure whose start synthesis fails (nothing is simulated).
void refused_synthesis(benchmark::State& state) {
  const std::vector<LabelCase> cases = label_bench_cases();
  const LabelCase* c = nullptr;
  for (const LabelCase& k : cases)
    if (k.name == "box-pull-with-a-push-contact") c = &k;
  if (!c) {
    state.SkipWithError("label case box-pull-with-a-push-contact not found");
    return;
  }
  World world(c->spec, c->world);
  const WorldState start = world.save();
  long steps = 0;
  for (auto _ : state) {
    world.restore(start);
    steps += execute_hfvc(world, c->parameter, SkillOptions{}).steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
}

// A push on the face against the left wall: the approach planner finds no pre-contact pose.
void refused_no_approach(benchmark::State& state) {
  WorldSpec spec = push_box_world_spec();
  spec.object_pose.translation().y() = 0.3 - 0.05 - 0.001;
  World world(spec);
  const WorldState start = world.save();
  HfvcParameter p;
  p.contact_point << 0, 0.05, 0;
  p.contact_normal << 0, 1, 0;
  p.subgoal = spec.object_pose;
  p.subgoal.translation().y() -= 0.04;
  long steps = 0;
  for (auto _ : state) {
    world.restore(start);
    steps += execute_hfvc(world, p, SkillOptions{}).steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
}

}  // namespace

BENCHMARK(approach_build)->Name("approach_planner/build")->Unit(benchmark::kMillisecond);
BENCHMARK(approach_plan)->Name("approach_planner/plan")->Unit(benchmark::kMillisecond);
BENCHMARK(refused_synthesis)
    ->Name("refused_execution/failed_start_synthesis")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(refused_no_approach)
    ->Name("refused_execution/no_approach")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
