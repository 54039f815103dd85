// `shelfplan label-noise DIR [--skill hfvc|pick_place] [--json OUT]`: how repeatable the labels
// of a gen-data run with --repeats are, and what an oracle that knows the state up to the
// jitter would score on them (engine/data/label_repeatability.h, docs/data.md).
#include <cstdio>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "engine/cli/shard_reading.h"
#include "engine/data/label_repeatability.h"
#include "geometry/input_error.h"

namespace shelfplan::cli {
namespace {

nlohmann::json segment_json(const RepeatabilitySegment& s) {
  nlohmann::json oracle = nlohmann::json::array();
  for (const OraclePoint& o : s.oracle)
    oracle.push_back(
        {{"k", o.k}, {"precision", o.precision}, {"recall", o.recall}, {"accuracy", o.accuracy}});
  return {{"segment", s.name},
          {"executions", s.executions},
          {"first_satisfied", s.first_satisfied},
          {"mixed", s.mixed},
          {"flip_given_satisfied", s.flip_given_satisfied},
          {"flip_given_unsatisfied", s.flip_given_unsatisfied},
          {"pq", s.pq},
          {"bayes_error_bounds", {s.pq, 2 * s.pq}},
          {"oracle_auc", s.auc},
          {"oracle", oracle}};
}

class LabelNoiseCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("dir", dir_, "gen-data output directory made with --repeats R")->required();
    app.add_option("--skill", skill_, "Executions of this skill (default hfvc)")
        ->check(CLI::IsMember({"hfvc", "pick_place"}));
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    LabelRepeatabilityBuilder builder(skill_);
    for_each_shard(dir_, progress, [&](const std::string& file, const Dataset& d) {
      std::string error;
      if (!builder.add(d, &error)) throw InputError(file, 0, 0, "executions/repeat_labels", error);
    });
    const LabelRepeatability r = builder.finish();
    if (r.panels.empty() || r.panels.front().second.empty())
      throw InputError(dir_, 0, 0, "--skill", "no " + skill_ + " executions in the shards");
    std::fputs(label_repeatability_table(r).c_str(), stdout);
    if (!common.json_path.empty()) {
      nlohmann::json panels = nlohmann::json::object();
      for (const auto& [panel, segs] : r.panels) {
        nlohmann::json rows = nlohmann::json::array();
        for (const RepeatabilitySegment& s : segs) rows.push_back(segment_json(s));
        panels[panel] = rows;
      }
      write_json_file(common.json_path,
                      {{"skill", r.skill}, {"repeats", r.repeats}, {"panels", panels}});
    }
    return kExitOk;
  }

 private:
  std::string dir_, skill_ = "hfvc";
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(
    LabelNoiseCommand, "label-noise",
    "How repeatable the labels of a gen-data --repeats run are, and an oracle's scores on them")

}  // namespace shelfplan::cli
