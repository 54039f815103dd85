#include "optim/precondition/features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace shelfplan::precondition {
namespace {

constexpr int kPointFeatures = kPositionFeatures + kSegmentFeatures;

bool finite(const Eigen::Vector3f& p) { return p.allFinite(); }

// `want` indices of `have` items: a seeded sample without replacement, or every item plus
// seeded repeats when there are too few.
std::vector<int> subsample(int have, int want, std::mt19937_64& rng) {
  std::vector<int> all(have);
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> out;
  out.reserve(want);
  if (have >= want) {
    for (int i = 0; i < want; ++i) {  // partial Fisher-Yates
      std::uniform_int_distribution<int> pick(i, have - 1);
      std::swap(all[i], all[pick(rng)]);
      out.push_back(all[i]);
    }
    return out;
  }
  out = all;
  std::uniform_int_distribution<int> pick(0, have - 1);
  while (static_cast<int>(out.size()) < want) out.push_back(pick(rng));
  return out;
}

// `centre_pool` > 0: the points are taken as they are (no subsample) and the centres are
// farthest-point sampled among the first `centre_pool` of them only.
EncodedCloud encode_cloud(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<SegmentLabel>* segments, const Eigen::Vector3d& origin,
                          int want, int centers, int neighbours, std::mt19937_64& rng,
                          int centre_pool = 0) {
  EncodedCloud c;
  c.points = want;
  c.centers = centers;
  c.neighbours = neighbours;
  std::vector<int> pick(want);
  if (centre_pool > 0)
    std::iota(pick.begin(), pick.end(), 0);
  else
    pick = subsample(static_cast<int>(points.size()), want, rng);
  c.features.assign(static_cast<size_t>(want) * kPointFeatures, 0.0f);
  std::vector<float> xyz(static_cast<size_t>(want) * 3);
  const Eigen::Vector3f o = origin.cast<float>();
  for (int i = 0; i < want; ++i) {
    const Eigen::Vector3f p = (points[pick[i]] - o) / static_cast<float>(kPositionScale);
    float* f = &c.features[static_cast<size_t>(i) * kPointFeatures];
    for (int a = 0; a < 3; ++a) f[a] = xyz[3 * i + a] = p[a];
    const int seg =
        segments ? static_cast<int>((*segments)[pick[i]]) : static_cast<int>(SegmentLabel::kObject);
    f[3 + std::clamp(seg, 0, kSegmentFeatures - 1)] = 1.0f;
  }
  const std::vector<int> centre =
      farthest_point_sample(xyz, centre_pool > 0 ? centre_pool : want, centers);
  c.neighbour.resize(static_cast<size_t>(centers) * neighbours);
  c.relative.resize(static_cast<size_t>(centers) * neighbours * 3);
  c.center_position.resize(static_cast<size_t>(centers) * 3);
  std::vector<std::pair<float, int>> d(want);
  for (int m = 0; m < centers; ++m) {
    const float* cp = &xyz[3 * centre[m]];
    for (int a = 0; a < 3; ++a) c.center_position[3 * m + a] = cp[a];
    for (int j = 0; j < want; ++j) {
      const float* q = &xyz[3 * j];
      const float dx = q[0] - cp[0], dy = q[1] - cp[1], dz = q[2] - cp[2];
      d[j] = {dx * dx + dy * dy + dz * dz, j};  // ties broken by index: deterministic
    }
    std::partial_sort(d.begin(), d.begin() + neighbours, d.end());
    for (int k = 0; k < neighbours; ++k) {
      const int j = d[k].second;
      const size_t slot = static_cast<size_t>(m) * neighbours + k;
      c.neighbour[slot] = j;
      for (int a = 0; a < 3; ++a) c.relative[3 * slot + a] = xyz[3 * j + a] - cp[a];
    }
  }
  return c;
}

// ModelSizes::joint_cloud: each set subsampled to its own count, the object's first; the centres
// are the object's (farthest-point sampled over the whole cloud they would mostly land on the
// shelf, far from the contact: measured, AUC 0.79), their neighbours from both sets.
EncodedCloud encode_joint_cloud(const StateCloud& state, const Eigen::Vector3d& origin,
                                const ModelSizes& sizes, std::mt19937_64& rng) {
  std::vector<Eigen::Vector3f> points;
  std::vector<SegmentLabel> segments;
  for (int i : subsample(static_cast<int>(state.object_points.size()), sizes.object_points, rng)) {
    points.push_back(state.object_points[i]);
    segments.push_back(SegmentLabel::kObject);
  }
  for (int i : subsample(static_cast<int>(state.environment_points.size()),
                         sizes.environment_points, rng)) {
    points.push_back(state.environment_points[i]);
    segments.push_back(state.environment_segments[i]);
  }
  return encode_cloud(points, &segments, origin, static_cast<int>(points.size()), sizes.centers,
                      sizes.neighbours, rng, sizes.object_points);
}

}  // namespace

std::vector<float> EncodedCloud::position() const {
  std::vector<float> out(static_cast<size_t>(points) * 3);
  for (int i = 0; i < points; ++i)
    for (int a = 0; a < 3; ++a)
      out[3 * i + a] = features[static_cast<size_t>(i) * kPointFeatures + a];
  return out;
}

std::string check_state(const StateCloud& s) {
  if (s.object_points.empty()) return "no object points";
  if (s.environment_points.empty()) return "no environment points";
  if (s.environment_segments.size() != s.environment_points.size())
    return "environment_segments has " + std::to_string(s.environment_segments.size()) +
           " entries for " + std::to_string(s.environment_points.size()) + " points";
  if (!std::all_of(s.object_points.begin(), s.object_points.end(), finite) ||
      !std::all_of(s.environment_points.begin(), s.environment_points.end(), finite))
    return "a point is not finite";
  if (!s.object_pose.matrix().allFinite()) return "the object pose is not finite";
  return "";
}

EncodedState encode_state(const StateCloud& state, const ModelSizes& sizes, uint64_t seed) {
  std::mt19937_64 rng(seed);
  EncodedState e;
  e.object_pose = state.object_pose;
  const Eigen::Vector3d origin = state.object_pose.translation();
  if (sizes.joint_cloud) {
    e.object = encode_joint_cloud(state, origin, sizes, rng);
  } else {
    e.object = encode_cloud(state.object_points, nullptr, origin, sizes.object_points,
                            sizes.centers, sizes.neighbours, rng);
  }
  e.environment = encode_cloud(state.environment_points, &state.environment_segments, origin,
                               sizes.environment_points, sizes.centers, sizes.neighbours, rng);
  return e;
}

std::array<float, kParamFeatures> parameter_features(const Pose& object_pose,
                                                     const HfvcParameter& param) {
  const Eigen::Matrix3d R = object_pose.rotation();
  const Eigen::Vector3d t =
      (param.subgoal.translation() - object_pose.translation()) / kPositionScale;
  const Eigen::Matrix3d dR = param.subgoal.rotation() * R.transpose();  // world-aligned delta
  const Eigen::Vector3d c = R * param.contact_point / kPositionScale;
  const Eigen::Vector3d n = R * param.contact_normal.normalized();
  std::array<float, kParamFeatures> f{};
  for (int a = 0; a < 3; ++a) {
    f[a] = static_cast<float>(t[a]);
    f[3 + a] = static_cast<float>(dR(a, 0));
    f[6 + a] = static_cast<float>(dR(a, 1));
    f[9 + a] = static_cast<float>(c[a]);
    f[12 + a] = static_cast<float>(n[a]);
  }
  return f;
}

std::vector<int> farthest_point_sample(const std::vector<float>& xyz, int n, int count) {
  std::vector<int> out;
  out.reserve(count);
  std::vector<float> best(n, std::numeric_limits<float>::infinity());
  int current = 0;
  for (int m = 0; m < count; ++m) {
    out.push_back(current);
    const float* c = &xyz[3 * current];
    int next = 0;
    float far = -1.0f;
    for (int j = 0; j < n; ++j) {
      const float* q = &xyz[3 * j];
      const float dx = q[0] - c[0], dy = q[1] - c[1], dz = q[2] - c[2];
      best[j] = std::min(best[j], dx * dx + dy * dy + dz * dz);
      if (best[j] > far) far = best[j], next = j;
    }
    current = next;
  }
  return out;
}

void dyn_targets(const EncodedCloud& object, const Pose& object_pose, const Pose& subgoal,
                 const Pose& reached, std::vector<float>* y, std::vector<float>* z) {
  const std::vector<float> xyz = object.position();
  const Eigen::Matrix3d to_sg = subgoal.rotation() * object_pose.rotation().transpose();
  const Eigen::Matrix3d to_re = reached.rotation() * object_pose.rotation().transpose();
  const Eigen::Vector3d shift = (reached.translation() - subgoal.translation()) / kPositionScale;
  y->resize(xyz.size());
  z->resize(xyz.size());
  for (int i = 0; i < object.points; ++i) {
    const Eigen::Vector3d x(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    const Eigen::Vector3d ys = to_sg * x, zs = to_re * x + shift;
    for (int a = 0; a < 3; ++a)
      (*y)[3 * i + a] = static_cast<float>(ys[a]), (*z)[3 * i + a] = static_cast<float>(zs[a]);
  }
}

Pose dyn_reached_pose(const Pose& subgoal, const float output[6]) {
  const Eigen::Vector3d t(output[0], output[1], output[2]);
  const Eigen::Vector3d w(output[3], output[4], output[5]);
  const double angle = w.norm();
  const Eigen::Matrix3d dR = angle > 1e-12 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                           : Eigen::Matrix3d::Identity();
  Pose out = Pose::Identity();
  out.linear() = dR * subgoal.rotation();
  out.translation() = subgoal.translation() + t * kPositionScale;
  return out;
}

}  // namespace shelfplan::precondition
