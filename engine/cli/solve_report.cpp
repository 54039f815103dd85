#include "engine/cli/solve_report.h"

#include <cstdio>

#include "engine/cli/output.h"
#include "engine/task_world.h"
#include "geometry/image_io.h"
#include "sim/frame_renderer.h"
#include "sim/world.h"

namespace shelfplan::cli {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string join_tags(const std::vector<std::string>& tags) {
  std::string s;
  for (const std::string& t : tags) s += (s.empty() ? "" : ", ") + t;
  return s;
}

nlohmann::json faults_json(const Outcome& o) {
  nlohmann::json j = nlohmann::json::array();
  for (Fault f : o.faults) j.push_back(to_string(f));
  return j;
}

}  // namespace

void print_task_header(const TaskProblem& task, const std::string& method) {
  std::printf("task      %s\n", task.name.c_str());
  if (!task.description.empty()) std::printf("          %s\n", task.description.c_str());
  if (!task.tags.empty()) std::printf("tags      %s\n", join_tags(task.tags).c_str());
  std::printf("shelf     %s, inner %.3f x %.3f x %.3f m\n", task.shelf.type.c_str(),
              task.shelf.depth(), task.shelf.width(), task.shelf.height());
  std::printf("object    %s (%s %.3f x %.3f x %.3f m, %.3f kg)\n", task.object.name.c_str(),
              to_string(task.object.primitive.type), task.object.primitive.size.x(),
              task.object.primitive.size.y(), task.object.primitive.size.z(), task.object.mass);
  std::printf("start     %s  [%s]\n", format_pose(task.start).c_str(),
              task.start_placement.stable_pose.c_str());
  std::printf("goal      %s  [%s]\n", format_pose(task.goal).c_str(),
              task.goal_placement.stable_pose.c_str());
  const PoseError e = symmetric_pose_error(task.object.primitive, task.start, task.goal);
  std::printf("distance  %.1f mm, %.1f deg (symmetry-aware); goal tolerance %.1f mm, %.1f deg\n",
              1e3 * e.position, e.rotation * kDeg, 1e3 * task.planner.goal_position_tolerance,
              task.planner.goal_rotation_tolerance * kDeg);
  std::printf("method    %s\n\n", method.c_str());
  std::fflush(stdout);
}

void print_solve_summary(const TaskProblem& task, const SolveResult& r) {
  (void)task;
  int k = 0;
  for (const ActionRecord& a : r.actions) {
    std::printf("action %d  %-10s %-18s p=%.2f  %-11s %s  reached %s%s\n", ++k,
                to_string(a.action.kind), to_string(a.action.type), a.p,
                to_string(a.outcome.status),
                a.outcome.preconditions_satisfied ? "preconditions ok " : "preconditions NOT",
                format_pose(a.outcome.reached_pose).c_str(),
                a.executed() ? "" : "  (refused before moving)");
  }
  std::printf("\nresult    %s: %s\n", r.success ? "solved" : "not solved", r.message.c_str());
  std::printf("final     %s\n", format_pose(r.final_pose).c_str());
  std::printf("error     %.1f mm, %.1f deg (symmetry-aware)\n", 1e3 * r.final_error.position,
              r.final_error.rotation * kDeg);
  std::printf(
      "actions   %d executed, %d refused before moving, %zu planning calls, plan time %.2f s, "
      "total %.1f s\n",
      r.plan_length, r.unexecuted, r.plans.size(), r.plan_time_s, r.total_time_s);
}

nlohmann::json solve_json(const TaskProblem& task, const std::string& method,
                          const SolveResult& r) {
  nlohmann::json plans = nlohmann::json::array(), actions = nlohmann::json::array();
  for (const PlanRecord& p : r.plans)
    plans.push_back({{"round", p.round},
                     {"status", to_string(p.status)},
                     {"message", p.message},
                     {"expansions", p.expansions},
                     {"parameters_generated", p.generated},
                     {"successors_kept", p.kept},
                     {"already_tried_excluded", p.excluded},
                     {"remembered_cost_to_go", p.remembered},
                     {"unscored_after_goal", p.unscored},
                     {"length", p.length},
                     {"best_p", p.best_p},
                     {"first_p", p.first_p},
                     {"time_s", p.time_s},
                     {"perception_position_error_mm", p.perception_position_error_mm},
                     {"perception_rotation_error_deg", p.perception_rotation_error_deg}});
  for (const ActionRecord& a : r.actions)
    actions.push_back({{"round", a.round},
                       {"skill", to_string(a.action.kind)},
                       {"type", to_string(a.action.type)},
                       {"predicted_p", a.p},
                       {"outcome", to_string(a.outcome.status)},
                       {"executed", a.executed()},
                       {"preconditions_satisfied", a.outcome.preconditions_satisfied},
                       {"faults", faults_json(a.outcome)},
                       {"message", a.outcome.message},
                       {"subgoal", pose_to_json(a.action.subgoal)},
                       {"before", pose_to_json(a.before)},
                       {"reached", pose_to_json(a.outcome.reached_pose)},
                       {"add_to_subgoal_m", a.outcome.add_to_subgoal},
                       {"sim_time_s", a.outcome.sim_time_s},
                       {"wall_time_s", a.outcome.wall_time_s}});
  return {
      {"task", task.name},
      {"file", task.file},
      {"description", task.description},
      {"tags", task.tags},
      {"method", method},
      {"success", r.success},
      {"status", to_string(r.status)},
      {"message", r.message},
      {"plan_time_s", r.plan_time_s},
      {"total_time_s", r.total_time_s},
      {"plan_length", r.plan_length},
      {"unexecuted_attempts", r.unexecuted},
      {"final_error",
       {{"position_m", r.final_error.position}, {"rotation_deg", r.final_error.rotation * kDeg}}},
      {"goal_tolerance",
       {{"position_m", task.planner.goal_position_tolerance},
        {"rotation_deg", task.planner.goal_rotation_tolerance * kDeg}}},
      {"start", pose_to_json(task.start)},
      {"goal", pose_to_json(task.goal)},
      {"final_pose", pose_to_json(r.final_pose)},
      {"plans", plans},
      {"actions", actions}};
}

std::string write_plan_pngs(const TaskProblem& task, const SolveResult& r,
                            const std::string& directory) {
  const WorldSpec spec = task_world_spec(task);
  World world(spec);
  FrameOptions fo;
  const std::vector<Camera> cameras = default_frame_cameras(
      spec.shelf, 0.5 * (task.start.translation() + task.goal.translation()), fo.width, fo.height);
  std::vector<FrameImage> panels;
  std::vector<std::string> names;
  LogRow row = log_row_of(world, "start");
  panels.push_back(render_frame(spec, world.model(), row, &task.goal, cameras, fo));
  names.push_back("00_start.png");
  int k = 0;
  for (const ActionRecord& a : r.actions) {
    ++k;
    if (!a.log.rows.empty()) row = a.log.rows[a.log.rows.size() * 3 / 5];
    row.object = a.log.rows.empty() ? a.outcome.reached_pose : row.object;
    panels.push_back(render_frame(spec, world.model(), row, &a.action.subgoal, cameras, fo));
    char name[96];
    std::snprintf(name, sizeof name, "%02d_%s_%s.png", k, to_string(a.action.kind),
                  to_string(a.action.type));
    names.push_back(name);
    if (!a.log.rows.empty()) row = a.log.rows.back();
  }
  row.object = r.final_pose;
  panels.push_back(render_frame(spec, world.model(), row, &task.goal, cameras, fo));
  names.push_back("99_reached.png");
  std::vector<uint8_t> all;
  int width = panels[0].width, height = 0;
  for (size_t i = 0; i < panels.size(); ++i) {
    const WriteStatus s =
        write_rgb_png(directory + "/" + names[i], panels[i].width, panels[i].height, panels[i].rgb);
    if (!s.ok) return s.message;
    if (panels[i].width != width) continue;
    all.insert(all.end(), panels[i].rgb.begin(), panels[i].rgb.end());
    height += panels[i].height;
  }
  const WriteStatus s = write_rgb_png(directory + "/plan.png", width, height, all);
  return s.ok ? "" : s.message;
}

}  // namespace shelfplan::cli
