#include "engine/planner/cost_to_go_memory.h"

#include <algorithm>

#include "geometry/symmetry.h"

namespace shelfplan {

bool CostToGoMemory::same(const Pose& a, const Pose& b) const {
  const PoseError e = symmetric_pose_error(primitive_, a, b);
  return e.position <= o_.position && e.rotation <= o_.rotation;
}

std::optional<double> CostToGoMemory::lookup(const Pose& pose) const {
  std::optional<double> best;
  for (const Entry& e : entries_)
    if (same(pose, e.pose)) best = std::max(best.value_or(e.value), e.value);
  return best;
}

void CostToGoMemory::raise(const Pose& pose, double value) {
  for (Entry& e : entries_)
    if (same(pose, e.pose)) {
      e.value = std::max(e.value, value);
      return;
    }
  entries_.push_back({pose, value});
}

}  // namespace shelfplan
