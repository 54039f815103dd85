#pragma once
// The analysis-only types of skill parameters (the reference's appendix D.2): an adjective for
// where the robot-object contact is (front: facing the shelf's open front, top, side) and a verb
// for what the subgoal asks (slide / push: translation only, slide when the contact normal is
// closer to orthogonal to the motion than to parallel; pivot / topple: a rotation, topple when
// the stable pose changes). Pick-and-place parameters have their own type. Not used by the
// precondition model; the planner and the data statistics group by them.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace shelfplan {

enum class SkillKind { kHfvc, kPickPlace };
const char* to_string(SkillKind kind);  // "hfvc", "pick_place"

enum class ContactSide { kFront, kTop, kSide };
enum class MotionKind { kSlide, kPush, kPivot, kTopple };
const char* to_string(ContactSide side);   // "front", "top", "side"
const char* to_string(MotionKind motion);  // "slide", "push", "pivot", "topple"

// Values are stable (stored in data sets): side * 4 + motion for HFVC, 12 for pick-and-place.
enum class ParameterType {
  kFrontSlide = 0,
  kFrontPush,
  kFrontPivot,
  kFrontTopple,
  kTopSlide,
  kTopPush,
  kTopPivot,
  kTopTopple,
  kSideSlide,
  kSidePush,
  kSidePivot,
  kSideTopple,
  kPickPlace,
};
constexpr int kParameterTypeCount = 13;
// "front_slide", ..., "side_topple", "pick_place".
const char* to_string(ParameterType type);
std::optional<ParameterType> parameter_type_from_string(const std::string& name);
const std::vector<ParameterType>& all_parameter_types();
ParameterType hfvc_type(ContactSide side, MotionKind motion);

// Thresholds of the classification (both 45 deg: "closer to A than to B").
struct TypeOptions {
  // The contact is on top / in front when its world normal is within this angle of +z / of
  // the opening's direction (-x, shelf frame); otherwise on a side.
  double side_angle = M_PI / 4;
  // The subgoal changes the stable pose when the object axis that points up at the start points
  // more than this away from up at the subgoal.
  double stable_pose_angle = M_PI / 4;
  double rotation_epsilon = 1e-3;  // rad: smaller rotations count as translation only
};

ContactSide contact_side(const Eigen::Vector3d& world_normal, const TypeOptions& options = {});
// Verb of a subgoal reached from `start`, pushed through a contact with outward world normal
// `world_normal`.
MotionKind motion_kind(const Pose& start, const Pose& subgoal, const Eigen::Vector3d& world_normal,
                       const TypeOptions& options = {});
// Whether `subgoal` rests on another face than `start` (the start's up axis tilted > 45 deg).
bool changes_stable_pose(const Pose& start, const Pose& subgoal, const TypeOptions& options = {});

}  // namespace shelfplan
