#pragma once
// How repeatable the labels of a gen-data run with --repeats are. Each execution carries its
// first label and R more, made from starts jittered by about a perception error
// (GenDataOptions::repeats). Two readings:
// - the oracle: q = the share of the R repeats that were satisfied, used as a predictor of the
//   first label. It knows the true state up to the jitter, which is more than a model given the
//   perceived cloud knows, so its precision / recall bound what any learned model can reach on
//   these labels;
// - the irreducible error: with every run of a parameter a Bernoulli(p), the unbiased estimate
//   of E[p(1 - p)] from the R + 1 labels; the Bayes-optimal classifier's error E[min(p, 1 - p)]
//   lies between it and twice it.
#include <cstdint>
#include <string>
#include <vector>

#include "optim/precondition/dataset.h"

namespace shelfplan {

struct OraclePoint {
  int k = 0;  // predicts satisfied when at least k of the R repeats were
  double precision = 0, recall = 0, accuracy = 0;
};

struct RepeatabilitySegment {
  std::string name;
  uint64_t executions = 0, first_satisfied = 0;
  uint64_t mixed = 0;  // executions whose R + 1 labels are not all equal
  // Of the repeats: the share that differ from the first label, given that label.
  double flip_given_satisfied = 0, flip_given_unsatisfied = 0;
  double pq = 0;                    // unbiased estimate of E[p(1 - p)]
  double auc = 0;                   // of q against the first label (ties count half)
  std::vector<OraclePoint> oracle;  // k = 1 .. R
};

struct LabelRepeatability {
  int repeats = 0;
  std::string skill;  // the executions counted ("hfvc" by default)
  std::vector<std::pair<std::string, std::vector<RepeatabilitySegment>>> panels;  // "all", ...
};

class LabelRepeatabilityBuilder {
 public:
  explicit LabelRepeatabilityBuilder(std::string skill = "hfvc") : skill_(std::move(skill)) {}
  // False and *error set when the file has no repeats or another R than the files before.
  bool add(const Dataset& data, std::string* error);
  LabelRepeatability finish() const;

 private:
  struct Row {
    bool first = false;
    int repeats_satisfied = 0;
    std::string type, object;
    bool near_wall = false;
  };
  std::string skill_;
  int repeats_ = 0;
  std::vector<Row> rows_;
};

RepeatabilitySegment repeatability_segment(const std::string& name, const std::vector<bool>& first,
                                           const std::vector<int>& repeats_satisfied, int repeats);

// The table as text: one block per panel.
std::string label_repeatability_table(const LabelRepeatability& r);

}  // namespace shelfplan
