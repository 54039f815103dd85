// `shelfplan reach TASK.yaml [--png DIR] [--json OUT] [--resolution M] [--base X,Y,Z]`: the
// fraction of the shelf floor where the arm can make front, top and side HFVC contacts and
// grasps with the task's object (sim/reach_map.h), and a heat map per kind (gnuplot, pngcairo).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/task_problem.h"
#include "engine/task_world.h"
#include "geometry/input_error.h"
#include "sim/reach_map.h"

namespace shelfplan::cli {
namespace {

// One PNG per kind: green reachable, red not, grey where the object does not fit. Seen from
// the opening: the shelf's left (+y) on the left, the back wall at the top.
std::string plot_kind(const ReachMap& map, ReachKind kind, const std::string& dir,
                      const std::string& title) {
  namespace fs = std::filesystem;
  const int k = static_cast<int>(kind);
  const std::string name = std::string("reach_") + to_string(kind);
  const fs::path data = fs::path(dir) / (name + ".dat");
  const fs::path script = fs::path(dir) / (name + ".gp");
  const fs::path png = fs::path(dir) / (name + ".png");
  {
    std::ofstream d(data);
    for (int j = 0; j < map.ny; ++j) {
      for (int i = 0; i < map.nx; ++i) {
        const ReachCell& c = map.cells[static_cast<size_t>(j * map.nx + i)];
        d << c.xy.y() << " " << c.xy.x() << " " << (c.fits ? (c.reachable[k] ? 1 : 0) : -1) << "\n";
      }
      d << "\n";
    }
  }
  char frac[64];
  std::snprintf(frac, sizeof frac, "%.0f %%", 100 * map.fraction(kind));
  std::ofstream g(script);
  g << "set terminal pngcairo size 640,480 font 'sans,11'\n"
    << "set output '" << png.string() << ".tmp'\n"
    << "set title '" << title << ": " << to_string(kind) << " on " << frac
    << " of the cells (grey: object does not fit)' noenhanced\n"
    << "set xlabel 'y (m, left of the opening)'\nset ylabel 'x (m, into the shelf)'\n"
    << "set xrange [] reverse\nset size ratio -1\nunset colorbox\n"
    << "set palette defined (-1 '#bbbbbb', 0 '#d62728', 1 '#2ca02c')\nset cbrange [-1:1]\n"
    << "plot '" << data.string() << "' using 1:2:3 with image notitle\n";
  g.close();
  const std::string cmd = "gnuplot '" + script.string() + "' 2>&1";
  std::error_code ec;
  // The image appears under its own name only when complete; nothing else is left behind.
  const auto cleanup = [&] {
    fs::remove(data, ec);
    fs::remove(script, ec);
    fs::remove(png.string() + ".tmp", ec);
  };
  if (std::system(cmd.c_str()) != 0) {
    cleanup();
    return "gnuplot failed on " + script.string();
  }
  fs::rename(png.string() + ".tmp", png, ec);
  const std::string why = ec ? "cannot write " + png.string() + ": " + ec.message() : "";
  cleanup();
  if (!why.empty()) return why;
  return "";
}

class ReachCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("task", path_, "Task problem file (shelf, object and its start orientation)")
        ->required();
    add_output_directory(app, "--png", png_, "Directory for the heat maps (reach_front.png, ...)");
    app.add_option("--resolution", resolution_, "Cell size on the floor (m)")
        ->check(CLI::Range(0.005, 0.5));
    app.add_option("--base", base_, "Robot base position x,y,z in the shelf frame (m)")
        ->expected(3)
        ->delimiter(',');
    app.add_option("--base-yaw-deg", base_yaw_deg_, "Robot base yaw (deg)");
  }

  int run(const CommonOptions& common) override {
    TaskProblem task = load_task_problem(path_);
    if (base_.size() == 3) task.robot.base_position = {base_[0], base_[1], base_[2]};
    if (base_yaw_deg_) task.robot.base_yaw = *base_yaw_deg_ * M_PI / 180;
    const WorldSpec spec = task_world_spec(task);
    ReachOptions ro;
    ro.resolution = resolution_;
    const Progress progress(common.quiet);
    const ReachMap map =
        compute_reach_map(spec.robot_base, spec.shelf, spec.object, spec.object_pose,
                          SkillOptions{}, ro, [&](int k, int n) {
                            progress.step(static_cast<size_t>(k), static_cast<size_t>(n), "cells");
                          });
    progress.done();
    const Eigen::Vector3d b = task.robot.base_position;
    std::printf("task           %s (%s, %s)\n", task.name.c_str(), task.object.name.c_str(),
                task.shelf.type.c_str());
    std::printf("robot base     (%.3f, %.3f, %.3f) m, yaw %.1f deg\n", b.x(), b.y(), b.z(),
                task.robot.base_yaw * 180 / M_PI);
    std::printf("grid           %d x %d cells of %.3f m, object fits in %d\n", map.nx, map.ny,
                resolution_, map.fitting);
    std::printf("%-8s %10s %9s\n", "kind", "reachable", "fraction");
    nlohmann::json kinds = nlohmann::json::object();
    for (int k = 0; k < kNumReachKinds; ++k) {
      const ReachKind kind = static_cast<ReachKind>(k);
      std::printf("%-8s %5d/%-4d %8.1f%%\n", to_string(kind), map.reachable[k], map.fitting,
                  100 * map.fraction(kind));
      kinds[to_string(kind)] = {{"reachable", map.reachable[k]}, {"fraction", map.fraction(kind)}};
    }
    std::printf("time           %.1f s CPU (%.1f ms per cell)\n", map.seconds,
                map.fitting ? 1e3 * map.seconds / map.fitting : 0.0);
    if (!png_.empty()) {
      ensure_output_directory(png_, "--png");
      for (int k = 0; k < kNumReachKinds; ++k) {
        const std::string err = plot_kind(map, static_cast<ReachKind>(k), png_, task.name);
        if (!err.empty()) throw InputError(png_, 0, 0, "--png", err);
      }
      std::printf("heat maps      %s/reach_{front,top,side,grasp}.png\n", png_.c_str());
    }
    if (!common.json_path.empty()) {
      nlohmann::json cells = nlohmann::json::array();
      for (const ReachCell& c : map.cells) {
        nlohmann::json r = nlohmann::json::array();
        for (int k = 0; k < kNumReachKinds; ++k) r.push_back(c.reachable[k]);
        cells.push_back({{"x", c.xy.x()}, {"y", c.xy.y()}, {"fits", c.fits}, {"reachable", r}});
      }
      write_json_file(common.json_path, {{"task", task.name},
                                         {"robot_base", {b.x(), b.y(), b.z()}},
                                         {"robot_base_yaw_rad", task.robot.base_yaw},
                                         {"resolution_m", resolution_},
                                         {"nx", map.nx},
                                         {"ny", map.ny},
                                         {"fitting", map.fitting},
                                         {"kinds", kinds},
                                         {"kind_order", {"front", "top", "side", "grasp"}},
                                         {"cells", cells},
                                         {"cpu_s", map.seconds}});
    }
    return kExitOk;
  }

 private:
  std::string path_, png_;
  double resolution_ = 0.04;
  std::vector<double> base_;
  std::optional<double> base_yaw_deg_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(ReachCommand, "reach",
                           "Reachable fraction of the shelf floor per contact kind and grasps")

}  // namespace shelfplan::cli
