#include "engine/cli/eval_runner.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "engine/cli/output.h"

namespace shelfplan::cli {
namespace {

pid_t spawn(const EvalRun& run, const WorkerOptions& o) {
  std::vector<std::string> args = {o.executable, "solve",  run.task_path,   "--method",
                                   run.method,   "--json", run.record_path, "--cap-tolerance"};
  const std::vector<std::string> run_args = solve_arguments(o.run);
  args.insert(args.end(), run_args.begin(), run_args.end());
  if (!o.solver.empty()) args.insert(args.end(), {"--solver", o.solver});
  if (o.seed) args.insert(args.end(), {"--seed", std::to_string(*o.seed)});
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int fd = open(run.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(o.executable.c_str(), argv.data());
  _exit(127);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

int run_workers(const std::vector<EvalRun>& runs, const WorkerOptions& o) {
  std::vector<const EvalRun*> todo;
  for (const EvalRun& r : runs)
    if (!std::filesystem::exists(r.record_path)) todo.push_back(&r);
  Progress progress(o.quiet);
  progress.line(std::to_string(runs.size() - todo.size()) + " of " + std::to_string(runs.size()) +
                " runs already recorded; running " + std::to_string(todo.size()) + " with " +
                std::to_string(o.jobs) + " workers");
  std::map<pid_t, const EvalRun*> running;
  size_t next = 0, done = 0;
  int failed = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < o.jobs) {
      const pid_t pid = spawn(*todo[next], o);
      if (pid < 0) {
        ++failed;
      } else {
        running[pid] = todo[next];
      }
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const EvalRun& r = *it->second;
    running.erase(it);
    ++done;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0 && code != 1) ++failed;
    progress.step(done, todo.size(),
                  r.task_name + " " + r.method + ": " +
                      (code == 0   ? "solved"
                       : code == 1 ? "not solved"
                                   : "worker failed (see " + r.log_path + ")"));
  }
  progress.done();
  return failed;
}

nlohmann::json aggregate(const std::vector<EvalRun>& runs,
                         const std::vector<std::string>& methods) {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& m : methods) {
    std::vector<double> times, lengths, refused;
    int tasks = 0, successes = 0, errors = 0;
    std::map<std::string, std::pair<int, int>> scen;  // tag -> (tasks, successes)
    for (const EvalRun& r : runs) {
      if (r.method != m) continue;
      ++tasks;
      nlohmann::json rec;
      std::ifstream in(r.record_path);
      bool ok = false;
      if (in) {
        try {
          in >> rec;
          ok = rec.contains("success");
        } catch (const std::exception&) {
          ok = false;
        }
      }
      if (!ok) {  // no record (not run yet, or the worker failed): left out of the rates
        ++errors;
        --tasks;
        continue;
      }
      const bool success = rec["success"].get<bool>();
      successes += success;
      times.push_back(rec["plan_time_s"].get<double>());
      lengths.push_back(rec["plan_length"].get<double>());
      refused.push_back(rec.value("unexecuted_attempts", 0.0));  // older records lack it
      for (const std::string& t : r.tags) {
        scen[t].first += 1;
        scen[t].second += success;
      }
    }
    nlohmann::json by = nlohmann::json::object();
    for (const auto& [tag, c] : scen)
      by[tag] = {{"tasks", c.first},
                 {"successes", c.second},
                 {"success_rate", c.first ? static_cast<double>(c.second) / c.first : 0.0}};
    out[m] = {{"tasks", tasks},
              {"successes", successes},
              {"missing_records", errors},
              {"success_rate", tasks ? static_cast<double>(successes) / tasks : 0.0},
              {"plan_time_mean_s", mean(times)},
              {"plan_time_sd_s", sd(times)},
              {"plan_length_mean", mean(lengths)},
              {"plan_length_sd", sd(lengths)},
              {"unexecuted_attempts_mean", mean(refused)},
              {"by_scenario", by}};
  }
  return out;
}

std::string markdown_tables(const nlohmann::json& s, const std::vector<std::string>& methods) {
  std::string md = "| method | tasks | plan success | plan time (s) | plan length |\n";
  md += "| --- | ---: | ---: | ---: | ---: |\n";
  char buf[256];
  std::set<std::string> tags;
  for (const std::string& m : methods) {
    const nlohmann::json& j = s.at(m);
    std::snprintf(buf, sizeof buf, "| %s | %d | %.1f %% | %.2f ± %.2f | %.2f ± %.2f |\n", m.c_str(),
                  j["tasks"].get<int>(), 100 * j["success_rate"].get<double>(),
                  j["plan_time_mean_s"].get<double>(), j["plan_time_sd_s"].get<double>(),
                  j["plan_length_mean"].get<double>(), j["plan_length_sd"].get<double>());
    md += buf;
    for (const auto& [t, v] : j["by_scenario"].items()) tags.insert(t);
  }
  md += "\n| scenario |";
  for (const std::string& m : methods) md += " " + m + " |";
  md += "\n| --- |";
  for (size_t i = 0; i < methods.size(); ++i) md += " ---: |";
  md += "\n";
  for (const std::string& t : tags) {
    md += "| " + t + " |";
    for (const std::string& m : methods) {
      const nlohmann::json& by = s.at(m)["by_scenario"];
      if (!by.contains(t)) {
        md += " - |";
        continue;
      }
      std::snprintf(buf, sizeof buf, " %.1f %% (%d) |", 100 * by[t]["success_rate"].get<double>(),
                    by[t]["tasks"].get<int>());
      md += buf;
    }
    md += "\n";
  }
  return md;
}

std::string write_eval_plots(const nlohmann::json& s, const std::vector<std::string>& methods,
                             const std::string& dir) {
  std::set<std::string> tags;
  for (const std::string& m : methods)
    for (const auto& [t, v] : s.at(m)["by_scenario"].items()) tags.insert(t);
  std::string dat = "scenario";
  for (const std::string& m : methods) dat += " " + m;
  dat += "\nall";
  for (const std::string& m : methods)
    dat += " " + std::to_string(100 * s.at(m)["success_rate"].get<double>());
  dat += "\n";
  for (const std::string& t : tags) {
    dat += t;
    for (const std::string& m : methods) {
      const nlohmann::json& by = s.at(m)["by_scenario"];
      dat += " " + std::to_string(by.contains(t) ? 100 * by[t]["success_rate"].get<double>() : 0);
    }
    dat += "\n";
  }
  write_text_file(dir + "/success_by_scenario.dat", dat);
  std::string gp =
      "set terminal pngcairo size 1000,500\nset output '" + dir +
      "/success_by_scenario.png'\nset style data histograms\nset style histogram cluster gap 1\n"
      "set style fill solid 0.8 border -1\nset yrange [0:100]\nset ylabel 'success (%)'\n"
      "set key autotitle columnhead outside right\nset xtics rotate by -30\n"
      "set title 'Task success by scenario (cf. the reference, figure 13)'\nplot '" +
      dir + "/success_by_scenario.dat' using 2:xtic(1)";
  for (size_t i = 1; i < methods.size(); ++i) gp += ", '' using " + std::to_string(i + 2);
  gp += "\n";
  write_text_file(dir + "/success_by_scenario.gp", gp);
  const std::string cmd = "gnuplot '" + dir + "/success_by_scenario.gp' 2>&1";
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? "" : "gnuplot failed (exit " + std::to_string(rc) + ")";
}

}  // namespace shelfplan::cli
