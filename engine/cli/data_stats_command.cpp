// `shelfplan data-stats DIR [--png DIR]`: the reference's figures 8 and 9 for a gen-data
// directory: success ratio and ADD by object, parameter type, near wall / middle; ADD
// histograms (gnuplot, pngcairo).
#include <cstdio>
#include <filesystem>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/cli/shard_reading.h"
#include "engine/data/data_stats.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

class DataStatsCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("dir", dir_, "gen-data output directory")->required();
    add_output_directory(app, "--png", png_,
                         "Write fig8_success_add.png and fig9_add_histograms.png here");
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    DataStatsBuilder builder;
    for_each_shard(dir_, progress, [&](const std::string&, const Dataset& d) { builder.add(d); });
    const DataStats stats = builder.finish();
    std::fputs(data_stats_table(stats).c_str(), stdout);
    if (!png_.empty()) {
      ensure_output_directory(png_, "--png");
      const PlotResult r = write_data_stats_plots(stats, png_);
      if (!r.ok) throw InputError(png_, 0, 0, "--png", r.message);
      for (const std::string& f : r.files) std::printf("wrote %s\n", f.c_str());
    }
    if (!common.json_path.empty()) {
      nlohmann::json panels = nlohmann::json::object();
      for (const auto& [panel, segs] : stats.panels) {
        nlohmann::json rows = nlohmann::json::array();
        for (const SegmentStats& g : segs)
          rows.push_back({{"segment", g.name},
                          {"executions", g.executions},
                          {"satisfied", g.satisfied},
                          {"share", g.share},
                          {"success_ratio", g.success_ratio},
                          {"mean_add_m", g.mean_add},
                          {"median_add_m", g.median_add}});
        panels[panel] = rows;
      }
      write_json_file(common.json_path, {{"shards", stats.shards},
                                         {"scenes", stats.scenes},
                                         {"executions", stats.executions},
                                         {"panels", panels},
                                         {"status", stats.by_status},
                                         {"faults", stats.by_fault},
                                         {"skills", stats.by_skill}});
    }
    return kExitOk;
  }

 private:
  std::string dir_, png_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(
    DataStatsCommand, "data-stats",
    "Figures 8 and 9 of a gen-data directory: success ratio and ADD by segment")

}  // namespace shelfplan::cli
