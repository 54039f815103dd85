// `shelfplan params TASK.yaml [--skill hfvc|pick-place|all] [--json OUT] [--png DIR]`: perceives
// the task's start scene (as `solve` and `perceive` do), generates the skill parameters from
// the perceived primitive (engine/skills) and prints their counts by type and by filter reason.
// --json writes the parameter file `execute --params OUT --param K` runs (docs/skills.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/planner/goal_frame.h"
#include "engine/planner/perceive_state.h"
#include "engine/skills/parameter_file.h"
#include "engine/skills/parameter_render.h"
#include "engine/skills/skill_parameter.h"
#include "engine/task_problem.h"
#include "engine/task_world.h"
#include "geometry/input_error.h"
#include "geometry/perception_eval.h"
#include "geometry/symmetry.h"

namespace shelfplan::cli {
namespace {

class ParamsCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("task", path_, "Task problem file (its start scene is perceived)")->required();
    app.add_option("--skill", skill_, "hfvc, pick-place or all")
        ->check(CLI::IsMember({"hfvc", "pick-place", "all"}));
    add_output_directory(app, "--png", png_,
                         "Directory for hfvc_contacts.png, hfvc_subgoals.png, pick_place.png");
    app.add_option("--noise", noise_, "Depth noise sigma in metres (default: the task's)")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--goal", goal_,
                 "Add the task's goal as a pick-and-place placement, as the planner does, and "
                 "report what became of it");
    app.add_option("--repeat", repeat_, "Generate this many times and report the median time")
        ->check(CLI::Range(1, 1000));
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    const TaskProblem task = load_task_problem(path_);
    const double sigma = noise_ >= 0 ? noise_ : task.perception_noise;
    const uint64_t seed = common.seed_given ? common.seed : task.seed;
    progress.line("perceiving " + task.name + " (3 cameras, noise " + std::to_string(sigma) +
                  " m)");
    const Observation obs = observe_task(task, task.start, seed, sigma);
    const PerceptionResult perceived = perceive(obs.cloud);
    std::printf("task        %s\n", task.name.c_str());
    if (perceived.status != PerceptionStatus::kOk) {
      std::printf("perception  %s: %s\n", to_string(perceived.status), perceived.message.c_str());
      return kExitTaskFailed;
    }
    std::printf("perceived   %s %.1f x %.1f x %.1f mm  %s\n", to_string(perceived.primitive.type),
                1e3 * perceived.primitive.size.x(), 1e3 * perceived.primitive.size.y(),
                1e3 * perceived.primitive.size.z(), format_pose(perceived.pose).c_str());

    SkillContext ctx;
    ctx.primitive = perceived.primitive;
    ctx.object_pose = perceived.pose;
    ctx.shelf = task.shelf;
    ctx.robot_base = robot_base_pose(task.robot);
    ctx.object_mass = task.object.mass;
    ParameterOptions options;
    options.skills = skill_ == "hfvc"         ? SkillSelection::kHfvc
                     : skill_ == "pick-place" ? SkillSelection::kPickPlace
                                              : SkillSelection::kAll;
    if (goal_)  // as the planner's successor function sees it (skill_action_generator.cpp)
      options.pick_place.extra_placements = {nearest_equivalent_pose(
          perceived.primitive, perceived.pose,
          goal_in_perceived_frame(task.object.primitive, task.goal, perceived.primitive))};
    progress.line(std::string("generating ") + to_string(options.skills) + " parameters");
    ParameterSet set;
    std::vector<double> wall, cpu;
    for (int k = 0; k < repeat_; ++k) {
      set = generate_parameters(ctx, options);
      wall.push_back(set.time_s);
      cpu.push_back(set.cpu_time_s);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    print(set, wall[wall.size() / 2], cpu[cpu.size() / 2]);
    if (goal_ && options.skills != SkillSelection::kHfvc) print_goal_placement(set);
    if (!png_.empty()) {
      ensure_output_directory(png_, "--png");
      const ParameterImages images = write_parameter_images(ctx, set, png_);
      if (!images.status.ok) throw InputError(png_, 0, 0, "--png", images.status.message);
      for (const std::string& f : images.files) std::printf("image       %s\n", f.c_str());
    }
    if (!common.json_path.empty())
      write_json_file(common.json_path, parameter_file_json(set, ctx, task.name));
    if (set.status == ParameterStatus::kBadContext) {
      std::printf("status      %s: %s\n", to_string(set.status), set.message.c_str());
      return kExitTaskFailed;
    }
    return set.parameters.empty() ? kExitTaskFailed : kExitOk;
  }

 private:
  void print(const ParameterSet& set, double median_wall, double median_cpu) const {
    std::printf("status      %s  %s\n", to_string(set.status), set.message.c_str());
    std::printf("hfvc        %d parameters = %d of %d subgoals x %d of %d contact points\n",
                set.count(SkillKind::kHfvc), set.hfvc_subgoals_kept, set.hfvc_subgoal_candidates,
                set.contacts_kept, set.contact_candidates);
    std::printf(
        "pick-place  %d parameters: %d of %d placements, grasps %d of %d feasible at the pick\n",
        set.count(SkillKind::kPickPlace), set.placements_kept, set.placement_candidates,
        set.grasps_kept, set.grasp_candidates);
    std::printf("by type    ");
    for (const auto& [t, n] : set.by_type) std::printf(" %s %d", to_string(t), n);
    std::printf("\nfiltered   ");
    if (set.filtered.empty()) std::printf(" none");
    for (const auto& [r, n] : set.filtered)
      std::printf(" %s %d %s(s)", to_string(r), n, unit_of(r));
    std::printf(
        "\ntime        %.1f ms per call, %.1f ms CPU%s (last call: hfvc %.1f, pick-place %.1f ms "
        "wall; %d IK problems)\n",
        1e3 * median_wall, 1e3 * median_cpu, repeat_ > 1 ? " (medians)" : "", 1e3 * set.hfvc_time_s,
        1e3 * set.pick_place_time_s, set.ik_calls);
  }

  // The goal is the generator's extra placement "extra0": kept with its grasps, or the reason
  // it was dropped.
  static void print_goal_placement(const ParameterSet& set) {
    int grasps = 0;
    for (const SkillParameter& p : set.parameters)
      if (p.kind == SkillKind::kPickPlace && p.label.find(" extra0 ") != std::string::npos)
        ++grasps;
    if (grasps > 0) {
      std::printf("goal        placement kept with %d grasp(s)\n", grasps);
      return;
    }
    for (const RejectedPose& r : set.rejected_poses)
      if (r.kind == SkillKind::kPickPlace && r.label == "extra0") {
        std::printf("goal        placement dropped: %s\n", to_string(r.reason));
        return;
      }
    std::printf(
        "goal        placement not considered (no pick-and-place generation: see status)\n");
  }

  std::string path_, skill_ = "all", png_;
  double noise_ = -1;
  int repeat_ = 1;
  bool goal_ = false;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(ParamsCommand, "params",
                           "Generate skill parameters from the perceived start scene")

}  // namespace shelfplan::cli
