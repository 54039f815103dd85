// `shelfplan execute TASK --skill hfvc|pick-place --param K --params FILE`: runs one skill
// parameter in the Bullet world built from the task's start state and prints the outcome
// (docs/sim.md). Both skills write the same JSON keys; each adds a few of its own.
#include <cstdio>
#include <optional>

#include "engine/cli/command.h"
#include "engine/cli/option_checks.h"
#include "engine/cli/output.h"
#include "engine/task_problem.h"
#include "engine/task_world.h"
#include "geometry/input_error.h"
#include "sim/frame_renderer.h"
#include "sim/hfvc_skill.h"
#include "sim/pick_place_skill.h"
#include "sim/skill_parameters.h"

namespace shelfplan::cli {
namespace {

class ExecuteCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("task", path_, "Task problem file (its start state is simulated)")->required();
    app.add_option("--skill", skill_,
                   "hfvc or pick-place (optional for a file written by `shelfplan params`, "
                   "whose records name their skill)")
        ->check(CLI::IsMember({"hfvc", "pick-place"}));
    app.add_option("--param", index_, "Index of the parameter in --params")
        ->required()
        ->check(integer_in(0, 1000000000));
    app.add_option("--params", params_,
                   "Skill parameter file (docs/sim.md), or the JSON `shelfplan params --json` "
                   "writes (docs/skills.md)")
        ->required();
    add_output_file(app, "--log", log_, "CSV time series of poses, forces, torques");
    add_output_directory(
        app, "--png", png_,
        "Directory for PNG frames (frame_00000.png, ...: two shaded views, subgoal "
        "outline, contact force)");
    app.add_option("--png-period", png_period_, "Simulated seconds between PNG frames")
        ->check(number_in(0.01, 10.0));
    app.add_option("--noise-position", noise_p_, "Pose-estimate noise std (m)")
        ->check(number_in(0, kMaxPoseNoisePosition));
    app.add_option("--noise-rotation", noise_r_, "Pose-estimate noise std (rad)")
        ->check(number_in(0, kMaxPoseNoiseRotation));
    app.add_option("--synthesis-period", period_, "Control steps per HFVC re-synthesis (>= 1)")
        ->check(integer_in(1, 100000));
    app.add_flag("--teleport-transit", teleport_,
                 "Set the arm at the end of its planned entry line instead of simulating the "
                 "move there (as the est-primitive scorer does)");
    app.add_flag("--teleport-carry", teleport_carry_,
                 "Pick-and-place: set arm and held object at the end of the transfer instead of "
                 "simulating the carry (as the est-primitive scorer does)");
    app.add_option("--topple-follow-fraction", topple_follow_,
                   "Topples: the hand follows and is checked over this fraction of the turn "
                   "(1: the whole turn; docs/sim.md, topples)")
        ->check(number_in(0.05, 1.0))
        ->capture_default_str();
    app.add_option("--topple-rotation-stiffness", topple_stiffness_,
                   "Topples: the Cartesian controller's rotational stiffness in N m/rad "
                   "(300: the reference's, as for every other HFVC skill)")
        ->check(number_in(1.0, 1000.0))
        ->capture_default_str();
  }

  int run(const CommonOptions& common) override {
    const TaskProblem task = load_task_problem(path_);
    const WorldSpec spec = task_world_spec(task);
    SkillOptions options;
    if (!common.solver.empty()) options.hfvc.solver = common.solver;
    options.pose_noise_position = noise_p_;
    options.pose_noise_rotation = noise_r_;
    options.noise_seed = common.seed_given ? common.seed : task.seed;
    options.synthesis_period = period_;
    options.teleport_transit = teleport_;
    options.teleport_carry = teleport_carry_;
    options.topple_follow_fraction = topple_follow_;
    options.topple_rotation_stiffness = topple_stiffness_;
    // --log records every step (the HFVC command and wrenches per step); frames need every 10th.
    options.log_period = !log_.empty() ? 1 : png_.empty() ? 0 : 10;
    World world(spec);
    ExecutionLog log;
    Outcome out;
    std::string label;
    nlohmann::json extra = nlohmann::json::object();
    // A generated file (`shelfplan params --json`): one list, each record names its skill and
    // is rebased from the perceived object frame onto the simulated start pose.
    std::optional<GeneratedParameter> generated;
    if (is_generated_parameter_file(params_)) {
      const std::vector<GeneratedParameter> all = load_generated_parameters(params_, task.start);
      check_index(all.size());
      generated = all[static_cast<size_t>(index_)];
      const std::string skill = generated->skill == "hfvc" ? "hfvc" : "pick-place";
      if (!skill_.empty() && skill_ != skill)
        throw InputError(
            params_, 0, 0, "--skill",
            "parameter " + std::to_string(index_) + " is a " + skill + " parameter, not " + skill_);
      skill_ = skill;
      extra["parameter_type"] = generated->type;
      extra["subgoal_index"] = generated->subgoal_index;
    } else if (skill_.empty()) {
      throw InputError(params_, 0, 0, "--skill",
                       "required for a hand-written parameter file (hfvc or pick-place)");
    }
    if (skill_ == "hfvc") {
      const std::vector<HfvcParameter> params =
          generated ? std::vector<HfvcParameter>{generated->hfvc}
                    : load_hfvc_parameters(params_, task.start, spec.object.primitive, spec.shelf);
      const size_t k = generated ? 0 : static_cast<size_t>(index_);
      if (!generated) check_index(params.size());
      label = params[k].label;
      Progress(common.quiet).line("executing " + label);
      out = execute_hfvc(world, params[k], options, &log);
      extra["hfvc_solver"] = options.hfvc.solver;
    } else {
      PickPlaceOptions pp;
      pp.grasps.max_width = options.max_grasp_width;
      const std::vector<PickPlaceParameter> params =
          generated
              ? std::vector<PickPlaceParameter>{generated->pick_place}
              : load_pick_place_parameters(params_, spec.object.primitive, spec.shelf, pp.grasps);
      const size_t k = generated ? 0 : static_cast<size_t>(index_);
      if (!generated) check_index(params.size());
      label = params[k].label;
      Progress(common.quiet).line("executing " + label);
      PickPlaceReport report;
      out = execute_pick_place(world, params[k], options, pp, &log, &report);
      extra["hfvc_solver"] = nullptr;  // the hfvc path's keys, all of them
      extra["grasp"] = report.grasp ? nlohmann::json(report.grasp->label) : nlohmann::json();
      extra["grasps_tried"] = report.grasps_tried;
      extra["grip_width_m"] = report.grip_width;
      extra["joint_space_transfer"] = report.joint_space_transfer;
      std::printf("grasp          %s (%d tried), grip %.1f mm%s\n",
                  report.grasp ? report.grasp->label.c_str() : "none", report.grasps_tried,
                  1e3 * report.grip_width,
                  report.joint_space_transfer ? ", carried along a joint-space line" : "");
    }
    std::printf("skill          %s  %s\n", skill_.c_str(), label.c_str());
    std::printf("status         %s  %s\n", to_string(out.status), out.message.c_str());
    std::printf("start          %s\n", format_pose(out.start_pose).c_str());
    std::printf("subgoal        %s\n", format_pose(out.subgoal).c_str());
    std::printf("reached        %s\n", format_pose(out.reached_pose).c_str());
    std::printf("ADD            %.4f m to the subgoal (start: %.4f m)   up axis %.1f deg\n",
                out.add_to_subgoal, out.add_start_to_subgoal, out.up_axis_angle * 180 / M_PI);
    std::printf("read at rest   after %.2f s%s (object %.1f mm/s, %.1f deg/s)\n", out.settle_time_s,
                out.settle_capped ? ", CAP REACHED: still moving" : "", 1e3 * out.final_speed,
                out.final_angular_speed * 180 / M_PI);
    std::string faults;
    nlohmann::json jf = nlohmann::json::array();
    for (Fault f : out.faults) {
      faults += std::string(faults.empty() ? "" : ", ") + to_string(f);
      jf.push_back(to_string(f));
    }
    std::printf("faults         %s\n", faults.empty() ? "none" : faults.c_str());
    std::printf("preconditions  %s\n", out.preconditions_satisfied ? "satisfied" : "not satisfied");
    std::printf(
        "time           %.2f s simulated, %.2f s wall, %.2f s CPU, %ld syntheses (%ld failed, "
        "%.1f us each)\n",
        out.sim_time_s, out.wall_time_s, out.cpu_time_s, out.syntheses, out.synthesis_failures,
        out.syntheses ? 1e6 * out.synthesis_time_s / out.syntheses : 0.0);
    if (!log_.empty()) write_text_file(log_, log.to_csv(), "--log");
    if (!png_.empty()) {
      ensure_output_directory(png_, "--png");
      if (log.rows.empty()) log.rows.push_back(log_row_of(world, "end"));  // e.g. no approach
      FrameOptions frames;
      frames.period_s = png_period_;
      const FrameWriteResult fr =
          write_execution_frames(spec, world.model(), log, &out.subgoal, png_, frames);
      if (!fr.status.ok) throw InputError(png_, 0, 0, "--png", fr.status.message);
      std::printf("frames         %zu PNGs in %s\n", fr.files.size(), png_.c_str());
    }
    if (!common.json_path.empty()) {
      nlohmann::json j = {{"skill", skill_},
                          {"label", label},
                          {"status", to_string(out.status)},
                          {"message", out.message},
                          {"preconditions_satisfied", out.preconditions_satisfied},
                          {"reached_pose", pose_to_json(out.reached_pose)},
                          {"start_pose", pose_to_json(out.start_pose)},
                          {"subgoal", pose_to_json(out.subgoal)},
                          {"add_to_subgoal_m", out.add_to_subgoal},
                          {"add_start_to_subgoal_m", out.add_start_to_subgoal},
                          {"settle_time_s", out.settle_time_s},
                          {"settle_capped", out.settle_capped},
                          {"final_speed_m_s", out.final_speed},
                          {"final_angular_speed_rad_s", out.final_angular_speed},
                          {"contact_time_s", out.contact_time_s},
                          {"established_time_s", out.established_time_s},
                          {"up_axis_angle_rad", out.up_axis_angle},
                          {"faults", jf},
                          {"sim_time_s", out.sim_time_s},
                          {"wall_time_s", out.wall_time_s},
                          {"cpu_time_s", out.cpu_time_s},
                          {"syntheses", out.syntheses},
                          {"synthesis_failures", out.synthesis_failures},
                          {"synthesis_time_s", out.synthesis_time_s}};
      j.update(extra);
      write_json_file(common.json_path, j, "--json");
    }
    return out.preconditions_satisfied ? kExitOk : kExitTaskFailed;
  }

 private:
  void check_index(size_t count) const {
    if (index_ < 0 || index_ >= static_cast<int>(count))
      throw InputError(
          params_, 0, 0, "--param",
          "index out of range (the file has " + std::to_string(count) + " parameters)");
  }

  std::string path_, skill_, params_, log_, png_;
  int index_ = 0, period_ = 1;
  double png_period_ = 0.05;
  bool teleport_ = false;
  bool teleport_carry_ = false;
  double noise_p_ = 0, noise_r_ = 0;
  // The skill's own defaults, so that the command follows them when they change.
  double topple_follow_ = SkillOptions{}.topple_follow_fraction;
  double topple_stiffness_ = SkillOptions{}.topple_rotation_stiffness;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(ExecuteCommand, "execute", "Execute one skill parameter in simulation")

}  // namespace shelfplan::cli
