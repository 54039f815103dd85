#pragma once
// Statistics of a gen-data directory as the reference's figures 8 and 9 show them: per data
// segment (all data, by object, by parameter type, near a wall / in the middle) the share of the
// data, the precondition success ratio and the ADD between subgoal and reached pose over the
// executions that satisfy the preconditions (mean, median, histogram). Plots through gnuplot
// (pngcairo), run as a subprocess.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "optim/precondition/dataset.h"

namespace shelfplan {

struct SegmentStats {
  std::string name;
  uint64_t executions = 0, satisfied = 0;
  double share = 0;                     // executions / all executions
  double success_ratio = 0;             // satisfied / executions
  double mean_add = 0, median_add = 0;  // m, over satisfied executions
  std::vector<double> adds;             // m, the satisfied executions' ADD
};

struct DataStats {
  uint64_t shards = 0, scenes = 0, executions = 0;
  std::vector<std::pair<std::string, std::vector<SegmentStats>>> panels;  // "all", "object", ...
  std::map<std::string, uint64_t> by_status, by_fault, by_skill;
};

// Adds one shard's executions.
class DataStatsBuilder {
 public:
  void add(const Dataset& data);
  DataStats finish() const;

 private:
  struct Acc {
    uint64_t n = 0, ok = 0;
    std::vector<double> adds;
  };
  std::map<std::string, std::map<std::string, Acc>> acc_;
  DataStats base_;
};

// The figure-8 table as text (one block per panel).
std::string data_stats_table(const DataStats& stats);

struct PlotResult {
  bool ok = true;
  std::string message;
  std::vector<std::string> files;
};
// fig8_success_add.png and fig9_add_histograms.png in `directory` (must exist).
PlotResult write_data_stats_plots(const DataStats& stats, const std::string& directory);

}  // namespace shelfplan
