#include "engine/data/label_repeatability.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "optim/precondition/evaluation.h"

namespace shelfplan {

bool LabelRepeatabilityBuilder::add(const Dataset& data, std::string* error) {
  for (const ExecutionRecord& e : data.executions) {
    if (e.skill != skill_) continue;
    const int r = static_cast<int>(e.repeat_labels.size());
    if (r == 0) {
      *error = "no repeat labels (make the data with gen-data --repeats R)";
      return false;
    }
    if (repeats_ != 0 && r != repeats_) {
      *error = std::to_string(r) + " repeats per execution, " + std::to_string(repeats_) +
               " in the files before";
      return false;
    }
    repeats_ = r;
    Row row;
    row.first = e.label;
    row.repeats_satisfied = static_cast<int>(std::count_if(
        e.repeat_labels.begin(), e.repeat_labels.end(), [](uint8_t l) { return l != 0; }));
    row.type = e.type;
    row.object = data.scenes[e.scene].object;
    row.near_wall = data.scenes[e.scene].near_wall;
    rows_.push_back(std::move(row));
  }
  return true;
}

namespace {

// The oracle's q (share of the repeats satisfied) against the first label, as eval-model scores.
std::vector<precondition::ScoredExample> oracle_scores(const std::vector<bool>& first,
                                                       const std::vector<int>& rs, int repeats) {
  std::vector<precondition::ScoredExample> xs(first.size());
  for (size_t i = 0; i < first.size(); ++i) {
    xs[i].p = static_cast<double>(rs[i]) / repeats;
    xs[i].label = first[i];
  }
  return xs;
}

}  // namespace

RepeatabilitySegment repeatability_segment(const std::string& name, const std::vector<bool>& first,
                                           const std::vector<int>& rs, int repeats) {
  RepeatabilitySegment s;
  s.name = name;
  s.executions = first.size();
  double flips_pos = 0, flips_neg = 0, pq = 0;
  const int m = repeats + 1;
  for (size_t i = 0; i < first.size(); ++i) {
    const int satisfied = rs[i] + (first[i] ? 1 : 0);
    if (first[i]) {
      ++s.first_satisfied;
      flips_pos += repeats - rs[i];
    } else {
      flips_neg += rs[i];
    }
    if (satisfied != 0 && satisfied != m) ++s.mixed;
    pq += static_cast<double>(satisfied) * (m - satisfied) / (static_cast<double>(m) * (m - 1));
  }
  const double npos = static_cast<double>(s.first_satisfied);
  const double nneg = static_cast<double>(s.executions - s.first_satisfied);
  s.flip_given_satisfied = npos > 0 ? flips_pos / (npos * repeats) : 0;
  s.flip_given_unsatisfied = nneg > 0 ? flips_neg / (nneg * repeats) : 0;
  s.pq = s.executions ? pq / static_cast<double>(s.executions) : 0;
  const auto xs = oracle_scores(first, rs, repeats);
  s.auc = precondition::roc_auc(xs);
  for (int k = 1; k <= repeats; ++k) {
    // q >= k / R, with the threshold between two of q's values.
    const precondition::BinaryMetrics b = precondition::binary_metrics(xs, (k - 0.5) / repeats);
    s.oracle.push_back({k, b.precision, b.recall, b.accuracy});
  }
  return s;
}

LabelRepeatability LabelRepeatabilityBuilder::finish() const {
  LabelRepeatability r;
  r.repeats = repeats_;
  r.skill = skill_;
  using Key = std::string (*)(const Row&);
  const std::vector<std::pair<std::string, Key>> panels = {
      {"all", [](const Row&) { return std::string("all"); }},
      {"type", [](const Row& w) { return w.type; }},
      {"wall", [](const Row& w) { return std::string(w.near_wall ? "near wall" : "middle"); }},
      {"object", [](const Row& w) { return w.object; }}};
  for (const auto& [panel, key] : panels) {
    std::map<std::string, std::pair<std::vector<bool>, std::vector<int>>> groups;
    for (const Row& w : rows_) {
      auto& g = groups[key(w)];
      g.first.push_back(w.first);
      g.second.push_back(w.repeats_satisfied);
    }
    std::vector<RepeatabilitySegment> segs;
    for (const auto& [name, g] : groups)
      segs.push_back(repeatability_segment(name, g.first, g.second, repeats_));
    r.panels.emplace_back(panel, std::move(segs));
  }
  return r;
}

std::string label_repeatability_table(const LabelRepeatability& r) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s executions, each run 1 + %d times (first label; repeats from jittered "
                "starts)\n",
                r.skill.c_str(), r.repeats);
  out += buf;
  const int k = (r.repeats + 1) / 2;  // the oracle's majority point
  for (const auto& [panel, segs] : r.panels) {
    std::snprintf(buf, sizeof buf,
                  "\n%-18s %6s %6s %6s %7s %7s %7s %6s   oracle k>=%d: %6s %6s %6s\n",
                  panel.c_str(), "execs", "sat%", "mixed%", "flip|1", "flip|0", "pq", "AUC", k,
                  "acc", "prec", "rec");
    out += buf;
    for (const RepeatabilitySegment& s : segs) {
      const OraclePoint& o = s.oracle.at(k - 1);
      std::snprintf(buf, sizeof buf,
                    "%-18s %6llu %6.1f %6.1f %7.3f %7.3f %7.3f %6.3f   %13s %6.1f %6.1f %6.1f\n",
                    s.name.c_str(), static_cast<unsigned long long>(s.executions),
                    s.executions ? 100.0 * s.first_satisfied / s.executions : 0.0,
                    s.executions ? 100.0 * s.mixed / s.executions : 0.0, s.flip_given_satisfied,
                    s.flip_given_unsatisfied, s.pq, s.auc, "", 100 * o.accuracy, 100 * o.precision,
                    100 * o.recall);
      out += buf;
    }
  }
  return out;
}

}  // namespace shelfplan
