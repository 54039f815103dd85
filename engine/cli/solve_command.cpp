// `shelfplan solve TASK.yaml`: the main job. Runs the most complete pipeline that exists and
// says plainly which stages are not built yet.
#include <cstdio>
#include <iostream>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/task_problem.h"

namespace shelfplan::cli {
namespace {

struct Stage {
  const char* name;
  bool built;
  const char* what;
};

// Stages of DESIGN.md's data flow; flipped to built as each lands.
const Stage kStages[] = {
    {"load", true, "problem file read and validated, start/goal poses computed"},
    {"simulate", false, "Bullet world with the Franka (sim/)"},
    {"perceive", false, "virtual depth cameras + primitive fit (geometry/perception)"},
    {"skills", false, "HFVC and pick-and-place parameter generation (engine/skills)"},
    {"precondition", false, "learned precondition model (optim/precondition)"},
    {"plan", false, "RTA*-like search over skills (engine/planner)"},
    {"execute", false, "HFVC synthesis + torque control of the first action, replan"},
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
    nlohmann::json stages = nlohmann::json::array();
    for (const Stage& s : kStages) {
      std::printf("  %-13s %-15s %s\n", s.name, s.built ? "done" : "NOT BUILT YET", s.what);
      stages.push_back({{"name", s.name}, {"built", s.built}, {"description", s.what}});
    }
    std::printf("\nresult    not solved: the planner is not built yet\n");
    if (!common.json_path.empty()) {
      write_json_file(common.json_path, {{"task", task.name},
                                         {"status", "not_solved"},
                                         {"message", "the planner is not built yet"},
                                         {"start", pose_to_json(task.start)},
                                         {"goal", pose_to_json(task.goal)},
                                         {"start_goal_distance", dist},
                                         {"stages", stages}});
    }
    return kExitTaskFailed;
  }

 private:
  std::string path_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(SolveCommand, "solve", "Plan and execute a task problem")

}  // namespace shelfplan::cli
