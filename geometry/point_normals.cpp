// estimate_normals (declared in oriented_box.h): CGAL jet fitting, its own TU because CGAL's
// point-set processing headers are heavy.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>

#include <utility>

#include "geometry/oriented_box.h"

namespace shelfplan {

std::vector<Eigen::Vector3d> estimate_normals(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<Eigen::Vector3d>& viewpoints,
                                              unsigned k) {
  using Kernel = CGAL::Simple_cartesian<double>;
  using PointNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  std::vector<Eigen::Vector3d> out(points.size(), Eigen::Vector3d::UnitZ());
  if (points.size() < 6) return out;
  k = std::min<unsigned>(k, static_cast<unsigned>(points.size() - 1));
  std::vector<PointNormal> pn;
  pn.reserve(points.size());
  for (const auto& p : points)
    pn.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), Kernel::Vector_3(0, 0, 0));
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
      pn, k,
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointNormal>())
          .normal_map(CGAL::Second_of_pair_property_map<PointNormal>()));
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector3d n(pn[i].second.x(), pn[i].second.y(), pn[i].second.z());
    const double len = n.norm();
    if (len < 1e-12) continue;
    n /= len;
    if (i < viewpoints.size() && n.dot(viewpoints[i] - points[i]) < 0) n = -n;
    out[i] = n;
  }
  return out;
}

}  // namespace shelfplan
