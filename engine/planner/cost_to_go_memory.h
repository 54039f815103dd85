#pragma once
// Real-time A*'s learning across the replanning loop (Korf 1990). The loop plans afresh from
// every perceived state, so without memory the object can be sent back and forth between two
// states whose heuristics each prefer the other: in the 2026-12-22 100-task evaluation 40 of
// `ours`' 82 failed tasks revisited a pose they had left (docs/planning.md). RTA* stores, for the
// state it leaves, the second-best f of its successors (what going on from there would cost if
// the chosen move turned out not to help); a later search that reaches that state again uses
// the stored cost-to-go instead of the heuristic's distance when it is larger. Values only grow.
#include <optional>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"

namespace shelfplan {

class CostToGoMemory {
 public:
  struct Options {
    // Two poses this close are the same state (the goal test's tolerances: what the task
    // cannot tell apart either); compared up to the primitive's symmetries.
    double position = 0.015;              // m
    double rotation = 10.0 * M_PI / 180;  // rad
  };
  explicit CostToGoMemory(const Primitive& primitive) : primitive_(primitive) {}
  CostToGoMemory(const Primitive& primitive, const Options& o) : primitive_(primitive), o_(o) {}

  // The largest value stored for a state matching `pose`, if any.
  std::optional<double> lookup(const Pose& pose) const;
  // Raise the value of the state at `pose` to at least `value` (a new entry when none matches).
  void raise(const Pose& pose, double value);
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    Pose pose;
    double value;
  };
  bool same(const Pose& a, const Pose& b) const;

  Primitive primitive_;
  Options o_;
  std::vector<Entry> entries_;
};

}  // namespace shelfplan
