// The reference's planner (appendix C): best-first search like Real-time A*, greedier and
// faster. At most max_expansions nodes are expanded, none deeper than max_depth; each
// expansion generates every parameter, scores them in one batch, keeps one per subgoal pose
// (softmax sampling) and predicts where each leaves the object. Edge cost: D(parent, child)
// (d + 0.5 theta); heuristic: p * D(child, goal) + (1 - p) * 1, with p the incoming action's
// predicted probability (or, with FailureCost::kStayPut, (1 - p) * (D(parent, goal) + d), with
// kStayFloor (1 - p) * max(1, D(parent, goal)), 1 being PlannerOptions::failure_penalty),
// plus PlannerOptions::stable_pose_penalty per topple still to do on each branch. The
// search stops at the first expansion that generates a node passing the goal test, and returns
// the path to the one of them with the smallest f. When the expansions or the time run out
// first, the path to the best open node is returned (status budget_exhausted): the generated
// node with the smallest f: real-time search commits to its first action anyway. A search
// that expanded every node within the depth without reaching the goal returns the path to its
// best node too (status depth_limited), or with commit_when_depth_limited off ends no_plan,
// unless the start kept its actions below the probability floor (there is nothing else).
// An expensive scorer (one that scores after pruning) scores the survivors at the goal first
// and, when one of them is a successor, not the rest (PlannerOptions::goal_successors_first).
#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <map>
#include <queue>
#include <random>

#include "engine/planner/planner.h"
#include "engine/planner/subgoal_pruning.h"

namespace shelfplan {
namespace {

// What the heuristic's failure branch charges (FailureCost), before the stable-pose term.
double failure_charge(const PlannerOptions& o, double parent_to_goal, double step) {
  switch (o.failure_cost) {
    case FailureCost::kStayPut:
      return parent_to_goal + step;
    case FailureCost::kStayFloor:
      return std::max(o.failure_penalty, parent_to_goal);
    case FailureCost::kReference:
      break;
  }
  return o.failure_penalty;
}

using Clock = std::chrono::steady_clock;

struct Node {
  int parent = -1;
  int depth = 0;
  int first = -1;  // the root's successor this node descends from (itself at depth 1)
  PlanningState state;
  PlannedStep step;  // the incoming action (unused at the root)
  double g = 0;
  // The heuristic's parts, kept so that expanded nodes can be valued from their successors
  // afterwards (expanded_values): h = p * (to_go + after) + (1 - p) * if_failed, p the incoming
  // action's (1 at the root, whose h is its distance to the goal).
  double to_go = 0, after = 0, if_failed = 0;
  double h() const { return h_with(to_go); }
  // h with another distance to go (an expanded successor's own value in its place).
  double h_with(double go) const { return step.p * (go + after) + (1 - step.p) * if_failed; }
  double f() const { return g + h(); }
};

class RtaStarPlanner : public Planner {
 public:
  std::string name() const override { return "rta-star"; }

  PlanResult plan(const PlanningProblem& problem, const PlannerOptions& options) override {
    const Clock::time_point t0 = Clock::now();
    const Clock::time_point deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(options.budget_s));
    problem.scorer->set_deadline(deadline);
    std::mt19937_64 rng(options.seed);
    PlanResult result;
    nodes_.clear();
    successors_.clear();  // per planning call: the start's primitive and goal change
    Node root;
    root.state = problem.start;
    root.to_go = problem.goal.distance(problem.start.pose);
    nodes_.push_back(std::move(root));
    auto finish = [&](PlanStatus status, std::string message, int node) {
      result.start_value = start_value();
      result.expanded_values = expanded_values();
      result.status = status;
      result.message = std::move(message);
      if (node >= 0) result.steps = path_to(node);
      result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
      return result;
    };
    if (problem.goal.reached(problem.start.pose))
      return finish(PlanStatus::kFound, "the start passes the goal test", 0);

    auto worse = [this](int a, int b) { return nodes_[a].f() > nodes_[b].f(); };
    std::priority_queue<int, std::vector<int>, decltype(worse)> open(worse);
    open.push(0);
    while (!open.empty()) {
      if (result.expansions >= options.max_expansions)
        return finish(PlanStatus::kBudgetExhausted,
                      std::to_string(result.expansions) + " expansions, no path to the goal",
                      best_open(open));
      if (Clock::now() > deadline)
        return finish(PlanStatus::kBudgetExhausted,
                      "planning budget of " + std::to_string(options.budget_s) + " s used up",
                      best_open(open));
      const int id = open.top();
      open.pop();
      if (nodes_[id].depth >= options.max_depth) continue;
      ++result.expansions;
      std::string error;
      const std::vector<int> children = expand(problem, options, id, rng, &result, &error);
      if (!error.empty()) {
        const bool budget = Clock::now() > deadline;
        return finish(budget ? PlanStatus::kBudgetExhausted : PlanStatus::kError, error,
                      budget ? best_open(open) : -1);
      }
      if (const int c = best_at_goal(problem, children); c >= 0)
        return finish(PlanStatus::kFound,
                      "path to the goal of " + std::to_string(nodes_[c].depth) + " actions", c);
      for (int c : children) open.push(c);
    }
    if (nodes_.size() == 1)
      return finish(PlanStatus::kNoPlan, "no applicable action at the start", -1);
    const std::string exhausted = "every node within depth " + std::to_string(options.max_depth) +
                                  " expanded, none reaches the goal";
    // A start kept below the floor is there to be tried, whatever lies beyond it.
    if (!options.commit_when_depth_limited && !result.start_below_floor)
      return finish(PlanStatus::kNoPlan, exhausted, -1);
    return finish(PlanStatus::kDepthLimited, exhausted + "; path to the best node",
                  best_open(open));
  }

 private:
  std::vector<int> expand(const PlanningProblem& problem, const PlannerOptions& options, int id,
                          std::mt19937_64& rng, PlanResult* result, std::string* error) {
    const PlanningState state = nodes_[id].state;  // copy: nodes_ grows below
    // Different paths reach the same pose (pick-and-place placements sit on a fixed floor grid,
    // translations commute), and generating the successors costs most of a planning call: the
    // generator's answer depends only on the pose within one call, so it is kept per pose.
    const std::array<double, 12> key = pose_key(state.pose);
    auto cached = successors_.find(key);
    if (cached == successors_.end()) {
      std::vector<Action> generated =
          problem.generator->generate(state, problem.goal.goal, problem.skills);
      std::erase_if(generated, [&](const Action& a) { return !problem.skills.allows(a.kind); });
      cached = successors_.emplace(key, std::move(generated)).first;
    } else {
      ++result->reused;
    }
    std::vector<Action> actions = cached->second;
    result->generated += static_cast<long>(actions.size());
    if (id == 0 && !problem.tried_at_start.empty())
      result->excluded += static_cast<long>(std::erase_if(actions, [&](const Action& a) {
        const AttemptSignature s = attempt_signature(a, state.pose);
        for (const AttemptSignature& t : problem.tried_at_start)
          if (same_attempt(s, t)) return true;
        return false;
      }));
    if (actions.empty()) return {};
    std::vector<Action> kept;
    std::vector<double> p;
    std::vector<Pose> poses;
    if (problem.scorer->score_after_pruning()) {
      for (size_t i : prune_per_subgoal(actions, {}, options.softmax_temperature, rng))
        kept.push_back(actions[i]);
      // An expensive scorer may run out of time: the survivors closest to the goal first.
      std::stable_sort(kept.begin(), kept.end(), [&](const Action& a, const Action& b) {
        return problem.goal.distance(a.subgoal) < problem.goal.distance(b.subgoal);
      });
      if (!predict(problem, state, kept, &poses, error)) return {};
      if (!score_goal_first(problem, options, state, &kept, &poses, &p, result, error)) return {};
    } else {
      std::vector<double> all;
      if (!score(problem, state, actions, &all, result, error)) return {};
      for (size_t i : prune_per_subgoal(actions, all, options.softmax_temperature, rng)) {
        kept.push_back(actions[i]);
        p.push_back(all[i]);
      }
      if (!predict(problem, state, kept, &poses, error)) return {};
    }
    const double parent_to_goal = problem.goal.distance(state.pose);
    // Topples still to do; not computed when the term is off (the reference's heuristic).
    const double c = options.stable_pose_penalty;
    auto topples = [&](const Pose& pose) {
      return c > 0 ? problem.goal.stable_pose_changes(pose) : 0;
    };
    const int parent_topples = topples(state.pose);
    std::vector<int> children;
    auto motionless = [&](size_t i) { return is_motionless(options, state, poses[i]); };
    // The floor keeps hopeless actions out while there are others; at a start where it would
    // leave nothing, the run would end there, so the start keeps them after all (the option).
    double min_p = options.min_probability;
    if (id == 0 && options.keep_unlikely_when_nothing_else) {
      bool any = false;
      for (size_t i = 0; i < kept.size() && !any; ++i) any = p[i] >= min_p && !motionless(i);
      if (!any) min_p = 0;
      result->start_below_floor = !any;
    }
    for (size_t i = 0; i < kept.size(); ++i) {
      if (motionless(i)) {
        ++result->motionless;
        continue;
      }
      if (p[i] < min_p) {
        ++result->unlikely;
        continue;
      }
      Node child;
      child.parent = id;
      child.depth = nodes_[id].depth + 1;
      child.first = id == 0 ? static_cast<int>(nodes_.size()) : nodes_[id].first;
      child.state = moved_state(state, poses[i]);
      child.step = {kept[i], p[i], poses[i]};
      const double d = pose_distance(state.pose, poses[i]);
      child.g = nodes_[id].g + d;
      const double fail = failure_charge(options, parent_to_goal, d);
      child.to_go = distance_to_go(problem, poses[i], result);
      child.after = c * topples(poses[i]);
      child.if_failed = fail + c * parent_topples;
      if (id == 0) result->best_p = std::max(result->best_p, p[i]);
      children.push_back(static_cast<int>(nodes_.size()));
      nodes_.push_back(std::move(child));
    }
    result->kept += static_cast<long>(children.size());
    return children;
  }

  // D(pose, goal), or the cost-to-go remembered for that state when larger (RTA*).
  static double distance_to_go(const PlanningProblem& problem, const Pose& pose,
                               PlanResult* result) {
    const double d = problem.goal.distance(pose);
    if (!problem.visited) return d;
    const std::optional<double> v = problem.visited->lookup(pose);
    if (!v || *v <= d) return d;
    ++result->remembered;
    return *v;
  }

  // RTA*: each root successor is worth the smallest f generated below it; the start is worth
  // the second best of those (the best when there is only one).
  std::optional<double> start_value() const {
    std::map<int, double> best;  // root successor -> smallest f below it
    for (size_t n = 1; n < nodes_.size(); ++n) {
      const Node& node = nodes_[n];
      auto [it, fresh] = best.emplace(node.first, node.f());
      if (!fresh) it->second = std::min(it->second, node.f());
    }
    if (best.empty()) return std::nullopt;
    std::vector<double> v;
    for (const auto& [first, f] : best) v.push_back(f);
    std::sort(v.begin(), v.end());
    return v.size() > 1 ? v[1] : v[0];
  }

  // Learning over the local search space (LSS-LRTA*, Koenig & Sun 2009): every expanded node
  // other than the start is worth its best successor, d + h, with the successor's distance to
  // go replaced by its own value when it was expanded too. Children always come after their
  // parent in nodes_, so one backward sweep propagates values from the frontier up.
  std::vector<std::pair<Pose, double>> expanded_values() const {
    const double none = std::numeric_limits<double>::infinity();
    std::vector<double> v(nodes_.size(), none);
    for (size_t n = nodes_.size() - 1; n >= 1; --n) {
      const Node& c = nodes_[n];
      const Node& parent = nodes_[static_cast<size_t>(c.parent)];
      const double to_go = v[n] < none ? std::max(c.to_go, v[n]) : c.to_go;
      const double value = (c.g - parent.g) + c.h_with(to_go);
      double& vp = v[static_cast<size_t>(c.parent)];
      vp = std::min(vp, value);
    }
    std::vector<std::pair<Pose, double>> out;
    for (size_t n = 1; n < nodes_.size(); ++n)
      if (v[n] < none) out.emplace_back(nodes_[n].state.pose, v[n]);
    return out;
  }

  static bool is_motionless(const PlannerOptions& options, const PlanningState& state,
                            const Pose& pose) {
    return poses_within(state.pose, pose, options.min_motion, options.min_rotation);
  }

  static bool predict(const PlanningProblem& problem, const PlanningState& state,
                      const std::vector<Action>& actions, std::vector<Pose>* poses,
                      std::string* error) {
    TransitionResult t = problem.transition->predict(state, actions);
    if (!t.ok || t.poses.size() != actions.size()) {
      *error = t.ok ? "transition model " + problem.transition->name() + " returned " +
                          std::to_string(t.poses.size()) + " poses for " +
                          std::to_string(actions.size()) + " actions"
                    : t.message;
      return false;
    }
    *poses = std::move(t.poses);
    return true;
  }

  // PlannerOptions::goal_successors_first: the survivors whose predicted pose passes the goal
  // test are scored first; when one of them becomes a successor the expansion ends the search
  // (best_at_goal picks among those alone), so the others are dropped unscored. Otherwise the
  // others are scored too and every survivor keeps its place.
  static bool score_goal_first(const PlanningProblem& problem, const PlannerOptions& options,
                               const PlanningState& state, std::vector<Action>* kept,
                               std::vector<Pose>* poses, std::vector<double>* p, PlanResult* result,
                               std::string* error) {
    if (!options.goal_successors_first) return score(problem, state, *kept, p, result, error);
    std::vector<size_t> at_goal, rest;
    for (size_t i = 0; i < kept->size(); ++i) {
      const Pose& pose = (*poses)[i];
      const bool goal = problem.goal.reached(pose) && !is_motionless(options, state, pose);
      (goal ? at_goal : rest).push_back(i);
    }
    if (at_goal.empty() || rest.empty()) return score(problem, state, *kept, p, result, error);
    std::vector<double> p_goal, p_rest;
    if (!score(problem, state, subset(*kept, at_goal), &p_goal, result, error)) return false;
    if (std::any_of(p_goal.begin(), p_goal.end(),
                    [&](double v) { return v >= options.min_probability; })) {
      *kept = subset(*kept, at_goal);
      *poses = subset(*poses, at_goal);
      *p = std::move(p_goal);
      result->unscored += static_cast<long>(rest.size());
      return true;
    }
    if (!score(problem, state, subset(*kept, rest), &p_rest, result, error)) return false;
    p->assign(kept->size(), 0.0);
    for (size_t k = 0; k < at_goal.size(); ++k) (*p)[at_goal[k]] = p_goal[k];
    for (size_t k = 0; k < rest.size(); ++k) (*p)[rest[k]] = p_rest[k];
    return true;
  }

  template <class T>
  static std::vector<T> subset(const std::vector<T>& v, const std::vector<size_t>& indices) {
    std::vector<T> out;
    out.reserve(indices.size());
    for (size_t i : indices) out.push_back(v[i]);
    return out;
  }

  static bool score(const PlanningProblem& problem, const PlanningState& state,
                    const std::vector<Action>& actions, std::vector<double>* p, PlanResult* result,
                    std::string* error) {
    ScoreResult s = problem.scorer->score(state, actions);
    result->scored += static_cast<long>(actions.size());
    if (!s.ok || s.p.size() != actions.size()) {
      *error = s.ok ? "scorer " + problem.scorer->name() + " returned " +
                          std::to_string(s.p.size()) + " values for " +
                          std::to_string(actions.size()) + " actions"
                    : s.message;
      return false;
    }
    for (double& v : s.p) v = std::clamp(v, 0.0, 1.0);
    *p = std::move(s.p);
    return true;
  }

  // The search stops at the first expansion with a child at the goal; when several children
  // reach it (a slide and a pick-and-place to the goal, subgoals within the tolerance), the one
  // with the smallest f, not the first generated: with a learned scorer the first can be a
  // p = 0.02 slide next to a p = 1 pick-and-place. -1 when none reaches the goal.
  int best_at_goal(const PlanningProblem& problem, const std::vector<int>& children) const {
    int best = -1;
    for (int c : children)
      if (problem.goal.reached(nodes_[c].state.pose) &&
          (best < 0 || nodes_[c].f() < nodes_[best].f()))
        best = c;
    return best;
  }

  // The generated node (open or expanded, not the root) with the smallest f: where real-time
  // search commits when it has no path to the goal.
  template <class Queue>
  int best_open(const Queue&) const {
    int best = -1;
    for (int n = 1; n < static_cast<int>(nodes_.size()); ++n)
      if (best < 0 || nodes_[n].f() < nodes_[best].f()) best = n;
    return best;
  }

  std::vector<PlannedStep> path_to(int node) const {
    std::vector<PlannedStep> steps;
    for (int n = node; n > 0; n = nodes_[n].parent) steps.insert(steps.begin(), nodes_[n].step);
    return steps;
  }

  // Exact bits of the pose (rotation and translation): only an identical pose reuses.
  static std::array<double, 12> pose_key(const Pose& pose) {
    std::array<double, 12> k{};
    const Eigen::Matrix<double, 3, 4> m = pose.matrix().topRows<3>();
    for (int i = 0; i < 12; ++i) k[static_cast<size_t>(i)] = m.data()[i];
    return k;
  }

  std::vector<Node> nodes_;
  std::map<std::array<double, 12>, std::vector<Action>> successors_;
};

}  // namespace

std::unique_ptr<Planner> make_rta_star_planner() { return std::make_unique<RtaStarPlanner>(); }

}  // namespace shelfplan
