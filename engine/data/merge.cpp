#include "engine/data/merge.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "engine/data/gen_data.h"
#include "optim/precondition/dataset.h"

namespace shelfplan {

namespace fs = std::filesystem;

std::string file_fnv1a64(const std::string& path, uint64_t* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  uint64_t h = 0xcbf29ce484222325ull, n = 0;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    const std::streamsize k = in.gcount();
    for (std::streamsize i = 0; i < k; ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 0x100000001b3ull;
    }
    n += static_cast<uint64_t>(k);
  }
  if (bytes) *bytes = n;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

MergeReport check_shards(const std::string& directory) {
  MergeReport rep;
  auto problem = [&](const std::string& s) {
    rep.ok = false;
    rep.problems.push_back(s);
  };
  if (!fs::is_directory(directory)) {
    problem(directory + ": not a directory");
    return rep;
  }
  static const std::regex kName(R"(shard-(\d{5})-of-(\d{5})\.h5)");
  std::map<uint32_t, ShardEntry> by_index;
  std::map<uint64_t, std::string> scene_owner;  // global scene index -> file
  bool first = true;
  for (const std::string& path : dataset_shard_files(directory)) {
    const std::string name = fs::path(path).filename().string();
    std::smatch m;
    std::regex_match(name, m, kName);
    const uint32_t name_index = static_cast<uint32_t>(std::stoul(m[1]));
    const uint32_t name_count = static_cast<uint32_t>(std::stoul(m[2]));
    Dataset d;
    const DatasetStatus st = read_dataset(path, &d);  // every chunk: checksums verified
    if (!st.ok) {
      problem("corrupt: " + st.message);
      continue;
    }
    const DatasetInfo& i = d.info;
    if (first) {
      rep.seed = i.seed;
      rep.scenes_total = i.scenes_total;
      rep.shard_count = i.shard_count;
      rep.generator = i.generator;
      first = false;
    }
    bool good = true;
    auto bad = [&](const std::string& s) {
      problem(name + ": " + s);
      good = false;
    };
    if (i.shard_index != name_index || i.shard_count != name_count)
      bad("holds shard " + std::to_string(i.shard_index) + " of " + std::to_string(i.shard_count) +
          " but is named as shard " + std::to_string(name_index) + " of " +
          std::to_string(name_count) + " (a copied or renamed shard)");
    if (i.seed != rep.seed)
      bad("seed " + std::to_string(i.seed) + ", other shards have " + std::to_string(rep.seed));
    if (i.shard_count != rep.shard_count)
      bad("shard count " + std::to_string(i.shard_count) + ", other shards have " +
          std::to_string(rep.shard_count));
    if (i.scenes_total != rep.scenes_total)
      bad("scenes_total " + std::to_string(i.scenes_total) + ", other shards have " +
          std::to_string(rep.scenes_total));
    if (i.seed == rep.seed && i.generator != rep.generator)
      bad("generator settings differ from the other shards'");
    const ShardRange want = shard_range(i.scenes_total, i.shard_index, std::max(1u, i.shard_count));
    if (i.scene_begin != want.begin || i.scene_end != want.end ||
        d.scenes.size() != want.end - want.begin)
      bad("covers scenes [" + std::to_string(i.scene_begin) + ", " + std::to_string(i.scene_end) +
          ") with " + std::to_string(d.scenes.size()) + " scenes; shard " +
          std::to_string(i.shard_index) + " must cover [" + std::to_string(want.begin) + ", " +
          std::to_string(want.end) + ")");
    for (const SceneRecord& s : d.scenes) {
      auto [it, fresh] = scene_owner.emplace(s.scene_index, name);
      if (!fresh) {
        bad("duplicated: scene " + std::to_string(s.scene_index) + " is also in " + it->second);
        break;
      }
    }
    if (good && by_index.count(i.shard_index))
      bad("duplicated: shard " + std::to_string(i.shard_index) + " is also " +
          by_index[i.shard_index].file);
    if (!good) continue;
    ShardEntry e;
    e.file = name;
    e.index = i.shard_index;
    e.scene_begin = i.scene_begin;
    e.scene_end = i.scene_end;
    e.scenes = d.scenes.size();
    e.executions = d.executions.size();
    for (const ExecutionRecord& x : d.executions) e.satisfied += x.label;
    e.fnv1a64 = file_fnv1a64(path, &e.bytes);
    by_index[e.index] = e;
  }
  if (first && rep.problems.empty())
    problem(directory + ": no shard files (shard-IIIII-of-KKKKK.h5)");
  std::string missing;
  int missing_count = 0;
  for (uint32_t k = 0; k < rep.shard_count; ++k)
    if (!by_index.count(k)) {
      if (++missing_count <= 20) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    }
  if (missing_count && rep.ok)  // with other problems, missing ones may be the bad ones
    problem("missing: " + std::to_string(missing_count) + " of " + std::to_string(rep.shard_count) +
            " shards (" + missing + (missing_count > 20 ? ", ..." : "") + ")");
  else if (missing_count)
    problem("missing or unusable: " + std::to_string(missing_count) + " of " +
            std::to_string(rep.shard_count) + " shards (" + missing +
            (missing_count > 20 ? ", ..." : "") + ")");
  for (const auto& [k, e] : by_index) {
    rep.shards.push_back(e);
    rep.scenes += e.scenes;
    rep.executions += e.executions;
    rep.satisfied += e.satisfied;
    rep.bytes += e.bytes;
  }
  return rep;
}

nlohmann::json merge_index_json(const MergeReport& r) {
  nlohmann::json shards = nlohmann::json::array();
  for (const ShardEntry& e : r.shards)
    shards.push_back({{"file", e.file},
                      {"index", e.index},
                      {"scene_begin", e.scene_begin},
                      {"scene_end", e.scene_end},
                      {"scenes", e.scenes},
                      {"executions", e.executions},
                      {"satisfied", e.satisfied},
                      {"bytes", e.bytes},
                      {"fnv1a64", e.fnv1a64}});
  return {{"format", std::string(kDatasetFormat) + "-index"},
          {"version", kDatasetVersion},
          {"seed", r.seed},
          {"scenes_total", r.scenes_total},
          {"shard_count", r.shard_count},
          {"generator", nlohmann::json::parse(r.generator, nullptr, false)},
          {"scenes", r.scenes},
          {"executions", r.executions},
          {"satisfied", r.satisfied},
          {"bytes", r.bytes},
          {"shards", shards}};
}

}  // namespace shelfplan
