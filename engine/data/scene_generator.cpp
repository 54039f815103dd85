// generate_scene: sample, render, perceive, generate parameters, execute a sample of them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "engine/data/gen_data.h"
#include "engine/skills/skill_parameter.h"
#include "engine/task_problem.h"
#include "engine/task_world.h"
#include "geometry/perception.h"
#include "geometry/perception_eval.h"
#include "sim/hfvc_skill.h"
#include "sim/pick_place_skill.h"
#include "sim/world.h"

namespace shelfplan {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// k of the indices [0, n), uniformly without replacement, in increasing order.
std::vector<size_t> sample_indices(size_t n, size_t k, std::mt19937_64& rng) {
  std::vector<size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  k = std::min(k, n);
  for (size_t i = 0; i < k; ++i)
    std::swap(idx[i], idx[std::uniform_int_distribution<size_t>(i, n - 1)(rng)]);
  idx.resize(k);
  std::sort(idx.begin(), idx.end());
  return idx;
}

// Seeded subsample of the fused cloud: object points and everything else, in cloud order.
void store_cloud(const Observation& obs, const PerceptionResult& perceived, const GenDataOptions& o,
                 std::mt19937_64& rng, SceneRecord* s) {
  const LabelledCloud& cloud = obs.cloud;
  std::vector<size_t> object, rest;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const SegmentLabel l = i < perceived.labels.size() ? perceived.labels[i] : SegmentLabel::kNone;
    (l == SegmentLabel::kObject ? object : rest).push_back(i);
  }
  std::vector<size_t> keep;
  for (size_t i : sample_indices(object.size(), o.object_points, rng)) keep.push_back(object[i]);
  for (size_t i : sample_indices(rest.size(), o.environment_points, rng)) keep.push_back(rest[i]);
  std::sort(keep.begin(), keep.end());
  s->cloud_points_total = static_cast<uint32_t>(cloud.size());
  for (size_t i : keep) {
    s->points.push_back(cloud.points[i].cast<float>());
    s->segment.push_back(static_cast<uint8_t>(i < perceived.labels.size() ? perceived.labels[i]
                                                                          : SegmentLabel::kNone));
    s->truth_segment.push_back(static_cast<uint8_t>(cloud.truth[i]));
    s->camera.push_back(static_cast<uint8_t>(cloud.camera_index[i]));
  }
  for (const DepthImage& img : obs.images) {
    const Camera& c = img.camera;
    s->cameras.push_back({c.name, c.pose, c.intrinsics.width, c.intrinsics.height, c.intrinsics.fx,
                          c.intrinsics.fy, c.intrinsics.cx, c.intrinsics.cy});
  }
}

ExecutionRecord execution_record(const SkillParameter& p, const Outcome& out, const Pose& offset,
                                 uint32_t row, int index) {
  ExecutionRecord e;
  e.scene = row;
  e.skill = to_string(p.kind);
  e.parameter_index = index;
  e.type = to_string(p.type);
  e.subgoal = p.subgoal;
  if (p.kind == SkillKind::kHfvc) {
    e.contact_point = p.hfvc.contact_point;
    e.contact_normal = p.hfvc.contact_normal;
  } else if (p.pick_place.grasp) {
    e.grasp = p.pick_place.grasp->object_T_tcp;
    e.grasp_width = p.pick_place.grasp->width;
    e.grasp_depth = p.pick_place.grasp->depth;
  }
  e.label = out.preconditions_satisfied;
  e.status = to_string(out.status);
  for (Fault f : out.faults) e.faults.push_back(to_string(f));
  e.message = out.message;
  // The simulator's object frame is the true one; stored in the perceived frame like the
  // subgoal, so reached and subgoal poses compare directly.
  e.reached_pose = out.reached_pose * offset;
  e.add_to_subgoal = out.add_to_subgoal;
  e.add_start_to_subgoal = out.add_start_to_subgoal;
  e.up_axis_angle = out.up_axis_angle;
  e.sim_time_s = out.sim_time_s;
  return e;
}

// GenDataOptions::goal_steps random same-stable-pose subgoals from the perceived pose.
std::vector<Pose> goal_steps(const SkillContext& ctx, uint32_t n, std::mt19937_64& rng) {
  Eigen::Vector3d lo, hi;
  world_bounds(ctx.primitive, ctx.object_pose, &lo, &hi);
  const double extent = (hi - lo).head<2>().maxCoeff();
  std::uniform_real_distribution<double> direction(-M_PI, M_PI), length(0.1, 1.5),
      yaw(-35.0 * M_PI / 180, 35.0 * M_PI / 180);
  std::vector<Pose> out;
  for (uint32_t k = 0; k < n; ++k) {
    const double a = direction(rng), l = length(rng) * extent;
    Pose step = ctx.object_pose;
    step.translation() += Eigen::Vector3d(l * std::cos(a), l * std::sin(a), 0);
    step.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    ctx.object_pose.linear();
    out.push_back(step);
  }
  return out;
}

// The generator labels extra subgoals "extra0", "extra1", ... (hfvc_parameters.cpp).
bool is_goal_step(const SkillParameter& p) {
  return p.kind == SkillKind::kHfvc && p.label.find(" extra") != std::string::npos;
}

Outcome execute(World& world, const SkillParameter& run, const SkillOptions& skill,
                const PickPlaceOptions& pp) {
  return run.kind == SkillKind::kHfvc ? execute_hfvc(world, run.hfvc, skill)
                                      : execute_pick_place(world, run.pick_place, skill, pp);
}

// GenDataOptions::repeats labels of `p` (aimed from the perceived pose as the first run was),
// from its own random stream so the first runs' draws are what they are without repeats.
std::vector<uint8_t> repeat_labels(const GenDataOptions& o, const SampledScene& scene,
                                   const WorldSpec& spec, const Pose& perceived,
                                   const SkillParameter& p, SkillOptions skill,
                                   const PickPlaceOptions& pp, uint64_t seed) {
  std::vector<uint8_t> labels;
  std::mt19937_64 rng(seed);
  for (uint32_t r = 0; r < o.repeats; ++r) {
    WorldSpec moved = spec;
    moved.object_pose = jittered_start(scene, o, rng);
    skill.noise_seed = rng();
    World world(moved);
    labels.push_back(execute(world, rebase_parameter(p, perceived, moved.object_pose), skill, pp)
                         .preconditions_satisfied);
  }
  return labels;
}

}  // namespace

// A near-wall object is 0.5-1.5 mm from its wall, so about half the draws towards it are refused:
// the offsets are those of a normal distribution conditioned on a valid placement.
Pose jittered_start(const SampledScene& scene, const GenDataOptions& o, std::mt19937_64& rng) {
  std::normal_distribution<double> dp(0, o.repeat_jitter_position),
      dr(0, o.repeat_jitter_rotation_deg * M_PI / 180);
  for (int attempt = 0; attempt < 100; ++attempt) {
    Pose p = scene.pose;
    p.translation().x() += dp(rng);
    p.translation().y() += dp(rng);
    // About the object's own vertical line, so the turn does not swing it across the floor.
    p.linear() = Eigen::AngleAxisd(dr(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                 scene.pose.linear();
    if (placement_violation(scene.shelf, scene.object.primitive, p).empty()) return p;
  }
  return scene.pose;
}

void generate_scene(const GenDataOptions& o, uint64_t scene_index, uint32_t row, SceneRecord* s,
                    std::vector<ExecutionRecord>* executions, SceneTiming* timing,
                    const std::function<void()>& executed) {
  SceneTiming t;
  const uint64_t seed = scene_seed(o.seed, scene_index);
  std::mt19937_64 rng(seed);
  const SampledScene scene = sample_scene(o.sampler, rng);
  *s = SceneRecord{};
  s->scene_index = scene_index;
  s->seed = seed;
  s->shelf_type = scene.shelf.type;
  s->shelf_inner_size = scene.shelf.inner_size;
  s->shelf_wall_thickness = scene.shelf.wall_thickness;
  s->shelf_friction = scene.shelf.friction;
  s->object = scene.object.name;
  s->object_scale = scene.object.scale;
  s->object_mass = scene.object.mass;
  s->region = scene.region;
  s->near_wall = scene.near_wall;
  s->axis_aligned = scene.axis_aligned;
  s->stable_pose = scene.placement.stable_pose;
  s->true_primitive = scene.object.primitive;
  s->true_pose = scene.pose;

  // Perception, as `shelfplan perceive` runs it.
  DepthNoise noise;
  noise.sigma = o.depth_noise;
  if (o.depth_noise <= 0) noise = DepthNoise::none();
  double t0 = now_s();
  const Observation obs =
      observe_scene(scene.shelf, scene.object.primitive, scene.pose, noise, rng());
  t.render_s = now_s() - t0;
  t0 = now_s();
  const PerceptionResult perceived = perceive(obs.cloud);
  t.perceive_s = now_s() - t0;
  s->perception_status = to_string(perceived.status);
  s->perceived_primitive = perceived.primitive;
  s->perceived_pose = perceived.pose;
  for (const EnvironmentPlane& p : perceived.planes)
    s->planes.push_back({p.plane.name, p.plane.normal, p.plane.offset});
  store_cloud(obs, perceived, o, rng, s);
  const uint64_t execution_seed = rng();  // drawn whatever happens next: seeds stay aligned
  if (timing) *timing = t;
  if (perceived.status != PerceptionStatus::kOk) return;

  // Parameters from what the robot perceives.
  TaskProblem task;
  task.shelf = scene.shelf;
  task.object = scene.object;
  task.start = scene.pose;
  const WorldSpec spec = task_world_spec(task);
  SkillContext context;
  context.primitive = perceived.primitive;
  context.object_pose = perceived.pose;
  context.shelf = scene.shelf;
  context.robot_base = spec.robot_base;
  context.object_mass = scene.object.mass;
  t0 = now_s();
  ParameterOptions options;
  // Its own generator: with goal_steps = 0 every other draw is as before.
  std::mt19937_64 srng(execution_seed ^ 0x9e3779b97f4a7c15ull);
  options.hfvc.extra_subgoals = goal_steps(context, o.goal_steps, srng);
  const ParameterSet set = generate_parameters(context, options);
  t.parameters_s = now_s() - t0;
  std::vector<size_t> hfvc, pick;
  for (size_t i = 0; i < set.parameters.size(); ++i)
    (set.parameters[i].kind == SkillKind::kHfvc ? hfvc : pick).push_back(i);
  s->hfvc_parameters = static_cast<uint32_t>(hfvc.size());
  s->pick_place_parameters = static_cast<uint32_t>(pick.size());
  const size_t hfvc_count = hfvc.size();  // HFVC parameters come first in `set`
  if (o.goal_steps_only) {
    pick.clear();
    std::erase_if(hfvc, [&](size_t i) { return !is_goal_step(set.parameters[i]); });
  }

  // The sample: pick-and-place's share first, HFVC fills the rest (and vice versa).
  std::mt19937_64 erng(execution_seed);
  const size_t want_pick = std::min<size_t>(
      pick.size(), static_cast<size_t>(std::lround(o.per_scene * o.pick_place_fraction)));
  const size_t want_hfvc = std::min<size_t>(hfvc.size(), o.per_scene - want_pick);
  const size_t more_pick =
      std::min<size_t>(pick.size() - want_pick, o.per_scene - want_pick - want_hfvc);
  std::vector<size_t> chosen;
  for (size_t i : sample_indices(hfvc.size(), want_hfvc, erng)) chosen.push_back(hfvc[i]);
  for (size_t i : sample_indices(pick.size(), want_pick + more_pick, erng))
    chosen.push_back(pick[i]);

  // Every execution starts from the same saved state (bit for bit, sim/world.h).
  t0 = now_s();
  World world(spec);
  const WorldState start = world.save();
  const Pose offset = scene.pose.inverse() * perceived.pose;  // perceived frame in the true one
  SkillOptions skill;
  if (!o.hfvc_solver.empty()) skill.hfvc.solver = o.hfvc_solver;
  PickPlaceOptions pp;
  pp.grasps.max_width = skill.max_grasp_width;
  for (size_t k : chosen) {
    const SkillParameter& p = set.parameters[k];
    const SkillParameter run = rebase_parameter(p, perceived.pose, scene.pose);
    world.restore(start);
    skill.noise_seed = erng();
    const Outcome out = execute(world, run, skill, pp);
    const int index = static_cast<int>(
        p.kind == SkillKind::kHfvc ? k : k - hfvc_count);  // within its skill's list
    executions->push_back(execution_record(p, out, offset, row, index));
    if (o.repeats > 0)
      executions->back().repeat_labels =
          repeat_labels(o, scene, spec, perceived.pose, p, skill, pp,
                        execution_seed ^ 0xd1b54a32d192ed03ull ^ (uint64_t{k} << 20));
    if (executed) executed();
  }
  t.execute_s = now_s() - t0;
  t.executions = static_cast<int>(chosen.size());
  if (timing) *timing = t;
}

}  // namespace shelfplan
