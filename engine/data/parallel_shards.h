#pragma once
// Runs shard jobs as separate processes, at most `jobs` at a time (fork + exec; separate
// processes because Ipopt's MUMPS is not thread-safe, and a crash kills only its shard). Each
// child reports its progress through a small file (write_progress_file) that the parent polls.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shelfplan {

struct ShardJob {
  uint32_t index = 0;
  std::vector<std::string> argv;  // argv[0] = the executable
  std::string progress_file;
};

// What a child last reported.
struct ChildProgress {
  uint64_t scenes_done = 0, executions_done = 0, positives = 0;
  double scenes_fraction = 0;  // scenes done, counting the current one's executions
  bool finished = false;
  double wall_s = 0, cpu_s = 0;  // the child's own, when finished
  double render_s = 0, perceive_s = 0, parameters_s = 0, execute_s = 0;
};

// Atomically replaces `path` with the progress (tmp + rename; small, never half-read).
void write_progress_file(const std::string& path, const ChildProgress& progress);
bool read_progress_file(const std::string& path, ChildProgress* progress);

struct ParallelResult {
  int exit_code = 0;                    // 0 when every job exited 0, else the first failure's code
  std::string message;                  // which shard failed and how
  std::vector<ChildProgress> finished;  // one per job that ended with 0
};

// Runs the jobs; `tick` is called about every `period_s` with the current progress of all jobs
// (finished ones included). After a failure no new job starts; the running ones finish.
ParallelResult run_parallel_shards(
    const std::vector<ShardJob>& jobs, int parallel,
    const std::function<void(const std::vector<ChildProgress>&)>& tick, double period_s = 0.5);

}  // namespace shelfplan
