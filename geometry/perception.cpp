#include "geometry/perception.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "geometry/cpu_clock.h"
#include "geometry/oriented_box.h"

namespace shelfplan {

const char* to_string(PerceptionStatus s) {
  switch (s) {
    case PerceptionStatus::kOk:
      return "ok";
    case PerceptionStatus::kNoEnvironment:
      return "no_environment";
    case PerceptionStatus::kNoObject:
      return "no_object";
    case PerceptionStatus::kFitFailed:
      return "fit_failed";
  }
  return "?";
}

std::vector<Plane> environment_planes(const PerceptionResult& r) {
  std::vector<Plane> out;
  for (const auto& p : r.planes) out.push_back(p.plane);
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct CellKey {
  int x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return (static_cast<size_t>(k.x) * 73856093u) ^ (static_cast<size_t>(k.y) * 19349663u) ^
           (static_cast<size_t>(k.z) * 83492791u);
  }
};
CellKey cell_of(const Eigen::Vector3d& p, double size) {
  return {static_cast<int>(std::floor(p.x() / size)), static_cast<int>(std::floor(p.y() / size)),
          static_cast<int>(std::floor(p.z() / size))};
}

// Indices of the largest group of points connected through occupied neighbouring cells.
std::vector<size_t> largest_cluster(const std::vector<Eigen::Vector3d>& pts,
                                    const std::vector<size_t>& idx, double cell) {
  std::unordered_map<CellKey, std::vector<size_t>, CellHash> cells;
  for (size_t i : idx) cells[cell_of(pts[i], cell)].push_back(i);
  std::unordered_map<CellKey, int, CellHash> component;
  std::vector<std::vector<size_t>> clusters;
  for (const auto& [key, members] : cells) {
    if (component.count(key)) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.emplace_back();
    std::vector<CellKey> stack = {key};
    component[key] = id;
    while (!stack.empty()) {
      const CellKey k = stack.back();
      stack.pop_back();
      const auto& m = cells[k];
      clusters[id].insert(clusters[id].end(), m.begin(), m.end());
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const CellKey nk{k.x + dx, k.y + dy, k.z + dz};
            if (!cells.count(nk) || component.count(nk)) continue;
            component[nk] = id;
            stack.push_back(nk);
          }
    }
  }
  size_t best = 0;
  for (size_t c = 1; c < clusters.size(); ++c)
    if (clusters[c].size() > clusters[best].size()) best = c;
  return clusters.empty() ? std::vector<size_t>{} : clusters[best];
}

// Voxel averaging: one point per occupied voxel (the mean), with the viewpoint of its first.
void voxel_average(const LabelledCloud& cloud, const std::vector<size_t>& idx, double voxel,
                   std::vector<Eigen::Vector3d>* pts, std::vector<Eigen::Vector3d>* views) {
  std::unordered_map<CellKey, size_t, CellHash> slot;
  std::vector<int> counts;
  for (size_t i : idx) {
    const Eigen::Vector3d& p = cloud.points[i];
    auto [it, inserted] = slot.try_emplace(cell_of(p, voxel), pts->size());
    if (inserted) {
      pts->push_back(p);
      views->push_back(cloud.camera_centers[cloud.camera_index[i]]);
      counts.push_back(1);
    } else {
      (*pts)[it->second] += p;
      ++counts[it->second];
    }
  }
  for (size_t k = 0; k < pts->size(); ++k) (*pts)[k] /= counts[k];
}

template <typename V>
V stride_subsample(const V& v, size_t max) {
  if (v.size() <= max) return v;
  V out;
  const double step = static_cast<double>(v.size()) / max;
  for (size_t i = 0; i < max; ++i) out.push_back(v[static_cast<size_t>(i * step)]);
  return out;
}

// Moves a face / cap / side that nearly touches a plane onto it.
void snap_to_planes(const std::vector<EnvironmentPlane>& planes, const PerceptionOptions& o,
                    PrimitiveFit* fit) {
  const double cos_max = std::cos(o.snap_max_angle_deg * M_PI / 180);
  for (const auto& ep : planes) {
    if (ep.label != SegmentLabel::kFloor && !o.snap_walls) continue;
    const Plane& pl = ep.plane;
    const Eigen::Matrix3d R = fit->pose.linear();
    const Eigen::Vector3d d = R.transpose() * pl.normal;  // plane normal in the object frame
    const double gap = pl.signed_distance(fit->pose.translation()) - fit->primitive.support(d);
    if (std::abs(gap) > o.snap_distance) continue;
    if (fit->primitive.type == PrimitiveType::kCuboid) {
      int i = 0;
      d.cwiseAbs().maxCoeff(&i);
      if (std::abs(d[i]) < cos_max) continue;
      fit->primitive.size[i] = std::max(o.fit.min_dimension, fit->primitive.size[i] + gap);
      fit->pose.translation() -= 0.5 * gap * pl.normal;
    } else {
      const double c = std::abs(d.z());
      if (c > cos_max) {  // a cap faces the plane: the height grows or shrinks
        fit->primitive.size.z() = std::max(o.fit.min_dimension, fit->primitive.size.z() + gap);
        fit->pose.translation() -= 0.5 * gap * pl.normal;
      } else if (c < std::sin(o.snap_max_angle_deg * M_PI / 180)) {  // the side touches it
        fit->pose.translation() -= gap * pl.normal;
      }
    }
  }
}

}  // namespace

PerceptionResult perceive(const LabelledCloud& cloud, const PerceptionOptions& o) {
  const auto t0 = Clock::now();
  const double cpu0 = thread_cpu_seconds();
  PerceptionResult r;
  EnvironmentEstimate env = segment_environment(cloud, o.environment, o.up);
  r.planes = env.planes;
  r.scene_box = env.scene_box;
  r.labels = env.labels;
  if (env.status != EnvironmentStatus::kOk) {
    r.status = PerceptionStatus::kNoEnvironment;
    r.message = env.message;
    r.total_time_s = seconds_since(t0);
    return r;
  }
  std::vector<size_t> candidates;
  for (size_t i = 0; i < cloud.size(); ++i)
    if (r.labels[i] == SegmentLabel::kNone) candidates.push_back(i);
  const std::vector<size_t> object = largest_cluster(cloud.points, candidates, o.cluster_distance);
  for (size_t i : candidates) r.labels[i] = SegmentLabel::kClutter;
  for (size_t i : object) r.labels[i] = SegmentLabel::kObject;
  r.object_points = static_cast<int>(object.size());
  r.segment_time_s = seconds_since(t0);
  const double cpu1 = thread_cpu_seconds();
  r.segment_cpu_s = cpu1 - cpu0;
  if (r.object_points < o.min_object_points) {
    r.status = PerceptionStatus::kNoObject;
    r.message = "no object: " + std::to_string(r.object_points) + " object points";
    r.total_time_s = seconds_since(t0);
    return r;
  }
  const auto t1 = Clock::now();
  std::vector<Eigen::Vector3d> pts, views;
  voxel_average(cloud, object, o.object_voxel, &pts, &views);
  pts = stride_subsample(pts, o.max_normal_points);
  views = stride_subsample(views, o.max_normal_points);
  const std::vector<Eigen::Vector3d> normals =
      estimate_normals(pts, views, o.normal_neighbours, o.normal_method);
  const std::vector<Plane> planes = environment_planes(r);
  // The robust scale follows the noise measured on the shelf planes.
  FitOptions fo = o.fit;
  fo.robust_scale = std::max(fo.robust_scale, 1.5 * env.noise_sigma);
  r.noise_sigma = env.noise_sigma;
  if (o.allow_cuboid) r.cuboid = fit_cuboid(pts, normals, planes, fo);
  if (o.allow_cylinder) r.cylinder = fit_cylinder(pts, normals, planes, fo);
  const bool use_cylinder =
      r.cylinder.valid &&
      (!r.cuboid.valid || r.cylinder.trimmed_rms < o.cylinder_preference * r.cuboid.trimmed_rms);
  PrimitiveFit chosen = use_cylinder ? r.cylinder : r.cuboid;
  r.fit_time_s = seconds_since(t1);
  r.fit_cpu_s = thread_cpu_seconds() - cpu1;
  if (!chosen.valid) {
    r.status = PerceptionStatus::kFitFailed;
    r.message = "cuboid: " + r.cuboid.message + "; cylinder: " + r.cylinder.message;
    r.total_time_s = seconds_since(t0);
    return r;
  }
  snap_to_planes(r.planes, o, &chosen);
  canonicalise_fit(&chosen, o.up);
  r.primitive = chosen.primitive;
  r.pose = chosen.pose;
  r.total_time_s = seconds_since(t0);
  return r;
}

}  // namespace shelfplan
