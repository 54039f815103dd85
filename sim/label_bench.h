#pragma once
// A held-out-style check of the labels (`shelfplan bench-labels`, docs/sim.md): hand-designed
// HFVC parameters across boxes and cylinders and front/top/side x slide/push/pivot/topple, each
// with the outcome physics says it should have — expected successes (pushes and slides a Panda
// does every day) and expected failures (a push into a wall, a pull with a pushing contact, a
// drag with slippery pads, a drag that must tip the box). Expectations were written down before
// running; the measured labels are compared with them.
#include <string>
#include <vector>

#include "sim/hfvc_skill.h"
#include "sim/outcome.h"
#include "sim/world.h"

namespace shelfplan {

struct LabelCase {
  std::string name;
  std::string type;  // D.2 type, e.g. "front-push"
  bool expect_success = true;
  std::string why;  // the physics behind the expectation
  WorldSpec spec;
  WorldOptions world;
  HfvcParameter parameter;
};

// The default robot base (sim/standard_scenes.h) and a full shelf; 12 expected successes
// first, then the expected failures.
std::vector<LabelCase> label_bench_cases();

struct LabelCaseResult {
  Outcome outcome;
  bool half_way = false;  // ADD(reached, subgoal) <= 1/2 ADD(start, subgoal)
};

struct LabelBenchSummary {
  int successes_expected = 0, successes_satisfied = 0;
  int failures_expected = 0, failures_satisfied = 0;  // the latter must be 0
  int satisfied_without_half_way = 0;                 // must be 0
  double median_cpu_s = 0;                            // per execution
};

LabelCaseResult run_label_case(const LabelCase& c, const SkillOptions& options,
                               ExecutionLog* log = nullptr);
LabelBenchSummary summarize_label_bench(const std::vector<LabelCase>& cases,
                                        const std::vector<LabelCaseResult>& results);

}  // namespace shelfplan
