#include "optim/solver_benchmark.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "geometry/child_process.h"
#include "geometry/input_error.h"
#include "geometry/input_file.h"
#include "optim/qp_file.h"
#include "optim/solver_registry.h"

namespace shelfplan {
namespace fs = std::filesystem;
namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }
double from_json(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : kInf; }

// reference.json of a directory, cached: NAME → optimal objective (absent or null = unknown).
std::map<std::string, std::optional<double>> read_references(const fs::path& dir) {
  std::map<std::string, std::optional<double>> refs;
  const fs::path file = dir / "reference.json";
  if (!fs::exists(file)) return refs;
  std::istringstream in(read_input_file(file.string()));
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), 0, 0, "", std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(file.string(), 0, 0, "", "must be a JSON object");
  for (const auto& [name, value] : j.items()) {
    std::optional<double> v;
    if (value.is_number()) v = value.get<double>();
    if (value.is_object() && value.contains("optimal_objective") &&
        value["optimal_objective"].is_number())
      v = value["optimal_objective"].get<double>();
    refs[name] = v;
  }
  return refs;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

// One (problem, solver) pair, in this process. Returns the record as JSON (what a child sends).
nlohmann::json run_pair(const QuadraticProgram& qp, const Solver& solver,
                        const SolverOptions& options, int repeat) {
  std::vector<double> times;
  SolverResult last;
  for (int k = 0; k < std::max(1, repeat); ++k) {
    last = solver.solve(qp, options);
    times.push_back(last.solve_time_s);
    if (last.status == SolverStatus::kUnsupported) break;
  }
  return {{"status", to_string(last.status)}, {"message", last.message},
          {"objective", num(last.objective)}, {"primal", num(last.residuals.primal)},
          {"dual", num(last.residuals.dual)}, {"gap", num(last.residuals.gap)},
          {"iterations", last.iterations},    {"time", median(times)}};
}

SolverStatus status_from_string(const std::string& s) {
  for (SolverStatus st :
       {SolverStatus::kSolved, SolverStatus::kInaccurate, SolverStatus::kInfeasible,
        SolverStatus::kUnbounded, SolverStatus::kIterationLimit, SolverStatus::kTimeLimit,
        SolverStatus::kNumericalError, SolverStatus::kUnsupported})
    if (s == to_string(st)) return st;
  return SolverStatus::kNumericalError;
}

// The same in a child process, killed at `deadline_s`.
nlohmann::json run_pair_isolated(const QuadraticProgram& qp, const Solver& solver,
                                 const SolverOptions& options, int repeat, double deadline_s) {
  int fds[2];
  if (::pipe(fds) != 0) return run_pair(qp, solver, options, repeat);
  std::fflush(nullptr);
  const pid_t pid = fork_child();  // dies with this process (interrupts included)
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return run_pair(qp, solver, options, repeat);
  }
  if (pid == 0) {
    ::close(fds[0]);
    std::string out;
    try {
      out = run_pair(qp, solver, options, repeat).dump();
    } catch (const std::exception& e) {
      out = nlohmann::json{{"status", "numerical_error"}, {"message", e.what()}}.dump();
    }
    size_t written = 0;
    while (written < out.size()) {
      const ssize_t w = ::write(fds[1], out.data() + written, out.size() - written);
      if (w <= 0) break;
      written += static_cast<size_t>(w);
    }
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string data;
  const auto start = std::chrono::steady_clock::now();
  bool killed = false;
  while (true) {
    const double left =
        deadline_s -
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (left <= 0) {
      ::kill(pid, SIGKILL);
      killed = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min(left * 1000.0, 1000.0)) + 1);
    if (ready <= 0) continue;
    char buf[65536];
    const ssize_t r = ::read(fds[0], buf, sizeof buf);
    if (r <= 0) break;
    data.append(buf, static_cast<size_t>(r));
  }
  ::close(fds[0]);
  int wstatus = 0;
  ::waitpid(pid, &wstatus, 0);
  forget_child(pid);
  if (killed)
    return {{"status", "time_limit"},
            {"message", "killed after " + std::to_string(deadline_s) +
                            " s: the backend did not stop at the time limit itself"},
            {"time", deadline_s}};
  if (WIFSIGNALED(wstatus))
    return {{"status", "numerical_error"},
            {"message", "the backend crashed (signal " + std::to_string(WTERMSIG(wstatus)) + ")"},
            {"time", 0.0}};
  try {
    return nlohmann::json::parse(data);
  } catch (const nlohmann::json::exception&) {
    return {{"status", "numerical_error"},
            {"message", "no result from the child process"},
            {"time", 0.0}};
  }
}

std::string format_time(double s) {
  char buf[32];
  if (s < 1e-3)
    std::snprintf(buf, sizeof buf, "%.1f us", s * 1e6);
  else if (s < 1)
    std::snprintf(buf, sizeof buf, "%.2f ms", s * 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

std::string cell(const BenchmarkRecord& r) {
  if (r.success) return "ok " + format_time(r.median_time_s);
  return to_string(r.status);  // kInaccurate: the backend said solved, the residuals disagree
}

}  // namespace

std::vector<BenchmarkProblem> collect_benchmark_problems(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && is_qp_file(e.path().string()))
          in_dir.push_back(e.path().string());
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) throw InputError(p, 0, 0, "", "no QP files (.qps, .QPS, .yaml) here");
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::exists(p)) {
      if (!is_qp_file(p))
        throw InputError(p, 0, 0, "", "not a QP file (expected .qps, .QPS, .yaml or .yml)");
      files.push_back(p);
    } else {
      throw InputError(p, 0, 0, "", "no such file or directory");
    }
  }
  std::map<std::string, std::map<std::string, std::optional<double>>> refs;
  std::vector<BenchmarkProblem> problems;
  for (const std::string& f : files) {
    const fs::path path(f);
    const std::string dir = path.parent_path().string();
    if (!refs.count(dir))
      refs[dir] = read_references(path.parent_path().empty() ? "." : path.parent_path());
    const QpFile file = read_qp_file(f);
    BenchmarkProblem p;
    p.name = path.stem().string();
    p.path = f;
    p.num_variables = file.qp.num_variables();
    p.num_constraints = file.qp.num_constraints();
    p.reference_objective = file.reference_objective;
    if (const auto it = refs[dir].find(p.name); it != refs[dir].end() && it->second)
      p.reference_objective = it->second;
    problems.push_back(std::move(p));
  }
  return problems;
}

double shifted_geometric_mean(const std::vector<double>& times, double shift) {
  if (times.empty()) return 0;
  double sum = 0;
  for (double t : times) sum += std::log(t + shift);
  return std::exp(sum / static_cast<double>(times.size())) - shift;
}

std::vector<SolverSummary> summarise(const std::vector<BenchmarkRecord>& records,
                                     const std::vector<std::string>& solvers, size_t num_problems,
                                     double time_limit_s, double shift_s) {
  std::vector<SolverSummary> out;
  for (const std::string& s : solvers) {
    SolverSummary sum;
    sum.solver = s;
    std::vector<double> times;
    for (const BenchmarkRecord& r : records) {
      if (r.solver != s) continue;
      ++sum.problems;
      if (r.success) ++sum.solved;
      times.push_back(r.success ? r.median_time_s : time_limit_s);
    }
    (void)num_problems;
    sum.success_rate = sum.problems ? static_cast<double>(sum.solved) / sum.problems : 0;
    sum.shifted_geomean_s = shifted_geometric_mean(times, shift_s);
    out.push_back(sum);
  }
  double best = kInf;
  for (const SolverSummary& s : out) best = std::min(best, s.shifted_geomean_s);
  for (SolverSummary& s : out) s.normalised_time = best > 0 ? s.shifted_geomean_s / best : 1;
  return out;
}

BenchmarkReport run_benchmark(const std::vector<BenchmarkProblem>& problems,
                              const BenchmarkOptions& options, const BenchmarkProgress& progress) {
  BenchmarkReport report;
  report.options = options;
  report.problems = problems;
  std::vector<const Solver*> solvers;
  if (options.solvers.empty()) {
    solvers = all_solvers();
  } else {
    for (const std::string& name : options.solvers) {
      const Solver* s = name == "auto" ? nullptr : find_solver(name);
      if (!s) {
        std::string list;
        for (const Solver* known : all_solvers())
          list += (list.empty() ? "" : ", ") + known->name();
        throw std::invalid_argument("unknown solver '" + name + "' (known: " + list + ")");
      }
      solvers.push_back(s);
    }
  }
  for (const Solver* s : solvers) report.solvers.push_back(s->name());

  SolverOptions so;
  so.tolerance = options.solver_tolerance > 0 ? options.solver_tolerance : options.tolerance / 10;
  so.accept_tolerance = options.tolerance;  // the success criterion below, applied by solve()
  so.time_limit_s = options.time_limit_s;
  if (std::string bad = invalid_options_reason(so); !bad.empty())
    throw std::invalid_argument("bench-solvers: " + bad);
  if (options.repeat < 1) throw std::invalid_argument("bench-solvers: repeat must be >= 1");
  const double deadline = std::max(1, options.repeat) * (1.2 * options.time_limit_s + 2);
  const size_t total = problems.size() * solvers.size();
  size_t k = 0;
  for (const BenchmarkProblem& p : problems) {
    const QpFile file = read_qp_file(p.path);
    for (const Solver* s : solvers) {
      ++k;
      if (progress) progress(k, total, p.name + " " + s->name());
      const nlohmann::json j = options.isolate
                                   ? run_pair_isolated(file.qp, *s, so, options.repeat, deadline)
                                   : run_pair(file.qp, *s, so, options.repeat);
      BenchmarkRecord r;
      r.problem = p.name;
      r.solver = s->name();
      r.status = status_from_string(j.value("status", "numerical_error"));
      r.message = j.value("message", "");
      r.objective = from_json(j.value("objective", nlohmann::json()));
      r.residuals.primal = from_json(j.value("primal", nlohmann::json()));
      r.residuals.dual = from_json(j.value("dual", nlohmann::json()));
      r.residuals.gap = from_json(j.value("gap", nlohmann::json()));
      r.iterations = j.value("iterations", 0);
      r.median_time_s = j.value("time", 0.0);
      if (p.reference_objective && std::isfinite(r.objective))
        r.relative_error =
            std::abs(r.objective - *p.reference_objective) / (1 + std::abs(*p.reference_objective));
      r.success = r.status == SolverStatus::kSolved && r.residuals.primal <= options.tolerance &&
                  r.residuals.dual <= options.tolerance && r.residuals.gap <= options.tolerance;
      report.records.push_back(std::move(r));
    }
  }
  report.summaries = summarise(report.records, report.solvers, problems.size(),
                               options.time_limit_s, options.shift_s);
  return report;
}

nlohmann::json report_to_json(const BenchmarkReport& report) {
  nlohmann::json summaries = nlohmann::json::array(), results = nlohmann::json::array();
  for (const SolverSummary& s : report.summaries)
    summaries.push_back({{"solver", s.solver},
                         {"solved", s.solved},
                         {"problems", s.problems},
                         {"success_rate", s.success_rate},
                         {"shifted_geomean_s", s.shifted_geomean_s},
                         {"normalised_time", s.normalised_time}});
  for (const BenchmarkRecord& r : report.records)
    results.push_back({{"problem", r.problem},
                       {"solver", r.solver},
                       {"status", to_string(r.status)},
                       {"message", r.message},
                       {"objective", num(r.objective)},
                       {"relative_error", r.relative_error ? num(*r.relative_error) : nullptr},
                       {"primal_residual", num(r.residuals.primal)},
                       {"dual_residual", num(r.residuals.dual)},
                       {"duality_gap", num(r.residuals.gap)},
                       {"iterations", r.iterations},
                       {"median_time_s", r.median_time_s},
                       {"success", r.success}});
  nlohmann::json problems = nlohmann::json::array();
  for (const BenchmarkProblem& p : report.problems)
    problems.push_back(
        {{"name", p.name},
         {"path", p.path},
         {"num_variables", p.num_variables},
         {"num_constraints", p.num_constraints},
         {"reference_objective", p.reference_objective ? num(*p.reference_objective) : nullptr}});
  return {{"tolerance", report.options.tolerance},
          {"solver_tolerance", report.options.solver_tolerance > 0 ? report.options.solver_tolerance
                                                                   : report.options.tolerance / 10},
          {"time_limit_s", report.options.time_limit_s},
          {"repeat", report.options.repeat},
          {"shift_s", report.options.shift_s},
          {"isolated", report.options.isolate},
          {"solvers", summaries},
          {"problems", problems},
          {"results", results}};
}

namespace {

const BenchmarkRecord* find_record(const BenchmarkReport& report, const std::string& problem,
                                   const std::string& solver) {
  for (const BenchmarkRecord& r : report.records)
    if (r.problem == problem && r.solver == solver) return &r;
  return nullptr;
}

}  // namespace

std::string report_to_markdown(const BenchmarkReport& report) {
  std::ostringstream o;
  char buf[256];
  o << "Tolerance " << report.options.tolerance << " (primal, dual residual and duality gap), "
    << "time limit " << report.options.time_limit_s << " s, " << report.problems.size()
    << " problems, shifted geometric mean with shift " << report.options.shift_s << " s.\n\n";
  o << "| solver | solved | success rate | shifted geomean | normalised time |\n";
  o << "| --- | --- | --- | --- | --- |\n";
  for (const SolverSummary& s : report.summaries) {
    std::snprintf(buf, sizeof buf, "| %s | %d/%d | %.1f %% | %s | %.2f |\n", s.solver.c_str(),
                  s.solved, s.problems, 100 * s.success_rate,
                  format_time(s.shifted_geomean_s).c_str(), s.normalised_time);
    o << buf;
  }
  o << "\nPer problem (ok = solved within the tolerance, with the median time; `inaccurate` = the "
       "solver said solved but a residual is above the tolerance):\n\n| problem | n | m |";
  for (const std::string& s : report.solvers) o << " " << s << " |";
  o << "\n| --- | --- | --- |";
  for (size_t i = 0; i < report.solvers.size(); ++i) o << " --- |";
  o << "\n";
  for (const BenchmarkProblem& p : report.problems) {
    o << "| " << p.name << " | " << p.num_variables << " | " << p.num_constraints << " |";
    for (const std::string& s : report.solvers) {
      const BenchmarkRecord* r = find_record(report, p.name, s);
      o << " " << (r ? cell(*r) : "") << " |";
    }
    o << "\n";
  }
  return o.str();
}

std::string report_to_text(const BenchmarkReport& report) {
  std::ostringstream o;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-12s %-14s %-16s %11s %10s %10s %10s %10s %11s\n", "problem",
                "solver", "status", "objective", "rel.err", "primal", "dual", "gap", "time");
  o << buf;
  for (const BenchmarkRecord& r : report.records) {
    std::snprintf(buf, sizeof buf, "%-12s %-14s %-16s %11.4g %10.1e %10.1e %10.1e %10.1e %11s%s\n",
                  r.problem.c_str(), r.solver.c_str(), to_string(r.status), r.objective,
                  r.relative_error ? *r.relative_error : NAN, r.residuals.primal, r.residuals.dual,
                  r.residuals.gap, format_time(r.median_time_s).c_str(), r.success ? "" : "  x");
    o << buf;
  }
  o << "\n";
  std::snprintf(buf, sizeof buf, "%-14s %10s %13s %16s %10s\n", "solver", "solved", "success",
                "shifted geomean", "normalised");
  o << buf;
  for (const SolverSummary& s : report.summaries) {
    std::snprintf(buf, sizeof buf, "%-14s %6d/%-3d %12.1f%% %16s %10.2f\n", s.solver.c_str(),
                  s.solved, s.problems, 100 * s.success_rate,
                  format_time(s.shifted_geomean_s).c_str(), s.normalised_time);
    o << buf;
  }
  return o.str();
}

}  // namespace shelfplan
