#include "geometry/primitive_outline.h"

#include <cmath>

namespace shelfplan {

std::vector<Segment3> primitive_outline(const Primitive& prim, const Pose& pose, int rim_segments) {
  std::vector<Segment3> out;
  if (prim.type == PrimitiveType::kCylinder) {
    const double r = prim.radius(), h = prim.height();
    const int n = std::max(4, rim_segments / 4 * 4);
    auto rim = [&](double a, double z) {
      return Eigen::Vector3d(pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
    };
    for (int k = 0; k < n; ++k) {
      const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
      for (const double z : {-h / 2, h / 2}) out.emplace_back(rim(a0, z), rim(a1, z));
      if (k % (n / 4) == 0) out.emplace_back(rim(a0, -h / 2), rim(a0, h / 2));
    }
    return out;
  }
  const Eigen::Vector3d e = 0.5 * prim.size;
  auto corner = [&](int i) {
    return Eigen::Vector3d(pose * Eigen::Vector3d((i & 1) ? e.x() : -e.x(),
                                                  (i & 2) ? e.y() : -e.y(),
                                                  (i & 4) ? e.z() : -e.z()));
  };
  for (int i = 0; i < 8; ++i)
    for (const int bit : {1, 2, 4})
      if (!(i & bit)) out.emplace_back(corner(i), corner(i | bit));
  return out;
}

}  // namespace shelfplan
