#include "geometry/environment_segmentation.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>

namespace shelfplan {

const char* to_string(EnvironmentStatus s) {
  switch (s) {
    case EnvironmentStatus::kOk:
      return "ok";
    case EnvironmentStatus::kTooFewPoints:
      return "too_few_points";
    case EnvironmentStatus::kNoFloor:
      return "no_floor";
  }
  return "?";
}

const EnvironmentPlane* EnvironmentEstimate::find(const std::string& name) const {
  for (const auto& p : planes)
    if (p.plane.name == name) return &p;
  return nullptr;
}

namespace {

// Least-squares plane through points: unit normal oriented along `towards`, and offset.
bool fit_plane(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& towards,
               Eigen::Vector3d* normal, double* offset) {
  if (pts.size() < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.dot(towards) < 0) n = -n;
  *normal = n;
  *offset = n.dot(mean);
  return true;
}

// The upright box: CGAL's minimum-area rectangle of the points projected across `up` gives the
// directions, the extents along them and along `up` come from every point. The rectangle is
// computed on the extreme points of a 256 x 256 grid of the projection (the lowest and highest
// point of each column and row): a convex hull of all ~10^5 points costs 45 M instructions, of
// these ~10^3 about 1 M, and the hull changes by less than a grid cell (~2.5 mm on a shelf),
// which moves the directions by a fraction of a degree at most. False when the projection is
// degenerate (fewer than 3 hull points).
bool upright_scene_box(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& up,
                       OrientedBox* box) {
  const Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const auto& p : points) {
    flat.emplace_back(p.dot(e1), p.dot(e2));
    lo = lo.cwiseMin(flat.back());
    hi = hi.cwiseMax(flat.back());
  }
  constexpr int kBins = 256;
  const Eigen::Vector2d cell = ((hi - lo) / kBins).cwiseMax(1e-12);
  // Per column (axis 0) and row (axis 1): indices of the lowest and highest point across it.
  std::vector<std::array<int64_t, 2>> extreme(2 * kBins, {-1, -1});
  for (size_t i = 0; i < flat.size(); ++i)
    for (int a = 0; a < 2; ++a) {
      const int b = std::min(kBins - 1, static_cast<int>((flat[i][a] - lo[a]) / cell[a]));
      auto& e = extreme[a * kBins + b];
      const int other = 1 - a;
      if (e[0] < 0 || flat[i][other] < flat[e[0]][other]) e[0] = static_cast<int64_t>(i);
      if (e[1] < 0 || flat[i][other] > flat[e[1]][other]) e[1] = static_cast<int64_t>(i);
    }
  std::vector<Eigen::Vector2d> candidates;
  for (const auto& e : extreme)
    for (int64_t i : e)
      if (i >= 0) candidates.push_back(flat[i]);
  Eigen::Vector2d size, center, dir;
  if (!min_area_rectangle(candidates, &size, &center, &dir)) return false;
  const Eigen::Vector2d perp(-dir.y(), dir.x());
  double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300, zlo = 1e300, zhi = -1e300;
  for (size_t i = 0; i < flat.size(); ++i) {
    const double u = flat[i].dot(dir), v = flat[i].dot(perp), z = points[i].dot(up);
    ulo = std::min(ulo, u), uhi = std::max(uhi, u);
    vlo = std::min(vlo, v), vhi = std::max(vhi, v);
    zlo = std::min(zlo, z), zhi = std::max(zhi, z);
  }
  const Eigen::Vector2d mid = 0.5 * (ulo + uhi) * dir + 0.5 * (vlo + vhi) * perp;
  const Eigen::Vector3d ax = dir.x() * e1 + dir.y() * e2;
  box->pose = Pose::Identity();
  box->pose.linear().col(0) = ax;
  box->pose.linear().col(1) = up.cross(ax);
  box->pose.linear().col(2) = up;
  box->pose.translation() = mid.x() * e1 + mid.y() * e2 + 0.5 * (zlo + zhi) * up;
  box->size = Eigen::Vector3d(uhi - ulo, vhi - vlo, zhi - zlo);
  return true;
}

struct FaceCandidate {
  EnvironmentPlane plane;
  bool found = false;
};

}  // namespace

EnvironmentEstimate segment_environment(const LabelledCloud& cloud, const EnvironmentOptions& o,
                                        const Eigen::Vector3d& up) {
  EnvironmentEstimate est;
  const size_t n = cloud.size();
  est.labels.assign(n, SegmentLabel::kNone);
  if (n < 100) {
    est.status = EnvironmentStatus::kTooFewPoints;
    est.message = "only " + std::to_string(n) + " points in the scene";
    return est;
  }
  // The smallest 3D box of an L-shaped scene (a floor and one wall) is diagonal, and CGAL's
  // search costs a third of perception; the shelf stands upright, so the upright box is the
  // default and the fallback when CGAL's box has no axis near gravity.
  bool upright = o.upright_box;
  if (!upright) {
    est.scene_box = oriented_bounding_box(cloud.points, o.obb_max_points);
    upright = (est.scene_box.pose.linear().transpose() * up).cwiseAbs().maxCoeff() <
              std::cos(o.max_box_tilt_deg * M_PI / 180);
    est.upright_fallback = upright;
  }
  if (upright && !upright_scene_box(cloud.points, up, &est.scene_box)) {
    est.status = EnvironmentStatus::kTooFewPoints;
    est.message = "the scene's points span no area across gravity";
    return est;
  }
  const Eigen::Matrix3d A = est.scene_box.pose.linear();  // columns: box axes (world)
  const Eigen::Vector3d c = est.scene_box.pose.translation();
  const Eigen::Vector3d h = 0.5 * est.scene_box.size;
  // The face search runs on an even subsample; every point is labelled at the end.
  const size_t stride = std::max<size_t>(1, n / std::max<size_t>(o.search_max_points, 1));
  std::vector<size_t> sample;
  for (size_t i = 0; i < n; i += stride) sample.push_back(i);
  std::vector<Eigen::Vector3d> q(sample.size());  // box-frame coordinates
  std::vector<Eigen::Vector3d> ray(sample.size());
  for (size_t k = 0; k < sample.size(); ++k) {
    const size_t i = sample[k];
    q[k] = A.transpose() * (cloud.points[i] - c);
    ray[k] = cloud.points[i] - cloud.camera_centers[cloud.camera_index[i]];
  }
  const double scale = static_cast<double>(stride);  // counts per sampled point

  // Shelf directions from gravity and the cameras: "into the shelf" is from the mean camera
  // centre towards the box centre, horizontally.
  Eigen::Vector3d cam_mean = Eigen::Vector3d::Zero();
  for (const auto& cc : cloud.camera_centers) cam_mean += cc;
  if (!cloud.camera_centers.empty()) cam_mean /= static_cast<double>(cloud.camera_centers.size());
  Eigen::Vector3d into = c - cam_mean;
  into -= into.dot(up) * up;
  if (into.norm() < 1e-9) into = up.unitOrthogonal();
  into.normalize();
  const Eigen::Vector3d left = up.cross(into);

  const int bins = std::max(1, static_cast<int>(std::ceil(o.band / o.bin)));
  std::vector<FaceCandidate> faces;
  // Pass 0 measures the depth noise on the floor (the largest, cleanest surface); pass 1
  // finds every plane with an inlier distance of max(inlier_distance, inlier_sigmas * sigma).
  double floor_sigma = 0, floor_offset = 0;
  Eigen::Vector3d floor_normal = up;
  double inlier_distance = o.inlier_distance;
  for (int pass = 0; pass < 2; ++pass)
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = -1; side <= 1; side += 2) {
        const Eigen::Vector3d inward = -side * A.col(axis);  // into the box
        // Name the face by the world direction its inward normal is closest to.
        struct Named {
          const char* name;
          Eigen::Vector3d inward;
        };
        const Named names[] = {{"floor", up},   {"top", -up},    {"back", -into},
                               {"left", -left}, {"right", left}, {"front", into}};
        const Named* best = &names[0];
        for (const auto& nm : names)
          if (nm.inward.dot(inward) > best->inward.dot(inward)) best = &nm;
        if (best->inward.dot(inward) < std::cos(30.0 * M_PI / 180)) continue;  // tilted: no name
        if (std::string(best->name) == "front") continue;  // the shelf is open at the front
        if (pass == 0 && std::string(best->name) != "floor") continue;
        // Band points seen from the inner side of the face (ray against the inward normal):
        // the object's own faces that touch the box face look outwards and are skipped.
        std::vector<size_t> band;  // indices into the sample
        std::vector<int> hist(bins, 0);
        for (size_t k = 0; k < sample.size(); ++k) {
          const double depth = side > 0 ? h[axis] - q[k][axis] : q[k][axis] + h[axis];
          if (depth < 0 || depth >= o.band) continue;
          if (ray[k].dot(inward) >= 0) continue;
          band.push_back(k);
          ++hist[std::min(bins - 1, static_cast<int>(depth / o.bin))];
        }
        if (band.empty()) continue;
        // The shelf surface is the densest 3-bin window.
        int peak = 0, peak_count = -1;
        for (int b = 0; b < bins; ++b) {
          int s = hist[b] + (b > 0 ? hist[b - 1] : 0) + (b + 1 < bins ? hist[b + 1] : 0);
          if (s > peak_count) peak = b, peak_count = s;
        }
        const double d0 = (peak + 0.5) * o.bin;
        std::vector<Eigen::Vector3d> pts;
        for (size_t k : band) {
          const double depth = side > 0 ? h[axis] - q[k][axis] : q[k][axis] + h[axis];
          if (std::abs(depth - d0) < 1.5 * o.bin + o.inlier_distance)
            pts.push_back(cloud.points[sample[k]]);
        }
        Eigen::Vector3d normal;
        double offset = 0;
        if (!fit_plane(pts, inward, &normal, &offset)) continue;
        // Refit on the inliers of the first fit.
        for (int iter = 0; iter < 2; ++iter) {
          std::vector<Eigen::Vector3d> in;
          for (size_t k : band) {
            const Eigen::Vector3d& p = cloud.points[sample[k]];
            if (std::abs(normal.dot(p) - offset) < inlier_distance) in.push_back(p);
          }
          if (!fit_plane(in, inward, &normal, &offset)) break;
          pts.swap(in);
        }
        double sigma = 0;  // robust spread of the points near the plane
        {
          std::vector<double> near;
          for (size_t k : band) {
            const double d = std::abs(normal.dot(cloud.points[sample[k]]) - offset);
            if (d < 2.5 * inlier_distance) near.push_back(d);
          }
          if (!near.empty()) {
            std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
            sigma = 1.4826 * near[near.size() / 2];
          }
        }
        if (pass == 0) {
          floor_normal = normal;
          floor_offset = offset;
          floor_sigma = sigma;
          inlier_distance = std::max(o.inlier_distance, o.inlier_sigmas * floor_sigma);
          continue;
        }
        // A wall seen head-on spreads more along its normal than the obliquely seen floor: its
        // own inlier distance follows its own spread (measured in the narrow window above).
        const double plane_inlier = std::max(inlier_distance, o.inlier_sigmas * sigma);
        if (plane_inlier > inlier_distance) {
          std::vector<Eigen::Vector3d> in;
          for (size_t k : band) {
            const Eigen::Vector3d& p = cloud.points[sample[k]];
            if (std::abs(normal.dot(p) - offset) < plane_inlier) in.push_back(p);
          }
          if (fit_plane(in, inward, &normal, &offset)) pts.swap(in);
        }
        // The surface must face into the box like the face does (a strip of the floor near a
        // side face is not a wall).
        if (normal.dot(inward) < std::cos(o.max_plane_tilt_deg * M_PI / 180)) continue;
        // Walls (not the top, which the cameras see at a grazing angle) are upright and flat:
        // see EnvironmentOptions::max_wall_tilt_deg.
        const bool is_wall = std::string(best->name) != "floor" && std::string(best->name) != "top";
        if (is_wall && (std::abs(normal.dot(up)) > std::sin(o.max_wall_tilt_deg * M_PI / 180) ||
                        sigma > o.max_wall_spread + o.max_wall_spread_floor_factor * floor_sigma))
          continue;
        // A wall bounds the floor: floor seen beyond it means this is an object's face (an
        // object standing at the edge of a shelf without that wall).
        if (std::string(best->name) != "floor") {
          size_t beyond = 0, floor_points = 0;
          for (size_t k = 0; k < sample.size(); ++k) {
            const Eigen::Vector3d& p = cloud.points[sample[k]];
            if (std::abs(floor_normal.dot(p) - floor_offset) >= inlier_distance) continue;
            ++floor_points;
            beyond += normal.dot(p) - offset < -plane_inlier;
          }
          if (beyond > std::max<size_t>(20, static_cast<size_t>(o.max_floor_beyond * floor_points)))
            continue;
        }
        FaceCandidate f;
        f.plane.plane = {best->name, normal, offset};
        f.plane.label = label_of_shelf_part(best->name);
        f.plane.inlier_distance = plane_inlier;
        f.plane.noise_sigma = sigma;
        f.plane.inliers = static_cast<int>(scale * pts.size());
        double ss = 0;
        for (const auto& p : pts) ss += std::pow(normal.dot(p) - offset, 2);
        f.plane.rms = pts.empty() ? 0 : std::sqrt(ss / pts.size());
        // Coverage of the face rectangle by inliers on a coarse grid.
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = std::max(1, static_cast<int>(2 * h[u] / o.coverage_cell));
        const int nv = std::max(1, static_cast<int>(2 * h[v] / o.coverage_cell));
        std::vector<char> cells(static_cast<size_t>(nu) * nv, 0);
        size_t occupied = 0;
        for (const auto& p : pts) {
          const Eigen::Vector3d b = A.transpose() * (p - c);
          const int iu = std::clamp(static_cast<int>((b[u] + h[u]) / (2 * h[u]) * nu), 0, nu - 1);
          const int iv = std::clamp(static_cast<int>((b[v] + h[v]) / (2 * h[v]) * nv), 0, nv - 1);
          char& cell = cells[static_cast<size_t>(iu) * nv + iv];
          occupied += !cell;
          cell = 1;
        }
        f.plane.coverage = static_cast<double>(occupied) / cells.size();
        f.found = f.plane.inliers >= o.min_plane_points &&
                  pts.size() >= o.min_peak_fraction * static_cast<double>(band.size()) &&
                  f.plane.coverage >= o.min_coverage;
        if (f.found) faces.push_back(f);
      }
    }
  // Floor first, then the walls, in a fixed order.
  const char* order[] = {"floor", "back", "left", "right", "top"};
  for (const char* name : order)
    for (const auto& f : faces)
      if (f.plane.plane.name == name) {
        est.planes.push_back(f.plane);
        break;
      }
  if (!est.find("floor")) {
    est.status = EnvironmentStatus::kNoFloor;
    est.message = "no floor plane found in the scene";
  }
  est.noise_sigma = floor_sigma;
  // Labels: near a plane -> that plane; behind any plane (outside the free space) -> clutter.
  for (size_t i = 0; i < n; ++i) {
    double nearest = 1e300;
    for (const auto& p : est.planes) {
      const double d = std::abs(p.plane.signed_distance(cloud.points[i]));
      if (d < p.inlier_distance && d < nearest) {
        nearest = d;
        est.labels[i] = p.label;
      }
    }
    if (est.labels[i] != SegmentLabel::kNone) continue;
    for (const auto& p : est.planes)
      if (p.plane.signed_distance(cloud.points[i]) < 0) est.labels[i] = SegmentLabel::kClutter;
  }
  return est;
}

}  // namespace shelfplan
