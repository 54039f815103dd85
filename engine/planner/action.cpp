#include "engine/planner/action.h"

#include <cmath>
#include <cstdio>

namespace shelfplan {

std::string subgoal_key(const Pose& subgoal) {
  // The rotation as a matrix (no quaternion sign ambiguity), quantised.
  auto q = [](double v, double step) { return static_cast<long>(std::lround(v / step)); };
  const Eigen::Vector3d p = subgoal.translation();
  const Eigen::Matrix3d& r = subgoal.linear();
  std::string key;
  char buf[64];
  for (int i = 0; i < 3; ++i) {
    std::snprintf(buf, sizeof buf, "%ld,", q(p[i], 1e-3));
    key += buf;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      std::snprintf(buf, sizeof buf, "%ld,", q(r(i, j), 1e-2));
      key += buf;
    }
  return key;
}

}  // namespace shelfplan
