// `shelfplan merge-data DIR`: checks every shard of a gen-data directory (missing, duplicated,
// corrupt, from another run) and writes DIR/index.json (docs/data.md). Any problem: each is
// listed, exit 2, and no index is written.
#include <cstdio>
#include <filesystem>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/data/merge.h"

namespace shelfplan::cli {
namespace {

class MergeDataCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("dir", dir_, "gen-data output directory")->required();
  }

  int run(const CommonOptions& common) override {
    const std::string path = (std::filesystem::path(dir_) / "index.json").string();
    check_output_file(path, "dir");  // DIR/index.json can be written, before any shard is read
    Progress(common.quiet).line("checking the shards in " + dir_);
    const MergeReport r = check_shards(dir_);
    if (!r.ok) {
      for (const std::string& p : r.problems) std::fprintf(stderr, "error: %s\n", p.c_str());
      std::fprintf(stderr, "error: %s: %zu problem(s); no index written\n", dir_.c_str(),
                   r.problems.size());
      return kExitBadInput;
    }
    const nlohmann::json index = merge_index_json(r);
    write_json_file(path, index);
    if (!common.json_path.empty()) write_json_file(common.json_path, index);
    std::printf("merge-data   %s: %u shards, all present and readable, seed %llu\n", dir_.c_str(),
                r.shard_count, static_cast<unsigned long long>(r.seed));
    std::printf("data         %llu scenes, %llu executions, %llu satisfied (%.1f %%), %.1f MB\n",
                static_cast<unsigned long long>(r.scenes),
                static_cast<unsigned long long>(r.executions),
                static_cast<unsigned long long>(r.satisfied),
                r.executions ? 100.0 * r.satisfied / r.executions : 0.0, r.bytes / 1e6);
    std::printf("index        %s\n", path.c_str());
    return kExitOk;
  }

 private:
  std::string dir_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(MergeDataCommand, "merge-data",
                           "Check every shard of a gen-data directory and write its index")

}  // namespace shelfplan::cli
