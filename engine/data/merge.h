#pragma once
// Checking a gen-data directory as a whole (`shelfplan merge-data DIR`): every shard of the run
// present once, readable to the last checksum, made by the same run (generator settings, seed,
// shard count) and covering its own scene range; then an index of the shards.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shelfplan {

struct ShardEntry {
  std::string file;  // name inside the directory
  uint32_t index = 0;
  uint64_t scene_begin = 0, scene_end = 0;
  uint64_t scenes = 0, executions = 0, satisfied = 0;
  uint64_t bytes = 0;
  std::string fnv1a64;  // hex digest of the file's bytes
};

struct MergeReport {
  bool ok = true;
  std::vector<std::string> problems;  // one line each: file and what is wrong
  uint64_t seed = 0, scenes_total = 0;
  uint32_t shard_count = 0;
  std::string generator;
  std::vector<ShardEntry> shards;  // by index
  uint64_t scenes = 0, executions = 0, satisfied = 0, bytes = 0;
};

MergeReport check_shards(const std::string& directory);
nlohmann::json merge_index_json(const MergeReport& report);

// FNV-1a 64 of a file (hex); "" when unreadable.
std::string file_fnv1a64(const std::string& path, uint64_t* bytes = nullptr);

}  // namespace shelfplan
