#include "engine/planner/task_suite.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "engine/task_problem.h"
#include "geometry/catalogue.h"
#include "geometry/scene.h"
#include "geometry/symmetry.h"

namespace shelfplan {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Drawn {
  Placement placement;
  bool near_wall = false;
};

// Footprint half extents of the primitive resting as `p` says (yaw included).
Eigen::Vector2d half_footprint(const Primitive& prim, const Placement& p) {
  Placement at_origin = p;
  at_origin.position.setZero();
  Eigen::Vector3d lo, hi;
  world_bounds(prim, placement_pose(prim, at_origin), &lo, &hi);
  return 0.5 * (hi - lo).head<2>();
}

// One placement near a wall that exists (or in the middle); false when it does not fit.
bool draw_placement(const Shelf& shelf, const Primitive& prim, const std::string& stable,
                    bool near_wall, const SuiteOptions& o, std::mt19937_64& rng, Drawn* out) {
  std::uniform_real_distribution<double> u(0, 1);
  Placement p;
  p.stable_pose = stable;
  p.yaw = u(rng) < o.axis_aligned_probability ? 90 * kDeg * std::floor(4 * u(rng))
                                              : (u(rng) * 360 - 180) * kDeg;
  const Eigen::Vector2d half = half_footprint(prim, p);
  const double xr = shelf.depth() / 2 - half.x(), yr = shelf.width() / 2 - half.y();
  if (xr < o.middle_margin || yr < o.middle_margin) return false;
  std::vector<int> walls;  // 0 back, 1 left, 2 right
  if (shelf.walls.back) walls.push_back(0);
  if (shelf.walls.left) walls.push_back(1);
  if (shelf.walls.right) walls.push_back(2);
  if (near_wall && !walls.empty()) {
    const int w = walls[std::uniform_int_distribution<size_t>(0, walls.size() - 1)(rng)];
    const double along = (2 * u(rng) - 1);
    if (w == 0) p.position = {xr - o.wall_gap, along * (yr - o.wall_gap)};
    if (w == 1) p.position = {along * (xr - o.middle_margin), yr - o.wall_gap};
    if (w == 2) p.position = {along * (xr - o.middle_margin), -(yr - o.wall_gap)};
    out->near_wall = true;
  } else {
    p.position = {(2 * u(rng) - 1) * (xr - o.middle_margin),
                  (2 * u(rng) - 1) * (yr - o.middle_margin)};
    out->near_wall = false;
  }
  out->placement = p;
  return placement_violation(shelf, prim, placement_pose(prim, p)).empty();
}

std::string vec(const Eigen::Vector3d& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%.4f, %.4f, %.4f]", v.x(), v.y(), v.z());
  return b;
}

std::string placement_yaml(const Placement& p) {
  char b[200];
  std::snprintf(b, sizeof b, "  position: [%.4f, %.4f]\n  yaw_deg: %.2f\n  stable_pose: %s\n",
                p.position.x(), p.position.y(), p.yaw / kDeg, p.stable_pose.c_str());
  return b;
}

// Two stable poses are the same when some yaw and a symmetry of the shape map one onto the
// other (a box's z- and z+, equal edges; a cylinder's z- and z+).
bool same_stable_pose(const Primitive& prim, const std::string& a, const std::string& b) {
  if (a == b) return true;
  const Symmetries sym = symmetries(prim, 1e-3);
  const Eigen::Matrix3d ra = prim.stable_pose(a).rotation, rb = prim.stable_pose(b).rotation;
  for (int d = 0; d < 360; ++d) {
    const Eigen::Matrix3d yaw =
        Eigen::AngleAxisd(d * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (symmetric_rotation_error(sym, yaw * ra, rb) < 0.5 * kDeg) return true;
  }
  return false;
}

}  // namespace

std::vector<SuiteTask> generate_suite(uint64_t seed, int count, const SuiteOptions& o) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<CatalogueEntry>& cat = catalogue();
  std::vector<SuiteTask> tasks;
  while (static_cast<int>(tasks.size()) < count) {
    const CatalogueEntry& e = cat[std::uniform_int_distribution<size_t>(0, cat.size() - 1)(rng)];
    const std::string type =
        o.shelf_types[std::uniform_int_distribution<size_t>(0, o.shelf_types.size() - 1)(rng)];
    Shelf shelf;
    shelf.type = type;
    shelf.walls = walls_of_type(type);
    const Eigen::Vector3d scale = random_scale(e.primitive.type, rng, o.scale_lo, o.scale_hi);
    const Primitive prim = scaled(e.primitive, scale);
    const std::vector<std::string> stables = prim.stable_pose_names();
    auto pick = [&] {
      return stables[std::uniform_int_distribution<size_t>(0, stables.size() - 1)(rng)];
    };
    const std::string s0 = pick();
    const bool same = u(rng) < o.same_stable_pose_probability;
    std::string s1 = s0;
    if (!same)
      for (int k = 0; k < 50 && same_stable_pose(prim, s0, s1); ++k) s1 = pick();
    Drawn start, goal;
    if (!draw_placement(shelf, prim, s0, u(rng) < o.near_wall_probability, o, rng, &start) ||
        !draw_placement(shelf, prim, s1, u(rng) < o.near_wall_probability, o, rng, &goal))
      continue;
    const Pose ps = placement_pose(prim, start.placement),
               pg = placement_pose(prim, goal.placement);
    const PoseError d = symmetric_pose_error(prim, ps, pg);
    if (d.position + 0.5 * d.rotation < o.min_start_goal_distance) continue;
    const std::string scenario = std::string(start.near_wall ? "wall" : "middle") + "->" +
                                 (goal.near_wall ? "wall" : "middle");
    const bool same_stable = same_stable_pose(prim, s0, s1);
    SuiteTask t;
    char name[64];
    std::snprintf(name, sizeof name, "task_%03zu", tasks.size());
    t.file_name = std::string(name) + ".yaml";
    t.tags = {scenario, same_stable ? "same-stable-pose" : "different-stable-pose"};
    std::string y = "# Drawn by `shelfplan suite --seed " + std::to_string(seed) + "`.\n";
    y += "name: suite-" + std::to_string(seed) + "-" + name + "\n";
    y += "description: " + e.name + " scaled " + vec(scale) + ", " + scenario + ", " + s0 + " -> " +
         s1 + "\n";
    y += "tags: [" + t.tags[0] + ", " + t.tags[1] + "]\n";
    y += "shelf:\n  type: " + type + "\nobject:\n  catalogue: " + e.name +
         "\n  scale: " + vec(scale) + "\n";
    y += "start:\n" + placement_yaml(start.placement);
    y += "goal:\n" + placement_yaml(goal.placement);
    y += "solver: shelfplan-gi  # HFVC synthesis at 1 kHz (~45 us per synthesis)\n";
    y += "seed: " + std::to_string(tasks.size() + 1) + "\n";
    t.yaml = y;
    parse_task_problem(t.yaml, t.file_name);  // throws if the generator wrote a bad file
    tasks.push_back(std::move(t));
  }
  return tasks;
}

}  // namespace shelfplan
