// The planner on synthetic successor models: a plane grid where every action moves the object
// by one step in x or y, with scorers whose p is known. Checks appendix C's behaviour: the
// one-step plan is found, pruning keeps one parameter per subgoal, a goal out of reach within the
// depth ends no_plan (or depth_limited, when asked to commit), the budget is respected.
#include "engine/planner/planner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <thread>

#include "engine/planner/subgoal_pruning.h"

namespace shelfplan {
namespace {

Action move_action(const Pose& from, const Eigen::Vector3d& delta, const std::string& type) {
  Action a;
  a.kind = SkillKind::kHfvc;
  a.label = type;
  a.subgoal = from;
  a.subgoal.translation() += delta;
  a.hfvc.subgoal = a.subgoal;
  return a;
}

// Four moves of `step` along +-x, +-y, each offered through `contacts` parameters (same
// subgoal, different "contact"), plus optionally a direct move to the goal.
class GridGenerator : public ActionGenerator {
 public:
  GridGenerator(double step, int contacts, bool direct)
      : step_(step), contacts_(contacts), direct_(direct) {}
  std::vector<Action> generate(const PlanningState& s, const Pose& goal,
                               const SkillMask&) const override {
    std::vector<Action> out;
    if (risky_direct)
      out.push_back(move_action(
          s.pose, goal.translation() + Eigen::Vector3d(0.005, 0, 0) - s.pose.translation(),
          "risky"));
    const Eigen::Vector3d d[4] = {{step_, 0, 0}, {-step_, 0, 0}, {0, step_, 0}, {0, -step_, 0}};
    for (const auto& delta : d)
      for (int c = 0; c < contacts_; ++c)
        out.push_back(move_action(s.pose, delta, "contact-" + std::to_string(c)));
    if (direct_) {
      Action a = move_action(s.pose, goal.translation() - s.pose.translation(), "direct");
      out.push_back(a);
    }
    if (stay) out.push_back(move_action(s.pose, Eigen::Vector3d(0.002, 0, 0), "stay"));
    ++calls;
    return out;
  }
  mutable int calls = 0;
  bool stay = false;  // also offer an action that leaves the object (almost) where it is
  // also offer, first, an unlikely action to 5 mm from the goal (within its tolerance)
  bool risky_direct = false;

 private:
  double step_;
  int contacts_;
  bool direct_;
};

class NoActions : public ActionGenerator {
 public:
  std::vector<Action> generate(const PlanningState&, const Pose&, const SkillMask&) const override {
    return {};
  }
};

// p by the contact label: contact-0 always fails, others succeed with p = 0.9; "direct" 0.8,
// "risky" 0.05.
class LabelScorer : public Scorer {
 public:
  explicit LabelScorer(double sleep_s = 0) : sleep_s_(sleep_s) {}
  std::string name() const override { return "label"; }
  ScoreResult score(const PlanningState&, const std::vector<Action>& actions) override {
    if (sleep_s_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s_));
    ScoreResult r;
    for (const Action& a : actions)
      r.p.push_back(a.label == "contact-0" ? 0.0
                    : a.label == "direct"  ? 0.8
                    : a.label == "risky"   ? 0.05
                                           : 0.9);
    return r;
  }

 private:
  double sleep_s_;
};

struct Fixture {
  std::unique_ptr<TransitionModel> transition;
  std::unique_ptr<Planner> planner = make_planner("rta-star");
  PlanningProblem problem;
  Fixture(const ActionGenerator& g, Scorer& s, const Pose& goal) {
    std::string error;
    transition = make_transition_model("subgoal", {}, &error);
    problem.start.primitive = Primitive::cuboid(0.05, 0.05, 0.1);
    problem.start.pose = make_pose({0, 0, 0.05});
    problem.goal = {problem.start.primitive, goal};
    problem.generator = &g;
    problem.scorer = &s;
    problem.transition = transition.get();
  }
};

// The grid with a direct move to a goal one step away (plus a "risky" one when asked), planned
// with the label scorer.
PlanResult plan_direct(bool risky_direct, Pose* goal_out = nullptr) {
  GridGenerator gen(0.05, 3, true);
  gen.risky_direct = risky_direct;
  LabelScorer scorer;
  const Pose goal = make_pose({0.12, -0.07, 0.05});
  if (goal_out) *goal_out = goal;
  Fixture f(gen, scorer, goal);
  return f.planner->plan(f.problem, {});
}

TEST(Planner, FindsTheObviousOneStepPlan) {
  Pose goal;
  const PlanResult r = plan_direct(false, &goal);
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].action.label, "direct");
  EXPECT_NEAR((r.steps[0].predicted.translation() - goal.translation()).norm(), 0, 1e-12);
  EXPECT_EQ(r.expansions, 1);
  EXPECT_DOUBLE_EQ(r.best_p, 0.9);
}

// Two actions reach the goal in the first expansion; the unlikely one is generated first. The
// planner returns the likelier (smaller f), not the first it saw.
TEST(Planner, OfSeveralActionsToTheGoalTheLikeliestIsReturned) {
  const PlanResult r = plan_direct(true);
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].action.label, "direct");
  EXPECT_DOUBLE_EQ(r.steps[0].p, 0.8);
}

// An action already tried from the start without moving the object is not offered there
// again: the planner finds the next best plan instead of the same one.
TEST(Planner, ActionsTriedAtTheStartAreNotOfferedAgain) {
  GridGenerator gen(0.05, 3, true);
  LabelScorer scorer;
  const Pose goal = make_pose({0.12, -0.07, 0.05});
  Fixture f(gen, scorer, goal);
  const PlanResult first = f.planner->plan(f.problem, {});
  ASSERT_EQ(first.status, PlanStatus::kFound) << first.message;
  ASSERT_EQ(first.steps[0].action.label, "direct");
  f.problem.tried_at_start = {attempt_signature(first.steps[0].action, f.problem.start.pose)};
  const PlanResult again = f.planner->plan(f.problem, {});
  EXPECT_EQ(again.excluded, 1);
  ASSERT_FALSE(again.steps.empty()) << again.message;
  EXPECT_NE(again.steps[0].action.label, "direct");
  EXPECT_GT((again.steps[0].predicted.translation() - goal.translation()).norm(), 0.01);
}

// An action that leaves the object where it is costs nothing and keeps the start's heuristic:
// without the motionless filter it would be the best open node once the budget runs out.
TEST(Planner, ActionsThatDoNotMoveTheObjectAreNoSuccessors) {
  GridGenerator gen(0.05, 1, false);
  gen.stay = true;
  LabelScorer scorer;
  Fixture f(gen, scorer, make_pose({0.5, 0.5, 0.05}));  // far: the budget runs out first
  PlannerOptions o;
  o.max_expansions = 3;
  o.min_probability = 0;  // the only moves are contact-0's (p = 0)
  const PlanResult r = f.planner->plan(f.problem, o);
  ASSERT_EQ(r.status, PlanStatus::kBudgetExhausted) << r.message;
  ASSERT_FALSE(r.steps.empty());
  for (const PlannedStep& s : r.steps) EXPECT_NE(s.action.label, "stay");
  EXPECT_EQ(r.motionless, r.expansions);  // one stay per expanded node
  EXPECT_EQ(r.kept, 4 * r.expansions);
}

TEST(Planner, FindsATwoStepPlanOnTheGrid) {
  GridGenerator gen(0.05, 3, false);
  LabelScorer scorer;
  Fixture f(gen, scorer, make_pose({0.05, 0.05, 0.05}));
  const PlanResult r = f.planner->plan(f.problem, {});
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  ASSERT_EQ(r.steps.size(), 2u);
  // The heuristic steers towards the goal: both moves are positive, neither uses the
  // contact that always fails (softmax at T = 0.1: e^-9 against the others).
  for (const PlannedStep& s : r.steps) EXPECT_NE(s.action.label, "contact-0");
  EXPECT_LE(r.expansions, 3);
}

TEST(Planner, PruningKeepsOneParameterPerSubgoal) {
  GridGenerator gen(0.05, 5, false);
  std::vector<Action> actions = gen.generate({}, Pose::Identity(), {});
  ASSERT_EQ(actions.size(), 20u);
  std::vector<double> p(actions.size(), 0.5);
  for (size_t i = 0; i < actions.size(); ++i)
    if (actions[i].label == "contact-3") p[i] = 1.0;
  std::mt19937_64 rng(1);
  int high = 0, total = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<size_t> kept = prune_per_subgoal(actions, p, 0.1, rng);
    ASSERT_EQ(kept.size(), 4u);  // four subgoals
    std::set<std::string> keys;
    for (size_t i : kept) keys.insert(subgoal_key(actions[i].subgoal));
    EXPECT_EQ(keys.size(), 4u);
    for (size_t i : kept) high += actions[i].label == "contact-3", ++total;
  }
  // Softmax at T = 0.1: weight e^5 = 148 against 4 others at 1, so ~97 % pick contact-3.
  EXPECT_GT(high, total * 9 / 10);
  // Seeded: the same seed gives the same choice.
  std::mt19937_64 a(7), b(7);
  EXPECT_EQ(prune_per_subgoal(actions, p, 1.0, a), prune_per_subgoal(actions, p, 1.0, b));
}

TEST(Planner, NoActionsIsNoPlan) {
  NoActions gen;
  LabelScorer scorer;
  Fixture f(gen, scorer, make_pose({0.1, 0, 0.05}));
  const PlanResult r = f.planner->plan(f.problem, {});
  EXPECT_EQ(r.status, PlanStatus::kNoPlan);
  EXPECT_TRUE(r.steps.empty());
}

// Steps of 5 cm, goal 30 cm away: the whole tree within `depth` is searched.
PlanResult plan_whole_tree(const GridGenerator& gen, int depth, bool commit = false) {
  LabelScorer scorer;
  Fixture f(gen, scorer, make_pose({0.3, 0, 0.05}));
  PlannerOptions o;
  o.max_depth = depth;
  o.max_expansions = 100;
  o.commit_when_depth_limited = commit;
  o.min_probability = 0;  // the whole tree, contact-0's p = 0 actions included
  return f.planner->plan(f.problem, o);
}

TEST(Planner, UnreachableGoalWithinDepthCommitsToTheBestNode) {
  // Depth 2, goal 30 cm along +x, steps of 5 cm at p = 0.9 (contact-1; contact-0 fails): the
  // whole tree is expanded and nothing reaches the goal. Like real-time search the planner
  // still moves, and its first action goes towards the goal.
  GridGenerator gen(0.05, 2, false);
  const PlanResult r = plan_whole_tree(gen, 2, true);
  EXPECT_EQ(r.status, PlanStatus::kDepthLimited) << r.message;
  EXPECT_EQ(r.expansions, 5);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_NEAR(r.steps[0].predicted.translation().x(), 0.05, 1e-9);
  EXPECT_NEAR(r.steps[0].predicted.translation().y(), 0.0, 1e-9);
  EXPECT_GT(r.steps[0].p, 0.5);
}

TEST(Planner, UnreachableGoalWithinDepthIsNoPlan) {
  // With commit_when_depth_limited off an exhausted tree ends the search without a plan.
  GridGenerator gen(0.05, 1, false);
  const PlanResult r = plan_whole_tree(gen, 2);
  EXPECT_EQ(r.status, PlanStatus::kNoPlan) << r.message;
  EXPECT_EQ(r.expansions, 5);
  EXPECT_TRUE(r.steps.empty());
}

TEST(Planner, SuccessorsAreReusedAtARepeatedPose) {
  // Depth 3: all 1 + 4 + 16 nodes of depth < 3 are expanded. Paths commute (+x then +y = +y
  // then +x) and come back (+x then -x = the start), so only 1 + 4 + 8 distinct poses are
  // expanded; the generator runs once per pose.
  GridGenerator gen(0.05, 1, false);
  const PlanResult r = plan_whole_tree(gen, 3);
  EXPECT_EQ(r.status, PlanStatus::kNoPlan) << r.message;
  EXPECT_EQ(r.expansions, 21);
  EXPECT_EQ(gen.calls, 13);
  EXPECT_EQ(r.reused, 8);
  EXPECT_EQ(r.generated, 21 * 4);  // reused successors still count as generated
}

TEST(Planner, ExpansionLimitGivesBestPartialPlan) {
  GridGenerator gen(0.05, 2, false);
  LabelScorer scorer;
  Fixture f(gen, scorer, make_pose({0.5, 0, 0.05}));
  const PlanResult r = f.planner->plan(f.problem, {});
  EXPECT_EQ(r.status, PlanStatus::kBudgetExhausted);
  EXPECT_EQ(r.expansions, 10);
  ASSERT_FALSE(r.steps.empty());
  // The first action heads for the goal (+x).
  EXPECT_GT(r.steps[0].predicted.translation().x(), 0.01);
}

// One p for moves towards +x (where the goals of these tests lie), another for every other move.
class TowardsXScorer : public Scorer {
 public:
  TowardsXScorer(double towards, double others) : towards_(towards), others_(others) {}
  std::string name() const override { return "towards-x"; }
  ScoreResult score(const PlanningState& s, const std::vector<Action>& actions) override {
    ScoreResult r;
    for (const Action& a : actions)
      r.p.push_back(a.subgoal.translation().x() > s.pose.translation().x() + 1e-9 ? towards_
                                                                                  : others_);
    return r;
  }

 private:
  double towards_, others_;
};

// p 0.5 for moves towards the goal, 0.7 for every other move.
struct TowardsGoalIsRiskier : TowardsXScorer {
  TowardsGoalIsRiskier() : TowardsXScorer(0.5, 0.7) {}
};

// One expansion on the one-contact grid, the goal 30 cm along +x.
struct OneExpansionTowardsX {
  GridGenerator gen{0.05, 1, false};
  Fixture f;
  PlannerOptions options;
  explicit OneExpansionTowardsX(Scorer& scorer) : f(gen, scorer, make_pose({0.3, 0, 0.05})) {
    options.max_expansions = 1;
  }
  PlanResult plan() { return f.planner->plan(f.problem, options); }
};

// One expansion, goal 30 cm along +x, the move towards it less likely to succeed (0.5) than
// the others (0.7). The reference's penalty of 1 for failure outweighs 10 cm of distance, so it
// commits to a move that does not approach the goal; stay-put (a failure leaves the object
// where it was) takes the move towards the goal.
TEST(Planner, StayPutFailureCostPrefersProgressOverLikelihood) {
  TowardsGoalIsRiskier scorer;
  OneExpansionTowardsX t(scorer);
  const PlanResult reference = t.plan();
  ASSERT_EQ(reference.status, PlanStatus::kBudgetExhausted) << reference.message;
  ASSERT_EQ(reference.steps.size(), 1u);
  EXPECT_LT(reference.steps[0].predicted.translation().x(), 1e-9);
  t.options.failure_cost = FailureCost::kStayPut;
  const PlanResult stay = t.plan();
  ASSERT_EQ(stay.status, PlanStatus::kBudgetExhausted) << stay.message;
  ASSERT_EQ(stay.steps.size(), 1u);
  EXPECT_NEAR(stay.steps[0].predicted.translation().x(), 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(stay.steps[0].p, 0.5);
}

// The same with the reference's cost and a smaller failure penalty (0.1 instead of 1): 10 cm of
// distance now outweigh the 0.2 of probability, and the move towards the goal is taken.
TEST(Planner, SmallerFailurePenaltyPrefersProgressOverLikelihood) {
  TowardsGoalIsRiskier scorer;
  OneExpansionTowardsX t(scorer);
  t.options.failure_penalty = 0.1;
  const PlanResult r = t.plan();
  ASSERT_EQ(r.status, PlanStatus::kBudgetExhausted) << r.message;
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_NEAR(r.steps[0].predicted.translation().x(), 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(r.steps[0].p, 0.5);
}

// Far from the goal (2 m, so D > 1 everywhere) the reference's charge of 1 for a failure is
// less than any success leaves to do, so the least likely move is the cheapest: it takes a
// p = 0.1 side step over the p = 0.9 step towards the goal. stay-floor charges a failure at
// least the distance still to go from where it leaves the object, and takes the likely step.
TEST(Planner, StayFloorFailureCostTakesTheLikelyStepFarFromTheGoal) {
  GridGenerator gen(0.05, 1, false);
  TowardsXScorer scorer(0.9, 0.1);
  Fixture f(gen, scorer, make_pose({2.0, 0, 0.05}));
  PlannerOptions o;
  o.max_expansions = 1;
  const PlanResult reference = f.planner->plan(f.problem, o);
  ASSERT_EQ(reference.steps.size(), 1u) << reference.message;
  EXPECT_DOUBLE_EQ(reference.steps[0].p, 0.1);
  o.failure_cost = FailureCost::kStayFloor;
  const PlanResult floor = f.planner->plan(f.problem, o);
  ASSERT_EQ(floor.steps.size(), 1u) << floor.message;
  EXPECT_DOUBLE_EQ(floor.steps[0].p, 0.9);
  EXPECT_NEAR(floor.steps[0].predicted.translation().x(), 0.05, 1e-9);
}

// Near the goal (30 cm: D < 1) stay-floor is the reference's charge: the same choice.
TEST(Planner, StayFloorFailureCostIsTheReferenceNearTheGoal) {
  TowardsGoalIsRiskier scorer;
  OneExpansionTowardsX t(scorer);
  const PlanResult reference = t.plan();
  t.options.failure_cost = FailureCost::kStayFloor;
  const PlanResult floor = t.plan();
  ASSERT_EQ(reference.steps.size(), 1u) << reference.message;
  ASSERT_EQ(floor.steps.size(), 1u) << floor.message;
  EXPECT_DOUBLE_EQ(floor.steps[0].p, reference.steps[0].p);
  EXPECT_TRUE(floor.steps[0].predicted.isApprox(reference.steps[0].predicted));
}

// The same p for every action.
class ConstantScorer : public Scorer {
 public:
  explicit ConstantScorer(double p) : p_(p) {}
  std::string name() const override { return "constant"; }
  ScoreResult score(const PlanningState&, const std::vector<Action>& actions) override {
    return {true, "", std::vector<double>(actions.size(), p_)};
  }

 private:
  double p_;
};

// RTA*: one expansion towards a goal 30 cm along +x. Without memory the +x move wins (f = 0.05 +
// 0.25) and the start is worth the second-best f, a sideways move's 0.05 + |(0.3, 0.05)|. When
// the loop remembers that the state 5 cm along +x cost 1.0 to go on from, a sideways move wins.
TEST(Planner, RememberedCostToGoSteersAwayFromAStateLeftBefore) {
  ConstantScorer scorer(1.0);
  OneExpansionTowardsX t(scorer);
  const PlanResult fresh = t.plan();
  ASSERT_EQ(fresh.steps.size(), 1u) << fresh.message;
  EXPECT_NEAR(fresh.steps[0].predicted.translation().x(), 0.05, 1e-9);
  EXPECT_EQ(fresh.remembered, 0);
  ASSERT_TRUE(fresh.start_value);
  EXPECT_NEAR(*fresh.start_value, 0.05 + std::hypot(0.3, 0.05), 1e-9);

  CostToGoMemory visited(t.f.problem.start.primitive);
  visited.raise(make_pose({0.05, 0, 0.05}), 1.0);
  t.f.problem.visited = &visited;
  const PlanResult steered = t.plan();
  ASSERT_EQ(steered.steps.size(), 1u) << steered.message;
  EXPECT_NEAR(steered.steps[0].predicted.translation().x(), 0, 1e-9);
  EXPECT_NEAR(std::abs(steered.steps[0].predicted.translation().y()), 0.05, 1e-9);
  EXPECT_EQ(steered.remembered, 1);
}

// A remembered value below the heuristic's distance changes nothing (values are lower bounds on
// what is left, the larger one counts).
TEST(Planner, RememberedCostToGoBelowTheDistanceIsIgnored) {
  ConstantScorer scorer(1.0);
  OneExpansionTowardsX t(scorer);
  CostToGoMemory visited(t.f.problem.start.primitive);
  visited.raise(make_pose({0.05, 0, 0.05}), 0.1);  // D to the goal is 0.25
  t.f.problem.visited = &visited;
  const PlanResult r = t.plan();
  ASSERT_EQ(r.steps.size(), 1u) << r.message;
  EXPECT_NEAR(r.steps[0].predicted.translation().x(), 0.05, 1e-9);
  EXPECT_EQ(r.remembered, 0);
}

// LSS-LRTA*: two expansions towards a goal 30 cm along +x, every action at p = 0.5. The +x
// child is expanded second; it is worth its best successor's d + h, the next +x move's
// 0.05 + 0.5 * 0.20 + 0.5 * 1 = 0.65, well above its distance of 0.25 to the goal. The start is
// not among the values (its own RTA* rule, start_value, covers it).
TEST(Planner, ExpandedNodesAreWorthTheirBestSuccessor) {
  ConstantScorer scorer(0.5);
  OneExpansionTowardsX t(scorer);
  t.options.max_expansions = 2;
  const PlanResult r = t.plan();
  ASSERT_EQ(r.status, PlanStatus::kBudgetExhausted) << r.message;
  ASSERT_EQ(r.expanded_values.size(), 1u);
  EXPECT_NEAR(r.expanded_values[0].first.translation().x(), 0.05, 1e-9);
  EXPECT_NEAR(r.expanded_values[0].second, 0.05 + 0.5 * 0.20 + 0.5, 1e-9);
  // A third expansion below it propagates: the chain's values never fall under their distance.
  t.options.max_expansions = 10;
  const PlanResult deeper = t.plan();
  for (const auto& [pose, value] : deeper.expanded_values)
    EXPECT_GE(value, t.f.problem.goal.distance(pose) - 1e-12);
}

// A goal on another face, 20 cm along +x: from the upright start only slides (p = 0.2) and a
// certain topple onto the goal's face 10 cm to the side; from that face a certain move to the
// goal. The reference's heuristic prices the slides' failures at 1, less than the topple's
// detour, and spends three expansions on slides; one unit per topple still to do sends the
// search through the topple to the goal.
class ToppleOrSlide : public ActionGenerator {
 public:
  std::vector<Action> generate(const PlanningState& s, const Pose& goal,
                               const SkillMask&) const override {
    std::vector<Action> out;
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(-0.05, 0, 0),
                                     Eigen::Vector3d(0, 0.05, 0), Eigen::Vector3d(0, -0.05, 0)})
      out.push_back(move_action(s.pose, d, "slide"));
    if (std::abs(s.pose.linear().col(2).z()) > 0.5) {
      Action a = move_action(s.pose, Eigen::Vector3d::Zero(), "topple");
      a.subgoal = make_pose(s.pose.translation() + Eigen::Vector3d(0, 0.1, -0.025), goal.linear());
      a.hfvc.subgoal = a.subgoal;
      out.push_back(a);
    } else {
      out.push_back(move_action(s.pose, goal.translation() - s.pose.translation(), "direct"));
      out.back().subgoal.linear() = goal.linear();
      out.back().hfvc.subgoal = out.back().subgoal;
    }
    return out;
  }
};

class SlidesAreUnlikely : public Scorer {
 public:
  std::string name() const override { return "slides-are-unlikely"; }
  ScoreResult score(const PlanningState&, const std::vector<Action>& actions) override {
    ScoreResult r;
    for (const Action& a : actions) r.p.push_back(a.label == "slide" ? 0.2 : 1.0);
    return r;
  }
};

TEST(Planner, StablePosePenaltyTakesTheToppleTheGoalNeeds) {
  ToppleOrSlide gen;
  SlidesAreUnlikely scorer;
  const Pose goal = make_pose(Eigen::Vector3d(0.2, 0, 0.025),
                              Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix());
  Fixture f(gen, scorer, goal);
  EXPECT_EQ(f.problem.goal.stable_pose_changes(f.problem.start.pose), 1);
  EXPECT_EQ(f.problem.goal.stable_pose_changes(goal), 0);
  PlannerOptions o;
  o.max_expansions = 3;
  o.stable_pose_penalty = 0;
  const PlanResult reference = f.planner->plan(f.problem, o);
  ASSERT_EQ(reference.status, PlanStatus::kBudgetExhausted) << reference.message;
  EXPECT_EQ(reference.steps[0].action.label, "slide");
  o.stable_pose_penalty = 1;
  const PlanResult penalised = f.planner->plan(f.problem, o);
  ASSERT_EQ(penalised.status, PlanStatus::kFound) << penalised.message;
  ASSERT_EQ(penalised.steps.size(), 2u);
  EXPECT_EQ(penalised.steps[0].action.label, "topple");
  EXPECT_EQ(penalised.steps[1].action.label, "direct");
}

// A box upside down rests on an equivalent face (its z- and z+ are the same shape); a cylinder
// standing on either cap too; a lying one is one topple from standing.
TEST(GoalTest, StablePoseChangesRespectSymmetries) {
  const Eigen::Matrix3d flip = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Matrix3d lie = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).matrix();
  const Pose upright = make_pose({0, 0, 0.05});
  const GoalTest box{Primitive::cuboid(0.04, 0.06, 0.1), upright};
  EXPECT_EQ(box.stable_pose_changes(make_pose({0.1, 0, 0.05}, flip)), 0);
  EXPECT_EQ(box.stable_pose_changes(make_pose({0.1, 0, 0.03}, lie)), 1);
  const GoalTest can{Primitive::cylinder(0.03, 0.1), upright};
  EXPECT_EQ(can.stable_pose_changes(make_pose({0, 0, 0.05}, flip)), 0);
  EXPECT_EQ(can.stable_pose_changes(make_pose({0, 0, 0.03}, lie)), 1);
  EXPECT_EQ(can.stable_pose_changes(
                make_pose({0, 0, 0.05}, Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).matrix())),
            0);
}

// contact-0 parameters get p = 0 from the label scorer. With one contact per subgoal they are
// the only actions: below PlannerOptions::min_probability they are no successors, so nothing is
// planned; with the floor at 0 (the reference) the search goes on through them.
TEST(Planner, HopelessActionsAreNoSuccessors) {
  GridGenerator gen(0.05, 1, false);
  LabelScorer scorer;
  Fixture f(gen, scorer, make_pose({0.1, 0, 0.05}));
  PlannerOptions stop;
  stop.keep_unlikely_when_nothing_else = false;
  const PlanResult floor = f.planner->plan(f.problem, stop);
  EXPECT_EQ(floor.status, PlanStatus::kNoPlan) << floor.message;
  EXPECT_TRUE(floor.steps.empty());
  EXPECT_EQ(floor.unlikely, 4);
  PlannerOptions o;
  o.min_probability = 0;
  const PlanResult all = f.planner->plan(f.problem, o);
  EXPECT_EQ(all.unlikely, 0);
  EXPECT_FALSE(all.steps.empty()) << all.message;
}

// Every start action below the floor: the run would end with nothing tried (as it does with
// keep_unlikely_when_nothing_else off, HopelessActionsAreNoSuccessors). By default the start
// keeps them (and says so); deeper nodes still apply the floor, so the tree ends after one step
// and the planner commits to its best node.
TEST(Planner, AStartWithOnlyUnlikelyActionsKeepsThem) {
  GridGenerator gen(0.05, 1, false);
  LabelScorer scorer;  // contact-0: p = 0
  Fixture f(gen, scorer, make_pose({0.1, 0, 0.05}));
  const PlannerOptions o;
  const PlanResult r = f.planner->plan(f.problem, o);
  EXPECT_TRUE(r.start_below_floor);
  EXPECT_EQ(r.status, PlanStatus::kDepthLimited) << r.message;  // nothing beyond: tried anyway
  ASSERT_EQ(r.steps.size(), 1u) << r.message;
  EXPECT_NEAR(r.steps[0].predicted.translation().x(), 0.05, 1e-9);
  EXPECT_EQ(r.steps[0].p, 0.0);
  EXPECT_GT(r.unlikely, 0);  // the children's children
  // One likely action at the start: the floor applies there as usual.
  GridGenerator gen2(0.05, 2, false);  // contact-1: p = 0.9
  Fixture f2(gen2, scorer, make_pose({0.1, 0, 0.05}));
  const PlanResult likely = f2.planner->plan(f2.problem, o);
  EXPECT_FALSE(likely.start_below_floor);
  ASSERT_FALSE(likely.steps.empty()) << likely.message;
  EXPECT_DOUBLE_EQ(likely.steps[0].p, 0.9);
}

TEST(Planner, FailureCostNamesRoundTrip) {
  for (const FailureCost c : kFailureCosts) {
    FailureCost back =
        c == FailureCost::kReference ? FailureCost::kStayPut : FailureCost::kReference;
    ASSERT_TRUE(parse_failure_cost(to_string(c), &back));
    EXPECT_EQ(back, c);
  }
  FailureCost unchanged = FailureCost::kStayPut;
  EXPECT_FALSE(parse_failure_cost("optimistic", &unchanged));
  EXPECT_EQ(unchanged, FailureCost::kStayPut);
}

TEST(Planner, TimeBudgetIsRespected) {
  GridGenerator gen(0.05, 2, false);
  LabelScorer scorer(0.05);  // 50 ms per scoring call
  Fixture f(gen, scorer, make_pose({0.5, 0, 0.05}));
  PlannerOptions o;
  o.budget_s = 0.2;
  o.max_expansions = 1000;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = f.planner->plan(f.problem, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, PlanStatus::kBudgetExhausted);
  // Each expansion scores once, and a scoring call takes at least 50 ms however loaded the
  // machine: within 0.2 s at most 4 calls start before the deadline, plus the one it overran.
  EXPECT_GE(r.expansions, 2);
  EXPECT_LE(r.expansions, 5);
  // The 1000 expansions allowed would take >= 50 s; a shared machine may add to the 0.25 s
  // (budget plus one call) that a quiet one takes, hence the margin.
  EXPECT_LT(wall, 1.0);
}

// The label scorer's p, as an expensive scorer would give them (scored after pruning, like
// est-primitive), recording how many actions it was asked to score; "direct" gets `direct_p`.
class ExpensiveLabelScorer : public Scorer {
 public:
  explicit ExpensiveLabelScorer(double direct_p) : direct_p_(direct_p) {}
  std::string name() const override { return "expensive-label"; }
  bool score_after_pruning() const override { return true; }
  ScoreResult score(const PlanningState& state, const std::vector<Action>& actions) override {
    ScoreResult r = LabelScorer().score(state, actions);
    for (size_t i = 0; i < actions.size(); ++i) {
      if (actions[i].label == "direct") r.p[i] = direct_p_;
      ++scored;
    }
    return r;
  }
  long scored = 0;

 private:
  double direct_p_;
};

PlanResult plan_expensive(ExpensiveLabelScorer& scorer, bool goal_first) {
  GridGenerator gen(0.05, 3, true);
  Fixture f(gen, scorer, make_pose({0.12, -0.07, 0.05}));
  PlannerOptions o;
  o.goal_successors_first = goal_first;
  return f.planner->plan(f.problem, o);
}

// An expensive scorer's survivors that reach the goal are scored first; when one is a
// successor the search ends there, so the four grid moves are never scored, and the plan is
// the one scoring everything gives.
TEST(Planner, AGoalSuccessorEndsTheExpansionBeforeTheRestIsScored) {
  ExpensiveLabelScorer all(0.8), goal_first(0.8);
  const PlanResult every = plan_expensive(all, false);
  const PlanResult r = plan_expensive(goal_first, true);
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  ASSERT_EQ(every.status, PlanStatus::kFound) << every.message;
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].action.label, every.steps[0].action.label);
  EXPECT_EQ(r.steps[0].action.label, "direct");
  EXPECT_DOUBLE_EQ(r.steps[0].p, 0.8);
  EXPECT_EQ(all.scored, 5);  // one survivor per subgoal: 4 grid moves + direct
  EXPECT_EQ(goal_first.scored, 1);
  EXPECT_EQ(r.unscored, 4);
  EXPECT_EQ(every.unscored, 0);
}

// A goal survivor below the probability floor is no successor: the rest is scored after all
// and the search goes on exactly as when everything is scored at once.
TEST(Planner, AnUnlikelyGoalSurvivorLetsTheRestBeScored) {
  ExpensiveLabelScorer all(0.01), goal_first(0.01);
  const PlanResult every = plan_expensive(all, false);
  const PlanResult r = plan_expensive(goal_first, true);
  EXPECT_EQ(goal_first.scored, all.scored);
  EXPECT_EQ(r.unscored, 0);
  EXPECT_EQ(r.status, every.status);
  EXPECT_EQ(r.expansions, every.expansions);
  ASSERT_EQ(r.steps.size(), every.steps.size());
  for (size_t i = 0; i < r.steps.size(); ++i)
    EXPECT_EQ(r.steps[i].action.label, every.steps[i].action.label);
  EXPECT_GT(r.unlikely, 0);  // the direct move, dropped at the floor
}

TEST(Planner, StartAtTheGoalNeedsNoAction) {
  GridGenerator gen(0.05, 1, false);
  LabelScorer scorer;
  // 1 cm and 180 deg about z away: within tolerance thanks to the box's symmetry.
  Pose goal = make_pose({0.01, 0, 0.05},
                        Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  Fixture f(gen, scorer, goal);
  const PlanResult r = f.planner->plan(f.problem, {});
  EXPECT_EQ(r.status, PlanStatus::kFound);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(gen.calls, 0);
}

}  // namespace
}  // namespace shelfplan
