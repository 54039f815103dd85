// `est-primitive`: the reference's strongest non-learned baseline. Each parameter is executed in
// a Bullet world rebuilt from the perceived primitive (its shape and pose, the mass and
// frictions the robot is told), and p is 1 when the preconditions were satisfied there, else 0.
// One execution costs ~0.3-2 s of CPU, so the planner scores only the parameters left after
// per-subgoal pruning (score_after_pruning), and the scorer stops at the planner's deadline.
#include <chrono>

#include "engine/planner/scorer.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

class EstPrimitiveScorer : public Scorer {
 public:
  // The free motion to the pre-contact pose and a pick-and-place's transfer are planned and
  // checked but not simulated (SkillOptions::teleport_transit, teleport_carry): they are most of
  // an execution's time and say little about the contact, so more parameters fit in the
  // planning budget.
  explicit EstPrimitiveScorer(const ScorerConfig& config) : config_(config) {
    config_.skill.teleport_transit = true;
    config_.skill.teleport_carry = true;
  }
  std::string name() const override { return "est-primitive"; }
  bool score_after_pruning() const override { return true; }
  void set_deadline(std::chrono::steady_clock::time_point t) override { deadline_ = t; }

  ScoreResult score(const PlanningState& state, const std::vector<Action>& actions) override {
    ScoreResult r;
    if (actions.empty()) return r;
    WorldSpec spec;
    spec.shelf = config_.shelf;
    spec.object = config_.object;
    spec.object.primitive = state.primitive;
    spec.object_pose = state.pose;
    spec.robot_base = config_.robot_base;
    World world(spec);
    const WorldState start = world.save();
    for (const Action& a : actions) {
      if (std::chrono::steady_clock::now() > deadline_) {
        // Out of planning time: the parameters not simulated count as failures (the planner
        // orders them most promising first and stops at its deadline anyway).
        r.message = "est-primitive: planning budget reached after simulating " +
                    std::to_string(r.p.size()) + " of " + std::to_string(actions.size()) +
                    " parameters";
        r.p.resize(actions.size(), 0.0);
        return r;
      }
      world.restore(start);
      const Outcome out = a.kind == SkillKind::kHfvc
                              ? execute_hfvc(world, a.hfvc, config_.skill)
                              : execute_pick_place(world, a.pick_place, config_.skill);
      r.p.push_back(out.preconditions_satisfied ? 1.0 : 0.0);
    }
    return r;
  }

 private:
  ScorerConfig config_;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
};

}  // namespace

std::unique_ptr<Scorer> make_est_primitive_scorer(const ScorerConfig& config, std::string*) {
  return std::make_unique<EstPrimitiveScorer>(config);
}

}  // namespace shelfplan
