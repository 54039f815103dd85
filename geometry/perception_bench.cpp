#include "geometry/perception_bench.h"

#include <algorithm>
#include <chrono>
#include <ctime>

#include "geometry/catalogue.h"
#include "geometry/cpu_clock.h"

namespace shelfplan {

namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  auto at = [&](double f) {
    const double pos = f * (v.size() - 1);
    const size_t i = static_cast<size_t>(pos);
    const double frac = pos - i;
    return i + 1 < v.size() ? v[i] * (1 - frac) + v[i + 1] * frac : v[i];
  };
  q.median = at(0.5);
  q.p95 = at(0.95);
  q.max = v.back();
  return q;
}

PerceptionBenchCase sample_bench_scene(const PerceptionBenchOptions& o, int index,
                                       std::mt19937_64& rng, Shelf* shelf) {
  const auto& cat = catalogue();
  std::uniform_real_distribution<double> uni(0, 1);
  PerceptionBenchCase c;
  c.index = index;
  const CatalogueEntry& entry = cat[index % cat.size()];  // every object in turn
  c.object = entry.name;
  c.shelf_type = o.shelf_types[(index / cat.size() + index) % o.shelf_types.size()];
  shelf->type = c.shelf_type;
  shelf->walls = walls_of_type(c.shelf_type);
  for (int attempt = 0;; ++attempt) {
    c.truth =
        scaled(entry.primitive, random_scale(entry.primitive.type, rng, o.scale_lo, o.scale_hi));
    const auto poses = c.truth.stable_poses();
    Placement pl;
    pl.stable_pose = poses[std::uniform_int_distribution<size_t>(0, poses.size() - 1)(rng)].name;
    pl.yaw = uni(rng) < o.axis_aligned_probability
                 ? M_PI / 2 * std::uniform_int_distribution<int>(0, 3)(rng)
                 : 2 * M_PI * uni(rng);
    static const FloorRegion kNear[] = {FloorRegion::kNearBack, FloorRegion::kNearLeft,
                                        FloorRegion::kNearRight, FloorRegion::kCornerLeft,
                                        FloorRegion::kCornerRight};
    const FloorRegion region = uni(rng) < o.near_wall_probability
                                   ? kNear[std::uniform_int_distribution<int>(0, 4)(rng)]
                                   : FloorRegion::kMiddle;
    c.region = to_string(region);
    Eigen::Vector3d lo, hi;
    world_bounds(c.truth, placement_pose(c.truth, pl), &lo, &hi);
    const Eigen::Vector2d half = 0.5 * (hi - lo).head<2>();
    const double gap = 0.002 + 0.008 * uni(rng);
    pl.position = floor_position(*shelf, region, half, gap);
    if (region == FloorRegion::kMiddle)
      pl.position += Eigen::Vector2d(0.1 * (uni(rng) - 0.5), 0.1 * (uni(rng) - 0.5));
    c.stable_pose = pl.stable_pose;
    c.pose = placement_pose(c.truth, pl);
    if (placement_violation(*shelf, c.truth, c.pose).empty() || attempt > 50) break;
  }
  return c;
}

PerceptionBenchReport run_perception_bench(
    const PerceptionBenchOptions& o,
    const std::function<void(int, int, const PerceptionBenchCase&)>& progress) {
  PerceptionBenchReport rep;
  rep.options = o;
  std::mt19937_64 rng(o.seed);
  DepthNoise noise;
  noise.sigma = o.noise_sigma;
  if (o.noise_sigma <= 0) noise = DepthNoise::none();
  std::vector<double> pos, rot, dim, time, cpu, render, segment, fit, render_cpu, segment_cpu,
      fit_cpu;
  int type_right = 0;
  for (int i = 0; i < o.count; ++i) {
    Shelf shelf;
    PerceptionBenchCase c = sample_bench_scene(o, i, rng, &shelf);
    const uint64_t render_seed = rng();
    const double cpu0 = process_cpu_seconds(), w0 = wall_seconds(), t0 = thread_cpu_seconds();
    const Observation obs = observe_scene(shelf, c.truth, c.pose, noise, render_seed);
    const double w1 = wall_seconds();
    c.render_cpu_s = thread_cpu_seconds() - t0;
    const PerceptionResult r = perceive(obs.cloud, o.perception);
    const double w2 = wall_seconds(), cpu1 = process_cpu_seconds();
    c.render_s = w1 - w0;
    c.perceive_s = w2 - w1;
    c.cpu_s = cpu1 - cpu0;
    c.segment_s = r.segment_time_s;
    c.fit_s = r.fit_time_s;
    c.segment_cpu_s = r.segment_cpu_s;
    c.fit_cpu_s = r.fit_cpu_s;
    c.cloud_points = static_cast<int>(obs.cloud.size());
    c.status = r.status;
    c.estimate = r.primitive;
    c.estimate_pose = r.pose;
    if (r.status == PerceptionStatus::kOk) {
      c.errors = evaluate_perception(c.truth, c.pose, r, obs.cloud);
      pos.push_back(c.errors.position_mm);
      rot.push_back(c.errors.rotation_deg);
      dim.push_back(c.errors.max_dimension_mm);
      type_right += c.errors.type_correct;
    } else {
      ++rep.failures;
    }
    time.push_back(c.render_s + c.perceive_s);
    cpu.push_back(c.cpu_s);
    render.push_back(c.render_s);
    segment.push_back(c.segment_s);
    fit.push_back(c.fit_s);
    render_cpu.push_back(c.render_cpu_s);
    segment_cpu.push_back(c.segment_cpu_s);
    fit_cpu.push_back(c.fit_cpu_s);
    rep.cases.push_back(c);
    if (progress) progress(i + 1, o.count, rep.cases.back());
  }
  rep.position_mm = quantiles(pos);
  rep.rotation_deg = quantiles(rot);
  rep.dimension_mm = quantiles(dim);
  rep.time_s = quantiles(time);
  rep.cpu_time_s = quantiles(cpu);
  rep.render_s = quantiles(render);
  rep.segment_s = quantiles(segment);
  rep.fit_s = quantiles(fit);
  rep.render_cpu_s = quantiles(render_cpu);
  rep.segment_cpu_s = quantiles(segment_cpu);
  rep.fit_cpu_s = quantiles(fit_cpu);
  rep.type_accuracy = o.count > 0 ? static_cast<double>(type_right) / o.count : 0;
  return rep;
}

}  // namespace shelfplan
