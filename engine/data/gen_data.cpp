#include "engine/data/gen_data.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "geometry/cpu_clock.h"

namespace shelfplan {

ShardResult run_shard(const GenDataOptions& o, uint32_t index, const std::string& dir,
                      const std::function<void(const ShardProgress&)>& progress) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_seconds();
  const ShardRange range = shard_range(o.scenes, index, o.shard_count);
  Dataset data;
  data.info.seed = o.seed;
  data.info.scenes_total = o.scenes;
  data.info.shard_index = index;
  data.info.shard_count = o.shard_count;
  data.info.scene_begin = range.begin;
  data.info.scene_end = range.end;
  data.info.per_scene = o.per_scene;
  data.info.generator = generator_json(o);
  ShardResult result;
  ShardProgress p;
  p.scenes_total = range.end - range.begin;
  for (uint64_t g = range.begin; g < range.end; ++g) {
    SceneRecord scene;
    SceneTiming t;
    const size_t before = data.executions.size();
    auto executed = [&] {
      p.executions_done = data.executions.size();
      const double in_scene =
          std::min(1.0, double(data.executions.size() - before) / std::max(1u, o.per_scene));
      p.fraction = p.scenes_total ? (p.scenes_done + in_scene) / p.scenes_total : 1;
      if (progress) progress(p);
    };
    generate_scene(o, g, static_cast<uint32_t>(data.scenes.size()), &scene, &data.executions, &t,
                   executed);
    data.scenes.push_back(std::move(scene));
    result.timing.render_s += t.render_s;
    result.timing.perceive_s += t.perceive_s;
    result.timing.parameters_s += t.parameters_s;
    result.timing.execute_s += t.execute_s;
    result.timing.executions += t.executions;
    ++p.scenes_done;
    p.executions_done = data.executions.size();
    p.fraction = static_cast<double>(p.scenes_done) / p.scenes_total;
    if (progress) progress(p);
  }
  result.path = (std::filesystem::path(dir) / shard_file_name(index, o.shard_count)).string();
  result.status = write_dataset(result.path, data);
  result.scenes = data.scenes.size();
  result.executions = data.executions.size();
  for (const ExecutionRecord& e : data.executions) result.positives += e.label;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  result.cpu_s = process_cpu_seconds() - c0;
  return result;
}

}  // namespace shelfplan
