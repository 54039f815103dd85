#pragma once
// Random task suites drawn like the reference's planning experiments (section 5, D.5): a
// catalogue object with a non-uniform scale, a shelf type, start and goal placements each near
// a wall with probability 0.7 (else in the middle), axis-aligned with probability 0.7 (else a
// uniform yaw), goal in the same stable pose as the start with probability 0.5. Each task is
// tagged with its scenario: "middle->wall" etc. and "same-stable-pose" / "different-stable-pose".
#include <cstdint>
#include <string>
#include <vector>

namespace shelfplan {

struct SuiteOptions {
  double near_wall_probability = 0.7;
  double axis_aligned_probability = 0.7;
  double same_stable_pose_probability = 0.5;
  double scale_lo = 0.6, scale_hi = 1.3;  // per-axis scale (the reference's range)
  // m between the object and a wall it is near: touching it (below the HFVC contact tolerance
  // of 2 mm with margin for the perception error), as gen-data's scenes (scene_sampler.h).
  double wall_gap = 0.001;
  double middle_margin = 0.06;            // m: a "middle" placement keeps this from every wall
  double min_start_goal_distance = 0.05;  // m + 0.5 rad (D): start and goal really differ
  // Shelf types with at least one wall ("floor" has none: nothing to be near).
  std::vector<std::string> shelf_types{"full",        "no_top",       "back",
                                       "corner_left", "corner_right", "sides"};
};

struct SuiteTask {
  std::string file_name;  // task_000.yaml, ...
  std::string yaml;       // a complete task file (problems/README.md)
  std::vector<std::string> tags;
};

// `count` tasks; the same seed gives the same suite. Every task loads (load_task_problem).
std::vector<SuiteTask> generate_suite(uint64_t seed, int count, const SuiteOptions& options = {});

}  // namespace shelfplan
