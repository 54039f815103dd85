#include "engine/data/parallel_shards.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

namespace shelfplan {

void write_progress_file(const std::string& path, const ChildProgress& p) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << p.scenes_done << ' ' << p.scenes_fraction << ' ' << p.executions_done << ' '
        << p.positives << ' ' << p.finished << ' ' << p.wall_s << ' ' << p.cpu_s << ' '
        << p.render_s << ' ' << p.perceive_s << ' ' << p.parameters_s << ' ' << p.execute_s << '\n';
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
}

bool read_progress_file(const std::string& path, ChildProgress* p) {
  std::ifstream in(path);
  ChildProgress r;
  if (!(in >> r.scenes_done >> r.scenes_fraction >> r.executions_done >> r.positives >>
        r.finished >> r.wall_s >> r.cpu_s >> r.render_s >> r.perceive_s >> r.parameters_s >>
        r.execute_s))
    return false;
  *p = r;
  return true;
}

namespace {

pid_t spawn(const ShardJob& job) {
  std::vector<char*> args;
  for (const std::string& a : job.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(args[0], args.data());
    std::perror("shelfplan gen-data: exec");
    ::_exit(127);
  }
  return pid;
}

}  // namespace

ParallelResult run_parallel_shards(
    const std::vector<ShardJob>& jobs, int parallel,
    const std::function<void(const std::vector<ChildProgress>&)>& tick, double period_s) {
  ParallelResult result;
  std::vector<ChildProgress> progress(jobs.size());
  std::map<pid_t, size_t> running;
  size_t next = 0;
  bool failed = false;
  while (next < jobs.size() || !running.empty()) {
    while (!failed && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      std::error_code ec;
      std::filesystem::remove(jobs[next].progress_file, ec);
      const pid_t pid = spawn(jobs[next]);
      if (pid < 0) {
        failed = true;
        result.exit_code = 3;
        result.message = "fork failed for shard " + std::to_string(jobs[next].index);
        break;
      }
      running[pid] = next++;
    }
    if (failed && next < jobs.size()) next = jobs.size();  // start nothing more
    std::this_thread::sleep_for(std::chrono::duration<double>(period_s));
    int status = 0;
    pid_t pid;
    while (!running.empty() && (pid = ::waitpid(-1, &status, WNOHANG)) > 0) {
      auto it = running.find(pid);
      if (it == running.end()) continue;
      const size_t j = it->second;
      running.erase(it);
      read_progress_file(jobs[j].progress_file, &progress[j]);
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (code == 0) {
        progress[j].finished = true;
        result.finished.push_back(progress[j]);
      } else if (!failed) {
        failed = true;
        result.exit_code = code;
        result.message = "shard " + std::to_string(jobs[j].index) + " exited with code " +
                         std::to_string(code) +
                         (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")"
                                              : std::string());
      }
      std::error_code ec;
      std::filesystem::remove(jobs[j].progress_file, ec);
    }
    for (const auto& [p, j] : running) read_progress_file(jobs[j].progress_file, &progress[j]);
    if (tick) tick(progress);
  }
  return result;
}

}  // namespace shelfplan
