// `shelfplan gen-data --out DIR --scenes N --seed S [--shard I/K | --shards K] [--jobs J]
// [--per-scene M]`: the precondition dataset, one HDF5 file per shard (docs/data.md). A shard
// is complete or absent, so running the same command again resumes where it stopped; without
// --shard every shard of the run is made, --jobs J of them at a time in child processes.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/data/gen_data.h"
#include "engine/data/parallel_shards.h"
#include "geometry/catalogue.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

namespace fs = std::filesystem;

std::string duration_text(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, int(s) % 3600 / 60);
  return buf;
}

// Totals over shards, for the summary.
struct Totals {
  uint64_t scenes = 0, executions = 0, positives = 0;
  double cpu_s = 0, render_s = 0, perceive_s = 0, parameters_s = 0, execute_s = 0;
  void add(const ChildProgress& p) {
    scenes += p.scenes_done;
    executions += p.executions_done;
    positives += p.positives;
    cpu_s += p.cpu_s;
    render_s += p.render_s;
    perceive_s += p.perceive_s;
    parameters_s += p.parameters_s;
    execute_s += p.execute_s;
  }
};

ChildProgress progress_of(const ShardResult& r) {
  ChildProgress p;
  p.scenes_done = r.scenes;
  p.scenes_fraction = static_cast<double>(r.scenes);
  p.executions_done = r.executions;
  p.positives = r.positives;
  p.finished = true;
  p.wall_s = r.wall_s;
  p.cpu_s = r.cpu_s;
  p.render_s = r.timing.render_s;
  p.perceive_s = r.timing.perceive_s;
  p.parameters_s = r.timing.parameters_s;
  p.execute_s = r.timing.execute_s;
  return p;
}

class GenDataCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    add_output_directory(app, "--out", out_,
                         "Output directory (created; shards already there are kept)")
        ->required();
    app.add_option("--scenes", o_.scenes, "Scenes over all shards")
        ->required()
        ->check(CLI::Range(uint64_t{1}, uint64_t{100000000}));
    app.add_option("--shard", shard_, "Make only shard I of K (I/K, 0-based; for job arrays)");
    app.add_option("--shards", shards_,
                   "Shards of the run when --shard is not given (default: one per 10 scenes)")
        ->check(CLI::Range(1, 100000));
    app.add_option("--jobs", jobs_, "Shards made at the same time, in child processes")
        ->check(CLI::Range(1, 64));
    app.add_option("--per-scene", o_.per_scene, "Executions sampled per scene")
        ->check(CLI::Range(1u, 10000u));
    app.add_option("--pick-place-fraction", o_.pick_place_fraction,
                   "Share of a scene's executions from pick-and-place parameters")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--goal-steps", o_.goal_steps,
                   "HFVC subgoals per scene like the planner's goal-directed ones (random "
                   "translation up to 1.5x the object's extent, turn up to 35 deg), on top of "
                   "the grid (default 0)")
        ->check(CLI::Range(0u, 64u));
    app.add_flag("--goal-steps-only", o_.goal_steps_only,
                 "Execute only the HFVC parameters of those steps (needs --goal-steps)");
    app.add_option("--repeats", o_.repeats,
                   "Run every sampled parameter this many more times from jittered starts and "
                   "store those labels too (label repeatability, docs/data.md; default 0)")
        ->check(CLI::Range(0u, 64u));
    app.add_option("--repeat-jitter-position", o_.repeat_jitter_position,
                   "Sigma of the repeats' start offset per floor axis (m)")
        ->check(CLI::Range(0.0, 0.05));
    app.add_option("--repeat-jitter-deg", o_.repeat_jitter_rotation_deg,
                   "Sigma of the repeats' start turn about the vertical (deg)")
        ->check(CLI::Range(0.0, 30.0));
    app.add_option("--noise", o_.depth_noise, "Depth noise sigma of the cameras (m)")
        ->check(CLI::Range(0.0, 0.05));
    app.add_option("--object-points", o_.object_points, "Object points stored per scene")
        ->check(CLI::Range(0u, 1000000u));
    app.add_option("--environment-points", o_.environment_points,
                   "Shelf and other points stored per scene")
        ->check(CLI::Range(0u, 1000000u));
    app.add_option("--shelf-types", o_.sampler.shelf_types, "Shelf types to sample (default: all)")
        ->delimiter(',')
        ->check(CLI::IsMember(shelf_type_names()));
    app.add_option("--objects", o_.sampler.objects, "Catalogue objects to sample (default: all)")
        ->delimiter(',')
        ->check(CLI::IsMember(catalogue_names()));
    add_output_file(app, "--progress-file", progress_file_, "(internal) progress of a child shard")
        ->group("");
  }

  int run(const CommonOptions& common) override {
    progress_ = Progress(common.quiet);
    o_.seed = common.seed;
    if (!common.solver.empty()) o_.hfvc_solver = common.solver;
    uint32_t first = 0, last = 0;
    parse_shards(&first, &last);  // a bad --shard is exit 2 before the directory is made
    ensure_output_directory(out_, "--out");
    const auto w0 = std::chrono::steady_clock::now();

    std::vector<uint32_t> todo;
    for (uint32_t i = first; i < last; ++i)
      if (!shard_done(i)) todo.push_back(i);
    const uint32_t skipped = (last - first) - static_cast<uint32_t>(todo.size());
    if (skipped)
      progress_.line("resuming: " + std::to_string(skipped) + " of " +
                     std::to_string(last - first) + " shards already complete");
    uint64_t scenes_todo = 0;
    for (uint32_t i : todo) {
      const ShardRange r = shard_range(o_.scenes, i, o_.shard_count);
      scenes_todo += r.end - r.begin;
    }

    Totals totals;
    int code = kExitOk;
    std::string failure;
    if (jobs_ <= 1 || todo.size() <= 1) {
      for (uint32_t i : todo) {
        const ShardResult r = run_one(i, scenes_todo, totals, w0);
        if (!r.status.ok) {
          code = kExitInternal;
          failure = r.status.message;
          break;
        }
        totals.add(progress_of(r));
      }
    } else {
      const ParallelResult pr = run_children(todo, scenes_todo, w0);
      for (const ChildProgress& p : pr.finished) totals.add(p);
      code = pr.exit_code;
      failure = pr.message;
    }
    progress_.done();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    if (progress_file_.empty())  // a child's totals go to its parent
      summarise(totals, wall, static_cast<uint32_t>(todo.size()), skipped, common);
    if (code != kExitOk) {
      std::fprintf(stderr, "error: %s\n", failure.c_str());
      return code == kExitBadInput ? kExitBadInput : kExitInternal;
    }
    return kExitOk;
  }

 private:
  void parse_shards(uint32_t* first, uint32_t* last) {
    if (o_.goal_steps_only && o_.goal_steps == 0)
      throw InputError("", 0, 0, "--goal-steps-only", "needs --goal-steps N with N >= 1");
    if (!shard_.empty()) {
      std::smatch m;
      if (!std::regex_match(shard_, m, std::regex(R"((\d+)/(\d+))")))
        throw InputError("", 0, 0, "--shard", "expected I/K, got '" + shard_ + "'");
      const unsigned long i = std::stoul(m[1]), k = std::stoul(m[2]);
      if (k == 0 || i >= k || k > 100000)
        throw InputError("", 0, 0, "--shard", "need 0 <= I < K <= 100000, got '" + shard_ + "'");
      o_.shard_count = static_cast<uint32_t>(k);
      *first = static_cast<uint32_t>(i);
      *last = *first + 1;
    } else {
      o_.shard_count = shards_ > 0 ? static_cast<uint32_t>(shards_)
                                   : static_cast<uint32_t>((o_.scenes + 9) / 10);
      *first = 0;
      *last = o_.shard_count;
    }
    if (o_.shard_count > o_.scenes)
      throw InputError("", 0, 0, "--shard",
                       "more shards (" + std::to_string(o_.shard_count) + ") than scenes (" +
                           std::to_string(o_.scenes) + ")");
  }

  std::string shard_path(uint32_t i) const {
    return (fs::path(out_) / shard_file_name(i, o_.shard_count)).string();
  }

  // A shard on disk is complete (atomic rename); it must come from this very run.
  bool shard_done(uint32_t i) const {
    const std::string path = shard_path(i);
    if (!fs::exists(path)) return false;
    DatasetInfo info;
    const DatasetStatus st = read_dataset_info(path, &info);
    if (!st.ok)
      throw InputError(path, 0, 0, "shard",
                       st.message + " (remove it and run the same command again to remake it)");
    if (info.generator != generator_json(o_) || info.shard_index != i)
      throw InputError(path, 0, 0, "generator",
                       "this shard was made by another run (different options or seed); use "
                       "another --out directory");
    return true;
  }

  void remove_stale_temp(uint32_t i) const {
    const std::string prefix = "." + shard_file_name(i, o_.shard_count) + ".tmp-";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out_, ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove(e.path(), ec);
  }

  // scenes_done may be fractional (executions of the current scenes count).
  void show(double scenes_done, uint64_t scenes_todo, uint64_t executions,
            std::chrono::steady_clock::time_point w0, bool force = false) {
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_show_).count();
    if (!force && since < (::isatty(2) ? 0.5 : 30.0)) return;
    last_show_ = now;
    const double t = std::chrono::duration<double>(now - w0).count();
    const double rate = t > 0 ? executions / t : 0;
    const double eta =
        scenes_done > 0 ? t * (static_cast<double>(scenes_todo) / scenes_done - 1) : NAN;
    char buf[160];
    std::snprintf(buf, sizeof buf, "scenes, %llu executions, %.2f exec/s (%.0f/h), ETA %s",
                  static_cast<unsigned long long>(executions), rate, 3600 * rate,
                  duration_text(eta).c_str());
    progress_.step(static_cast<size_t>(scenes_done), scenes_todo, buf);
  }

  ShardResult run_one(uint32_t i, uint64_t scenes_todo, const Totals& before,
                      std::chrono::steady_clock::time_point w0) {
    remove_stale_temp(i);
    const bool child = !progress_file_.empty();
    auto report = [&](const ShardProgress& p) {
      if (child) {
        ChildProgress c;
        c.scenes_done = p.scenes_done;
        c.scenes_fraction = p.fraction * p.scenes_total;
        c.executions_done = p.executions_done;
        write_progress_file(progress_file_, c);
      }
      show(before.scenes + p.fraction * p.scenes_total, scenes_todo,
           before.executions + p.executions_done, w0);
    };
    const ShardResult r = run_shard(o_, i, out_, report);
    if (child && r.status.ok) write_progress_file(progress_file_, progress_of(r));
    if (r.status.ok) progress_.line("wrote " + r.path);
    return r;
  }

  ParallelResult run_children(const std::vector<uint32_t>& todo, uint64_t scenes_todo,
                              std::chrono::steady_clock::time_point w0) {
    const std::string self = fs::read_symlink("/proc/self/exe").string();
    std::vector<ShardJob> jobs;
    for (uint32_t i : todo) {
      ShardJob j;
      j.index = i;
      j.progress_file = (fs::path(out_) / (".progress-" + std::to_string(i))).string();
      j.argv = {self,
                "gen-data",
                "--quiet",
                "--out",
                out_,
                "--scenes",
                std::to_string(o_.scenes),
                "--seed",
                std::to_string(o_.seed),
                "--shard",
                std::to_string(i) + "/" + std::to_string(o_.shard_count),
                "--per-scene",
                std::to_string(o_.per_scene),
                "--progress-file",
                j.progress_file};
      // Doubles through %.17g: the child's generator_json must equal the parent's.
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", o_.pick_place_fraction);
      j.argv.insert(j.argv.end(), {"--pick-place-fraction", buf});
      std::snprintf(buf, sizeof buf, "%.17g", o_.depth_noise);
      j.argv.insert(j.argv.end(),
                    {"--noise", buf, "--object-points", std::to_string(o_.object_points),
                     "--environment-points", std::to_string(o_.environment_points)});
      if (!o_.hfvc_solver.empty()) j.argv.insert(j.argv.end(), {"--solver", o_.hfvc_solver});
      if (o_.goal_steps > 0)
        j.argv.insert(j.argv.end(), {"--goal-steps", std::to_string(o_.goal_steps)});
      if (o_.goal_steps_only) j.argv.push_back("--goal-steps-only");
      if (o_.repeats > 0) {
        j.argv.insert(j.argv.end(), {"--repeats", std::to_string(o_.repeats)});
        std::snprintf(buf, sizeof buf, "%.17g", o_.repeat_jitter_position);
        j.argv.insert(j.argv.end(), {"--repeat-jitter-position", buf});
        std::snprintf(buf, sizeof buf, "%.17g", o_.repeat_jitter_rotation_deg);
        j.argv.insert(j.argv.end(), {"--repeat-jitter-deg", buf});
      }
      auto join = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
        return s;
      };
      if (!o_.sampler.shelf_types.empty())
        j.argv.insert(j.argv.end(), {"--shelf-types", join(o_.sampler.shelf_types)});
      if (!o_.sampler.objects.empty())
        j.argv.insert(j.argv.end(), {"--objects", join(o_.sampler.objects)});
      remove_stale_temp(i);
      jobs.push_back(std::move(j));
    }
    progress_.line("making " + std::to_string(jobs.size()) + " shards, " + std::to_string(jobs_) +
                   " at a time");
    return run_parallel_shards(jobs, jobs_, [&](const std::vector<ChildProgress>& all) {
      double scenes = 0;
      uint64_t executions = 0;
      for (const ChildProgress& p : all) {
        scenes += p.finished ? p.scenes_done : p.scenes_fraction;
        executions += p.executions_done;
      }
      show(scenes, scenes_todo, executions, w0);
    });
  }

  void summarise(const Totals& t, double wall, uint32_t made, uint32_t skipped,
                 const CommonOptions& common) const {
    const double per_hour = wall > 0 ? 3600.0 * t.executions / wall : 0;
    const double positive = t.executions ? static_cast<double>(t.positives) / t.executions : 0;
    std::printf("gen-data     %s: %u shards made, %u already complete (of %u)\n", out_.c_str(),
                made, skipped, o_.shard_count);
    std::printf("made         %llu scenes, %llu executions, %llu satisfied (%.1f %%)\n",
                static_cast<unsigned long long>(t.scenes),
                static_cast<unsigned long long>(t.executions),
                static_cast<unsigned long long>(t.positives), 100 * positive);
    std::printf(
        "speed        %.0f executions/hour (wall %.1f s, %d jobs), %.2f CPU s per execution\n",
        per_hour, wall, jobs_, t.executions ? t.cpu_s / t.executions : 0.0);
    std::printf(
        "stages       render %.1f s, perceive %.1f s, parameters %.1f s, execute %.1f s (summed)\n",
        t.render_s, t.perceive_s, t.parameters_s, t.execute_s);
    if (!common.json_path.empty())
      write_json_file(common.json_path, {{"out", out_},
                                         {"shards_made", made},
                                         {"shards_skipped", skipped},
                                         {"shard_count", o_.shard_count},
                                         {"scenes", t.scenes},
                                         {"executions", t.executions},
                                         {"satisfied", t.positives},
                                         {"wall_s", wall},
                                         {"jobs", jobs_},
                                         {"executions_per_hour", per_hour},
                                         {"cpu_s", t.cpu_s},
                                         {"render_s", t.render_s},
                                         {"perceive_s", t.perceive_s},
                                         {"parameters_s", t.parameters_s},
                                         {"execute_s", t.execute_s}});
  }

  GenDataOptions o_;
  std::string out_, shard_, progress_file_;
  int shards_ = 0, jobs_ = 1;
  Progress progress_{false};
  std::chrono::steady_clock::time_point last_show_{};
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(GenDataCommand, "gen-data",
                           "Generate labelled skill executions (HDF5 shards, resumable)")

}  // namespace shelfplan::cli
