#pragma once
// Reach of the arm over the shelf floor: for the object moved to each cell of a grid on the
// floor (same orientation as given), can the skills get at it? Four kinds, each decided with
// the planners the skills use before they move (sim/hfvc_approach.h, sim/pick_place_skill.h):
//   front: an HFVC contact at the centre of the object's face towards the opening (-x),
//   top:   at the centre of its top face,
//   side:  at the centre of its left (+y) or right (-y) face (either one counts),
//   grasp: a pick-and-place that picks the object and puts it back where it was.
// The HFVC subgoal is a 2 cm push along -normal, so the check includes the hand's motion.
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/scene.h"
#include "geometry/shelf.h"
#include "sim/skill_options.h"

namespace shelfplan {

enum class ReachKind { kFront, kTop, kSide, kGrasp };
constexpr int kNumReachKinds = 4;
const char* to_string(ReachKind k);  // "front", "top", "side", "grasp"

struct ReachOptions {
  double resolution = 0.04;  // m between cell centres
  double push = 0.02;        // m, HFVC subgoal offset along -normal
};

struct ReachCell {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  bool fits = false;  // the object fits there (inside the free space); otherwise not counted
  bool reachable[kNumReachKinds] = {false, false, false, false};
};

struct ReachMap {
  int nx = 0, ny = 0;  // cells along x (depth) and y (width), row-major in y then x
  std::vector<ReachCell> cells;
  int fitting = 0;
  int reachable[kNumReachKinds] = {0, 0, 0, 0};
  double fraction(ReachKind k) const {
    return fitting ? static_cast<double>(reachable[static_cast<int>(k)]) / fitting : 0.0;
  }
  double seconds = 0;  // CPU
};

// `object_pose` gives the orientation and height (its x, y are replaced by each cell's).
// `progress` (optional) is called after each cell with (done, total).
ReachMap compute_reach_map(const Pose& robot_base, const Shelf& shelf, const ObjectSpec& object,
                           const Pose& object_pose, const SkillOptions& skill,
                           const ReachOptions& options,
                           const std::function<void(int, int)>& progress = {});

}  // namespace shelfplan
