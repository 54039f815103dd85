// `shelfplan solve TASK.yaml`: the main job. Runs the most complete pipeline that exists and
// says plainly which stages are not built yet.
#include <cstdio>
#include <map>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/task_problem.h"
#include "engine/task_world.h"
#include "geometry/perception_eval.h"
#include "sim/skill_runner.h"

namespace shelfplan::cli {
namespace {

struct Stage {
  std::string name;
  std::string state;  // "done", "failed", "not built yet"
  std::string detail;
};

// Builds the Bullet world and lets it run 0.5 s with the arm holding its posture: the start
// placement must be at rest (the object does not slide or tip) before anything is planned.
Stage simulate_stage(const TaskProblem& task, nlohmann::json* out) {
  World world(task_world_spec(task));
  SkillOptions options;
  Outcome outcome;
  SkillRunner runner(world, options, &outcome, nullptr);
  const bool held = runner.hold(0.5);
  const Pose settled = world.object_pose();
  const double drift = (settled.translation() - task.start.translation()).norm();
  const double tilt = rotation_angle(settled.linear().transpose() * task.start.linear());
  (*out)["settle_drift_m"] = drift;
  (*out)["settle_rotation_rad"] = tilt;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d-dof Franka + shelf + object; after 0.5 s the object moved %.2f mm, %.2f deg",
                world.num_dofs(), 1000 * drift, tilt * 180 / M_PI);
  const bool ok = held && drift < 0.005 && tilt < 0.05;
  return {"simulate", ok ? "done" : "failed", ok ? buf : std::string(buf) + " (" + outcome.message + ")"};
}

// Renders the start scene with the three virtual cameras and fits the object primitive.
Stage perceive_stage(const TaskProblem& task, uint64_t seed, nlohmann::json* out) {
  DepthNoise noise;
  noise.sigma = task.perception_noise;
  if (noise.sigma <= 0) noise = DepthNoise::none();
  const Observation obs = observe_scene(task.shelf, task.object.primitive, task.start, noise, seed);
  const PerceptionResult r = perceive(obs.cloud);
  (*out)["status"] = to_string(r.status);
  if (r.status != PerceptionStatus::kOk) return {"perceive", "failed", r.message};
  const PerceptionErrors e = evaluate_perception(task.object.primitive, task.start, r, obs.cloud);
  (*out)["estimated_pose"] = pose_to_json(r.pose);
  (*out)["type"] = to_string(r.primitive.type);
  (*out)["position_error_mm"] = e.position_mm;
  (*out)["rotation_error_deg"] = e.rotation_deg;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%zu points; %s, position error %.1f mm, rotation error %.1f deg",
                obs.cloud.size(), to_string(r.primitive.type), e.position_mm, e.rotation_deg);
  return {"perceive", e.type_correct ? "done" : "failed", buf};
}

const std::map<std::string, std::string> kMissing = {
    {"skills", "HFVC and pick-and-place parameter generation (engine/skills)"},
    {"precondition", "learned precondition model (optim/precondition)"},
    {"plan", "RTA*-like search over skills (engine/planner)"},
    {"execute", "execute the plan's first action, perceive, replan"},
};

class SolveCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("task", path_, "Task problem file (problems/tasks/*.yaml)")->required();
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    progress.line("loading " + path_);
    const TaskProblem task = load_task_problem(path_);
    const double dist = pose_distance(task.start, task.goal);
    std::printf("task      %s\n", task.name.c_str());
    std::printf("shelf     %s, inner %.3f x %.3f x %.3f m\n", task.shelf.type.c_str(),
                task.shelf.depth(), task.shelf.width(), task.shelf.height());
    std::printf("object    %s (%s %.3f x %.3f x %.3f m, %.3f kg)\n", task.object.name.c_str(),
                to_string(task.object.primitive.type), task.object.primitive.size.x(),
                task.object.primitive.size.y(), task.object.primitive.size.z(), task.object.mass);
    std::printf("start     %s  [%s]\n", format_pose(task.start).c_str(),
                task.start_placement.stable_pose.c_str());
    std::printf("goal      %s  [%s]\n", format_pose(task.goal).c_str(),
                task.goal_placement.stable_pose.c_str());
    std::printf("distance  %.4f (m + 0.5 rad)\n\nstages:\n", dist);
    const uint64_t seed = common.seed_given ? common.seed : task.seed;
    nlohmann::json sim_json, perception_json;
    std::vector<Stage> stages = {{"load", "done", "problem file read and validated"}};
    progress.line("simulate: building the Bullet world");
    stages.push_back(simulate_stage(task, &sim_json));
    progress.line("perceive: rendering 3 depth cameras and fitting the object");
    stages.push_back(perceive_stage(task, seed, &perception_json));
    for (const char* missing : {"skills", "precondition", "plan", "execute"})
      stages.push_back({missing, "not built yet", kMissing.at(missing)});
    nlohmann::json stages_json = nlohmann::json::array();
    for (const Stage& s : stages) {
      std::printf("  %-13s %-14s %s\n", s.name.c_str(), s.state.c_str(), s.detail.c_str());
      stages_json.push_back({{"name", s.name}, {"state", s.state}, {"detail", s.detail}});
    }
    std::printf("\nresult    not solved: the planner is not built yet\n");
    if (!common.json_path.empty()) {
      write_json_file(common.json_path, {{"task", task.name},
                                         {"status", "not_solved"},
                                         {"message", "the planner is not built yet"},
                                         {"start", pose_to_json(task.start)},
                                         {"goal", pose_to_json(task.goal)},
                                         {"start_goal_distance", dist},
                                         {"stages", stages_json},
                                         {"simulation", sim_json},
                                         {"perception", perception_json}});
    }
    return kExitTaskFailed;
  }

 private:
  std::string path_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(SolveCommand, "solve", "Plan and execute a task problem")

}  // namespace shelfplan::cli
