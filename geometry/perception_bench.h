#pragma once
// The perception accuracy benchmark behind `shelfplan bench-perception`: random scenes (every
// catalogue object in turn, random per-axis scales, every stable pose, near walls or in the
// middle, several shelf types), rendered with the default cameras, perceived and scored.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/perception.h"
#include "geometry/perception_eval.h"
#include "geometry/scene.h"

namespace shelfplan {

struct PerceptionBenchOptions {
  int count = 100;
  uint64_t seed = 1;
  double noise_sigma = 0.001;  // m; 0 = no noise at all (no dropout either)
  std::vector<std::string> shelf_types = {"full",         "no_top", "back", "corner_left",
                                          "corner_right", "sides",  "floor"};
  double scale_lo = 0.6, scale_hi = 1.3;
  double near_wall_probability = 0.7;     // as the reference's data generation
  double axis_aligned_probability = 0.7;  // yaw a multiple of 90 degrees
  PerceptionOptions perception;
};

struct PerceptionBenchCase {
  int index = 0;
  std::string object, shelf_type, stable_pose, region;
  Primitive truth;
  Pose pose = Pose::Identity();
  Primitive estimate;
  Pose estimate_pose = Pose::Identity();
  PerceptionStatus status = PerceptionStatus::kOk;
  PerceptionErrors errors;
  int cloud_points = 0;
  double render_s = 0, perceive_s = 0;  // wall clock
  double segment_s = 0, fit_s = 0;      // wall clock parts of perceive_s
  // CPU time of the stages (this thread): render + fuse the 3 views, segment, fit.
  double render_cpu_s = 0, segment_cpu_s = 0, fit_cpu_s = 0;
  double cpu_s = 0;  // process CPU time of render + perceive
};

struct Quantiles {
  double median = 0, p95 = 0, max = 0;
};
Quantiles quantiles(std::vector<double> values);

struct PerceptionBenchReport {
  PerceptionBenchOptions options;
  std::vector<PerceptionBenchCase> cases;
  Quantiles position_mm, rotation_deg, dimension_mm, time_s, cpu_time_s;
  Quantiles render_s, segment_s, fit_s;  // wall-clock stages
  Quantiles render_cpu_s, segment_cpu_s, fit_cpu_s;
  double type_accuracy = 0;
  int failures = 0;  // scenes where perception returned no estimate
};

// One random scene (deterministic in rng).
PerceptionBenchCase sample_bench_scene(const PerceptionBenchOptions& options, int index,
                                       std::mt19937_64& rng, Shelf* shelf);

PerceptionBenchReport run_perception_bench(
    const PerceptionBenchOptions& options,
    const std::function<void(int done, int total, const PerceptionBenchCase&)>& progress = {});

}  // namespace shelfplan
