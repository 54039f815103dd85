// engine/skills' generate_parameters() as the planner's successor function, plus goal-directed
// actions: the goal as an extra pick-and-place placement, and, when the goal is one HFVC step
// away (same stable pose, no farther than the object's own subgoal steps), the goal as an HFVC
// subgoal through every feasible contact. Without them the fixed subgoal grid would almost
// never land within the goal tolerance (1.5 cm, 10 deg). When the goal is farther, two HFVC
// subgoals head for it (GoalStepLimits): one step along the straight line to it, turning
// towards its yaw by at most a planar rotation, and the turn alone in place; the grid offers
// only axis-aligned steps, each with a turn of exactly 0 or 30 deg.
#include "engine/planner/skill_action_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "engine/skills/subgoals.h"
#include "engine/task_world.h"
#include "geometry/primitive.h"
#include "geometry/symmetry.h"

namespace shelfplan {
namespace {

struct GoalStepLimits {
  double max_translation_factor = 1.5;      // x the object's largest world bounding-box extent
  double max_rotation = 35.0 * M_PI / 180;  // rad (the planar subgoals rotate by 30 deg)
  // Steps towards a goal farther than that: at most the extent (the grid's step) and the
  // planar rotation; a turn in place only when the goal's yaw is more than `min_turn` away.
  double step_factor = 1.0;                  // x the largest world bounding-box extent
  double step_rotation = 30.0 * M_PI / 180;  // rad
  double min_turn = 10.0 * M_PI / 180;       // rad (the goal tolerance)
};

// The yaw (about world z) that turns `from` onto `goal`, already the equivalent nearest to it
// (generate() below); 0 for an upright cylinder.
double yaw_towards(const Primitive& primitive, const Pose& from, const Pose& goal) {
  if (is_upright_cylinder(primitive, from)) return 0;
  const Eigen::Matrix3d R = goal.linear() * from.linear().transpose();
  return std::atan2(R(1, 0), R(0, 0));
}

class SkillActionGenerator : public ActionGenerator {
 public:
  explicit SkillActionGenerator(const TaskProblem& task)
      : shelf_(task.shelf), robot_base_(robot_base_pose(task.robot)), mass_(task.object.mass) {}

  std::vector<Action> generate(const PlanningState& state, const Pose& goal_as_given,
                               const SkillMask& skills) const override {
    // The goal test compares shapes; the steps below compare frames (stable pose, rotation
    // left, the grasp's approach at the placement), so they get the goal's equivalent nearest
    // to the state: a box whose goal is written upside down needs no topple.
    const Pose goal = nearest_equivalent_pose(state.primitive, state.pose, goal_as_given);
    SkillContext ctx;
    ctx.primitive = state.primitive;
    ctx.object_pose = state.pose;
    ctx.shelf = shelf_;
    ctx.robot_base = robot_base_;
    ctx.object_mass = mass_;
    if (!skills.hfvc && !skills.pick_place) return {};
    // Only the method's skills are generated (only-pick-place spends nothing on HFVC).
    ParameterOptions o = options_;
    o.skills = !skills.hfvc         ? SkillSelection::kPickPlace
               : !skills.pick_place ? SkillSelection::kHfvc
                                    : SkillSelection::kAll;
    o.pick_place.extra_placements = {goal};
    if (skills.hfvc) o.hfvc.extra_subgoals = steps_towards(ctx, goal);
    ParameterSet set = generate_parameters(ctx, o);
    if (set.status != ParameterStatus::kOk) return {};
    std::vector<Action> out = std::move(set.parameters);
    if (skills.hfvc) add_goal_hfvc(ctx, goal, static_cast<int>(set.subgoals.size()), &out);
    return out;
  }

 private:
  // The object's largest horizontal world bounding-box extent: the grid's translation step.
  static double largest_extent(const SkillContext& ctx) {
    Eigen::Vector3d lo, hi;
    world_bounds(ctx.primitive, ctx.object_pose, &lo, &hi);
    return (hi - lo).head<2>().maxCoeff();
  }

  // Within one step of the goal (same stable pose): the goal itself, added by add_goal_hfvc.
  bool goal_one_step_away(const SkillContext& ctx, const Pose& goal) const {
    if (changes_stable_pose(ctx.object_pose, goal, options_.types)) return false;
    const double step = limits_.max_translation_factor * largest_extent(ctx);
    return (goal.translation() - ctx.object_pose.translation()).norm() <= step &&
           rotation_angle(ctx.object_pose.linear().transpose() * goal.linear()) <=
               limits_.max_rotation;
  }

  // HFVC subgoals towards a goal in the same stable pose that is more than one step away: a
  // straight step with a bounded turn, and the turn in place. Fitted into the shelf by the
  // generator like its own subgoals.
  std::vector<Pose> steps_towards(const SkillContext& ctx, const Pose& goal) const {
    const Pose& T = ctx.object_pose;
    if (changes_stable_pose(T, goal, options_.types) || goal_one_step_away(ctx, goal)) return {};
    const double reach = limits_.step_factor * largest_extent(ctx);
    Eigen::Vector3d d = goal.translation() - T.translation();
    d.z() = 0;
    if (d.norm() > reach) d *= reach / d.norm();
    const double yaw = std::clamp(yaw_towards(ctx.primitive, T, goal), -limits_.step_rotation,
                                  limits_.step_rotation);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
    std::vector<Pose> out;
    Pose step = T;
    step.translation() += d;
    step.linear() = turn * T.linear();
    out.push_back(step);
    if (std::abs(yaw) > limits_.min_turn) {
      Pose in_place = T;
      in_place.linear() = turn * T.linear();
      out.push_back(in_place);
    }
    return out;
  }

  void add_goal_hfvc(const SkillContext& ctx, const Pose& goal, int subgoal_index,
                     std::vector<Action>* out) const {
    if (!goal_one_step_away(ctx, goal)) return;
    std::set<int> contacts;
    const size_t n = out->size();
    for (size_t i = 0; i < n; ++i) {
      const Action& a = (*out)[i];
      if (a.kind != SkillKind::kHfvc || !contacts.insert(a.contact_index).second) continue;
      Action g = a;
      g.subgoal = goal;
      g.hfvc.subgoal = goal;
      g.subgoal_index = subgoal_index;
      g.type = hfvc_type(contact_side(a.normal_world, options_.types),
                         motion_kind(ctx.object_pose, goal, a.normal_world, options_.types));
      char buf[64];
      std::snprintf(buf, sizeof buf, "hfvc goal c%d", a.contact_index);
      g.label = buf;
      g.hfvc.label = buf;
      if (options_.hfvc.check_synthesis &&
          !check_hfvc_synthesis(ctx, g.hfvc, options_.hfvc.skill).ok())
        continue;
      out->push_back(std::move(g));
    }
  }

  Shelf shelf_;
  Pose robot_base_;
  double mass_ = 0;  // kg, the task's object (the HFVC synthesis check)
  ParameterOptions options_;
  GoalStepLimits limits_;
};

}  // namespace

std::unique_ptr<ActionGenerator> make_skill_action_generator(const TaskProblem& task) {
  return std::make_unique<SkillActionGenerator>(task);
}

}  // namespace shelfplan
