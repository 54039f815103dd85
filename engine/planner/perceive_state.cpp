#include "engine/planner/perceive_state.h"

#include <chrono>

namespace shelfplan {

Observation observe_task(const TaskProblem& task, const Pose& true_pose, uint64_t seed,
                         double sigma) {
  DepthNoise noise;
  noise.sigma = sigma >= 0 ? sigma : task.perception_noise;
  if (noise.sigma <= 0) noise = DepthNoise::none();
  return observe_scene(task.shelf, task.object.primitive, true_pose, noise, seed);
}

PerceivedState perceive_state(const TaskProblem& task, const Pose& true_pose, uint64_t seed,
                              const PerceiveStateOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PerceivedState out;
  const Observation obs = observe_task(task, true_pose, seed);
  const PerceptionResult r = perceive(obs.cloud);
  out.cloud_points = obs.cloud.size();
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.status != PerceptionStatus::kOk) {
    out.message = std::string("perception failed (") + to_string(r.status) + "): " + r.message;
    return out;
  }
  out.errors = evaluate_perception(task.object.primitive, true_pose, r, obs.cloud);
  PlanningState& s = out.state;
  s.primitive = r.primitive;
  s.pose = r.pose;
  s.planes = environment_planes(r);
  s.shelf = task.shelf;
  std::vector<size_t> env;
  for (size_t i = 0; i < obs.cloud.size() && i < r.labels.size(); ++i) {
    if (r.labels[i] == SegmentLabel::kObject) s.object_points.push_back(obs.cloud.points[i]);
    if (is_shelf_label(r.labels[i])) env.push_back(i);
  }
  const size_t stride =
      std::max<size_t>(1, env.size() / std::max<size_t>(1, options.max_environment_points));
  for (size_t k = 0; k < env.size(); k += stride) {
    s.environment_points.push_back(obs.cloud.points[env[k]]);
    s.environment_labels.push_back(r.labels[env[k]]);
  }
  out.ok = true;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu points; %s, position error %.1f mm, rotation error %.1f deg",
                obs.cloud.size(), to_string(r.primitive.type), out.errors.position_mm,
                out.errors.rotation_deg);
  out.message = buf;
  return out;
}

}  // namespace shelfplan
