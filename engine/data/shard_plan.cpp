// The parts of a gen-data run that do not simulate: its identity, the shard partition, seeds.
#include <nlohmann/json.hpp>

#include <cstdio>

#include "engine/data/gen_data.h"

namespace shelfplan {

std::string generator_json(const GenDataOptions& o) {
  const SceneSamplerOptions& s = o.sampler;
  nlohmann::json j = {{"generator", "shelfplan gen-data"},
                      {"behaviour", kGenDataBehaviour},
                      {"scenes", o.scenes},
                      {"seed", o.seed},
                      {"per_scene", o.per_scene},
                      {"shard_count", o.shard_count},
                      {"pick_place_fraction", o.pick_place_fraction},
                      {"depth_noise", o.depth_noise},
                      {"object_points", o.object_points},
                      {"environment_points", o.environment_points},
                      {"hfvc_solver", o.hfvc_solver},
                      {"goal_steps", o.goal_steps},
                      {"goal_steps_only", o.goal_steps_only},
                      {"sampler",
                       {{"shelf_types", s.shelf_types},
                        {"objects", s.objects},
                        {"scale", {s.scale_lo, s.scale_hi}},
                        {"near_wall_probability", s.near_wall_probability},
                        {"axis_aligned_probability", s.axis_aligned_probability},
                        {"wall_gap", {s.wall_gap_lo, s.wall_gap_hi}},
                        {"middle_clearance", s.middle_clearance},
                        {"near_wall_distance", s.near_wall_distance},
                        {"shelf_friction", s.shelf_friction}}}};
  // Only when used, so that runs without repeats keep the identity they always had.
  if (o.repeats > 0)
    j["repeats"] = {{"count", o.repeats},
                    {"jitter_position", o.repeat_jitter_position},
                    {"jitter_rotation_deg", o.repeat_jitter_rotation_deg}};
  return j.dump();  // keys sorted: deterministic text
}

ShardRange shard_range(uint64_t scenes, uint32_t index, uint32_t count) {
  ShardRange r;
  r.index = index;
  r.count = count;
  r.begin = scenes * index / count;
  r.end = scenes * (index + 1ull) / count;
  return r;
}

std::string shard_file_name(uint32_t index, uint32_t count) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "shard-%05u-of-%05u.h5", index, count);
  return buf;
}

uint64_t scene_seed(uint64_t run_seed, uint64_t scene_index) {
  auto mix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  return mix(mix(run_seed) ^ scene_index);
}

}  // namespace shelfplan
