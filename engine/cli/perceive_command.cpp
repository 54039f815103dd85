// `shelfplan perceive TASK.yaml`: renders the task's start scene with the virtual depth
// cameras, runs perception on the fused cloud and reports the estimate and its errors against
// the ground truth. The logic lives in geometry/ (perception_eval.h); this file parses and
// prints.
#include <cstdio>

#include "engine/cli/command.h"
#include "engine/cli/option_checks.h"
#include "engine/cli/output.h"
#include "engine/planner/perceive_state.h"
#include "engine/task_problem.h"
#include "geometry/image_io.h"
#include "geometry/input_error.h"
#include "geometry/perception_eval.h"

namespace shelfplan::cli {
namespace {

nlohmann::json vec_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

class PerceiveCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("task", path_, "Task problem file (problems/tasks/*.yaml)")->required();
    app.add_option("--noise", noise_,
                   "Depth noise sigma in metres (default: the task's perception_noise; 0 = "
                   "no noise and no dropout)")
        ->check(number_in(0, kMaxDepthNoiseSigma));
    add_output_file(app, "--ply", ply_path_, "Write the fused cloud coloured by estimated segment");
    add_output_directory(
        app, "--png", png_dir_,
        "Write depth_<camera>.png, truth_<camera>.png and segments_<camera>.png here");
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    const TaskProblem task = load_task_problem(path_);
    const double sigma = noise_ >= 0 ? noise_ : task.perception_noise;
    const uint64_t seed = common.seed_given ? common.seed : task.seed;
    progress.line("rendering " + task.name + " with 3 cameras, noise " + std::to_string(sigma) +
                  " m");
    const Primitive& truth = task.object.primitive;
    const Observation obs = observe_task(task, task.start, seed, sigma);
    progress.line("perceiving " + std::to_string(obs.cloud.size()) + " points");
    const PerceptionResult r = perceive(obs.cloud);
    const bool ok = r.status == PerceptionStatus::kOk;
    PerceptionErrors e;
    if (ok) e = evaluate_perception(truth, task.start, r, obs.cloud);

    std::printf("task        %s\n", task.name.c_str());
    std::printf("scene       %s shelf, %s (%s), %zu points from %zu cameras, noise %.4f m\n",
                task.shelf.type.c_str(), task.object.name.c_str(), to_string(truth.type),
                obs.cloud.size(), obs.images.size(), sigma);
    std::printf("status      %s%s%s\n", to_string(r.status), r.message.empty() ? "" : ": ",
                r.message.c_str());
    std::printf("planes     ");
    for (const auto& p : r.planes) std::printf(" %s", p.plane.name.c_str());
    std::printf("\n");
    if (ok) {
      std::printf("estimate    %s %.1f x %.1f x %.1f mm  %s\n", to_string(r.primitive.type),
                  1000 * r.primitive.size.x(), 1000 * r.primitive.size.y(),
                  1000 * r.primitive.size.z(), format_pose(r.pose).c_str());
      std::printf("truth       %s %.1f x %.1f x %.1f mm  %s\n", to_string(truth.type),
                  1000 * truth.size.x(), 1000 * truth.size.y(), 1000 * truth.size.z(),
                  format_pose(task.start).c_str());
      std::printf(
          "errors      type %s, position %.2f mm, rotation %.2f deg (symmetry-aware), "
          "dimensions %+.2f %+.2f %+.2f mm, ADD-S %.2f mm\n",
          e.type_correct ? "right" : "WRONG", e.position_mm, e.rotation_deg, e.dimension_mm.x(),
          e.dimension_mm.y(), e.dimension_mm.z(), e.add_s_mm);
      std::printf("segments    object IoU %.3f, label accuracy %.3f\n", e.object_iou,
                  e.label_accuracy);
      std::printf("fits        cuboid rms %.2f mm (%s), cylinder rms %.2f mm (%s)\n",
                  1000 * r.cuboid.trimmed_rms, r.cuboid.initialisation.c_str(),
                  1000 * r.cylinder.trimmed_rms, r.cylinder.initialisation.c_str());
    }
    std::printf("time        render %.1f ms, perceive %.1f ms (segment %.1f, fit %.1f)\n",
                1000 * obs.render_time_s, 1000 * r.total_time_s, 1000 * r.segment_time_s,
                1000 * r.fit_time_s);

    if (!ply_path_.empty()) {
      const WriteStatus w = write_ply(ply_path_, obs.cloud.points, r.labels, &obs.cloud.truth);
      if (!w.ok) throw InputError(ply_path_, 0, 0, "--ply", w.message);
      progress.line("wrote " + ply_path_);
    }
    if (!png_dir_.empty()) {
      ensure_output_directory(png_dir_, "--png");
      const auto segments = cloud_labels_to_images(obs.images, r.labels);
      for (size_t i = 0; i < obs.images.size(); ++i) {
        const DepthImage& img = obs.images[i];
        const std::string base = png_dir_ + "/", name = img.camera.name + ".png";
        for (const WriteStatus& w :
             {write_depth_png(base + "depth_" + name, img),
              write_label_png(base + "truth_" + name, img.width(), img.height(), img.label),
              write_label_png(base + "segments_" + name, img.width(), img.height(), segments[i])})
          if (!w.ok) throw InputError(png_dir_, 0, 0, "--png", w.message);
      }
      progress.line("wrote depth, truth and segment PNGs to " + png_dir_);
    }
    if (!common.json_path.empty()) {
      nlohmann::json planes = nlohmann::json::array();
      for (const auto& p : r.planes)
        planes.push_back({{"name", p.plane.name},
                          {"normal", vec_json(p.plane.normal)},
                          {"offset", p.plane.offset},
                          {"inliers", p.inliers},
                          {"coverage", p.coverage},
                          {"rms", p.rms}});
      nlohmann::json j = {{"task", task.name},
                          {"status", to_string(r.status)},
                          {"message", r.message},
                          {"noise_sigma", sigma},
                          {"seed", seed},
                          {"points", obs.cloud.size()},
                          {"planes", planes},
                          {"truth",
                           {{"type", to_string(truth.type)},
                            {"size", vec_json(truth.size)},
                            {"pose", pose_to_json(task.start)}}},
                          {"render_time_s", obs.render_time_s},
                          {"perceive_time_s", r.total_time_s}};
      if (ok) {
        j["estimate"] = {{"type", to_string(r.primitive.type)},
                         {"size", vec_json(r.primitive.size)},
                         {"pose", pose_to_json(r.pose)}};
        j["errors"] = {{"type_correct", e.type_correct},
                       {"position_mm", e.position_mm},
                       {"rotation_deg", e.rotation_deg},
                       {"dimension_mm", vec_json(e.dimension_mm)},
                       {"add_s_mm", e.add_s_mm},
                       {"object_iou", e.object_iou},
                       {"label_accuracy", e.label_accuracy}};
      }
      write_json_file(common.json_path, j);
    }
    return ok ? kExitOk : kExitTaskFailed;
  }

 private:
  std::string path_, ply_path_, png_dir_;
  double noise_ = -1;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(PerceiveCommand, "perceive",
                           "Render a task's start scene and estimate the object from depth")

}  // namespace shelfplan::cli
