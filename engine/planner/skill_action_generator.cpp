// engine/skills' generate_parameters() as the planner's successor function, plus goal-directed
// actions: the goal as an extra pick-and-place placement, and, when the goal is one HFVC step
// away (same stable pose, no farther than the object's own subgoal steps), the goal as an HFVC
// subgoal through every feasible contact. Without them the fixed subgoal grid would almost
// never land within the goal tolerance (1.5 cm, 10 deg).
#include "engine/planner/skill_action_generator.h"

#include <cstdio>
#include <set>

#include "engine/task_world.h"
#include "geometry/primitive.h"

namespace shelfplan {
namespace {

struct GoalStepLimits {
  double max_translation_factor = 1.5;      // x the object's largest world bounding-box extent
  double max_rotation = 35.0 * M_PI / 180;  // rad (the planar subgoals rotate by 30 deg)
};

class SkillActionGenerator : public ActionGenerator {
 public:
  explicit SkillActionGenerator(const TaskProblem& task)
      : shelf_(task.shelf), robot_base_(robot_base_pose(task.robot)), mass_(task.object.mass) {}

  std::vector<Action> generate(const PlanningState& state, const Pose& goal,
                               const SkillMask& skills) const override {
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
    ParameterSet set = generate_parameters(ctx, o);
    if (set.status != ParameterStatus::kOk) return {};
    std::vector<Action> out = std::move(set.parameters);
    if (skills.hfvc) add_goal_hfvc(ctx, goal, static_cast<int>(set.subgoals.size()), &out);
    return out;
  }

 private:
  void add_goal_hfvc(const SkillContext& ctx, const Pose& goal, int subgoal_index,
                     std::vector<Action>* out) const {
    if (changes_stable_pose(ctx.object_pose, goal, options_.types)) return;
    Eigen::Vector3d lo, hi;
    world_bounds(ctx.primitive, ctx.object_pose, &lo, &hi);
    const double step = limits_.max_translation_factor * (hi - lo).head<2>().maxCoeff();
    if ((goal.translation() - ctx.object_pose.translation()).norm() > step) return;
    if (rotation_angle(ctx.object_pose.linear().transpose() * goal.linear()) > limits_.max_rotation)
      return;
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
