#include "engine/planner/goal_frame.h"

#include <algorithm>
#include <array>
#include <limits>

namespace shelfplan {

Pose goal_in_perceived_frame(const Primitive& model, const Pose& goal, const Primitive& perceived) {
  Pose out = goal;
  if (model.type != PrimitiveType::kCuboid || perceived.type != PrimitiveType::kCuboid) {
    // A cylinder's height may differ a little from the model's: rest it on the floor.
    return out;
  }
  std::array<int, 3> perm{0, 1, 2}, best = perm;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double cost = 0;
    for (int i = 0; i < 3; ++i) cost += std::abs(perceived.size[perm[i]] - model.size[i]);
    if (cost < best_cost) best_cost = cost, best = perm;
  } while (std::next_permutation(perm.begin(), perm.end()));
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();  // x_model = m * x_perceived
  for (int i = 0; i < 3; ++i) m(i, best[i]) = 1;
  if (m.determinant() < 0) m.row(2) *= -1;
  out.linear() = goal.linear() * m;
  // Rest the perceived box on the floor at the goal (its height may differ by a few mm).
  const Eigen::Vector3d up_in_object = out.linear().transpose() * Eigen::Vector3d::UnitZ();
  out.translation().z() = perceived.support(-up_in_object);
  return out;
}

}  // namespace shelfplan
