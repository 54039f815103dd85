// estimate_normals (declared in oriented_box.h): PCA over the exact k nearest neighbours, or
// CGAL jet fitting; its own TU because CGAL's point-set processing headers are heavy.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include "geometry/oriented_box.h"

namespace shelfplan {

namespace {

std::vector<Eigen::Vector3d> jet_normals(const std::vector<Eigen::Vector3d>& points, unsigned k) {
  using Kernel = CGAL::Simple_cartesian<double>;
  using PointNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  std::vector<PointNormal> pn;
  pn.reserve(points.size());
  for (const auto& p : points)
    pn.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), Kernel::Vector_3(0, 0, 0));
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
      pn, k,
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointNormal>())
          .normal_map(CGAL::Second_of_pair_property_map<PointNormal>()));
  std::vector<Eigen::Vector3d> out(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    out[i] = Eigen::Vector3d(pn[i].second.x(), pn[i].second.y(), pn[i].second.z());
  return out;
}

// Exact k nearest neighbours (the point itself included, as CGAL's search does) from a uniform
// grid: the candidates in the 3 x 3 x 3 cells around a point are all points within one cell
// size, so when the k-th candidate is nearer than that the answer is exact; otherwise (a sparse
// neighbourhood) every point is searched.
class NeighbourGrid {
 public:
  NeighbourGrid(const std::vector<Eigen::Vector3d>& pts, unsigned k) : pts_(pts) {
    Eigen::Vector3d lo = pts[0], hi = pts[0];
    for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    // Cells holding about 2k points of a surface sampled evenly over the box's largest face.
    const Eigen::Vector3d e = (hi - lo).cwiseMax(1e-9);
    const double area = std::max({e.x() * e.y(), e.y() * e.z(), e.x() * e.z()});
    cell_ = std::max(1e-6, std::sqrt(area * 2.0 * k / static_cast<double>(pts.size())));
    for (size_t i = 0; i < pts.size(); ++i) cells_[key(pts[i])].push_back(i);
  }

  // Indices of the k nearest points to pts[i], nearest first.
  void nearest(size_t i, unsigned k, std::vector<std::pair<double, size_t>>* out) const {
    out->clear();
    const Eigen::Vector3d& p = pts_[i];
    const Key c = key(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Key{c.x + dx, c.y + dy, c.z + dz});
          if (it == cells_.end()) continue;
          for (size_t j : it->second) out->emplace_back((pts_[j] - p).squaredNorm(), j);
        }
    const size_t kk = std::min<size_t>(k, pts_.size());
    if (out->size() >= kk) {
      std::partial_sort(out->begin(), out->begin() + kk, out->end());
      if ((*out)[kk - 1].first <= cell_ * cell_) {
        out->resize(kk);
        return;
      }
    }
    out->clear();
    for (size_t j = 0; j < pts_.size(); ++j) out->emplace_back((pts_[j] - p).squaredNorm(), j);
    std::partial_sort(out->begin(), out->begin() + kk, out->end());
    out->resize(kk);
  }

 private:
  struct Key {
    int64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return static_cast<size_t>(k.x * 73856093) ^ static_cast<size_t>(k.y * 19349663) ^
             static_cast<size_t>(k.z * 83492791);
    }
  };
  Key key(const Eigen::Vector3d& p) const {
    return {static_cast<int64_t>(std::floor(p.x() / cell_)),
            static_cast<int64_t>(std::floor(p.y() / cell_)),
            static_cast<int64_t>(std::floor(p.z() / cell_))};
  }
  const std::vector<Eigen::Vector3d>& pts_;
  double cell_ = 1;
  std::unordered_map<Key, std::vector<size_t>, KeyHash> cells_;
};

std::vector<Eigen::Vector3d> pca_normals(const std::vector<Eigen::Vector3d>& points, unsigned k) {
  const NeighbourGrid grid(points, k);
  std::vector<Eigen::Vector3d> out(points.size(), Eigen::Vector3d::Zero());
  std::vector<std::pair<double, size_t>> nb;
  for (size_t i = 0; i < points.size(); ++i) {
    grid.nearest(i, k, &nb);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& [d, j] : nb) mean += points[j];
    mean /= static_cast<double>(nb.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& [d, j] : nb)
      C.noalias() += (points[j] - mean) * (points[j] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    if (es.info() == Eigen::Success) out[i] = es.eigenvectors().col(0);
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> estimate_normals(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<Eigen::Vector3d>& viewpoints,
                                              unsigned k, NormalMethod method) {
  std::vector<Eigen::Vector3d> out(points.size(), Eigen::Vector3d::UnitZ());
  if (points.size() < 6) return out;
  k = std::clamp<unsigned>(k, 3, static_cast<unsigned>(points.size() - 1));
  const std::vector<Eigen::Vector3d> raw =
      method == NormalMethod::kJet ? jet_normals(points, k) : pca_normals(points, k);
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector3d n = raw[i];
    const double len = n.norm();
    if (!(len > 1e-12)) continue;
    n /= len;
    if (i < viewpoints.size() && n.dot(viewpoints[i] - points[i]) < 0) n = -n;
    out[i] = n;
  }
  return out;
}

}  // namespace shelfplan
