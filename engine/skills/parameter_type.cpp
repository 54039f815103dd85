#include "engine/skills/parameter_type.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {
namespace {

constexpr const char* kTypeNames[kParameterTypeCount] = {
    "front_slide", "front_push",  "front_pivot", "front_topple", "top_slide",
    "top_push",    "top_pivot",   "top_topple",  "side_slide",   "side_push",
    "side_pivot",  "side_topple", "pick_place"};

}  // namespace

const char* to_string(SkillKind kind) { return kind == SkillKind::kHfvc ? "hfvc" : "pick_place"; }

const char* to_string(ContactSide side) {
  switch (side) {
    case ContactSide::kFront:
      return "front";
    case ContactSide::kTop:
      return "top";
    case ContactSide::kSide:
      return "side";
  }
  return "?";
}

const char* to_string(MotionKind motion) {
  switch (motion) {
    case MotionKind::kSlide:
      return "slide";
    case MotionKind::kPush:
      return "push";
    case MotionKind::kPivot:
      return "pivot";
    case MotionKind::kTopple:
      return "topple";
  }
  return "?";
}

const char* to_string(ParameterType type) { return kTypeNames[static_cast<int>(type)]; }

std::optional<ParameterType> parameter_type_from_string(const std::string& name) {
  for (int i = 0; i < kParameterTypeCount; ++i)
    if (name == kTypeNames[i]) return static_cast<ParameterType>(i);
  return std::nullopt;
}

const std::vector<ParameterType>& all_parameter_types() {
  static const std::vector<ParameterType> all = [] {
    std::vector<ParameterType> v;
    for (int i = 0; i < kParameterTypeCount; ++i) v.push_back(static_cast<ParameterType>(i));
    return v;
  }();
  return all;
}

ParameterType hfvc_type(ContactSide side, MotionKind motion) {
  return static_cast<ParameterType>(4 * static_cast<int>(side) + static_cast<int>(motion));
}

ContactSide contact_side(const Eigen::Vector3d& world_normal, const TypeOptions& o) {
  const Eigen::Vector3d n = world_normal.normalized();
  const double c = std::cos(o.side_angle);
  if (n.z() > c) return ContactSide::kTop;
  if (-n.x() > c) return ContactSide::kFront;  // the opening is at -x (geometry/shelf.h)
  return ContactSide::kSide;
}

bool changes_stable_pose(const Pose& start, const Pose& subgoal, const TypeOptions& o) {
  // The object-frame axis pointing up at the start, seen at the subgoal.
  const Eigen::Vector3d up_obj = start.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double c = (subgoal.linear() * up_obj).z();
  return std::acos(std::clamp(c, -1.0, 1.0)) > o.stable_pose_angle;
}

MotionKind motion_kind(const Pose& start, const Pose& subgoal, const Eigen::Vector3d& world_normal,
                       const TypeOptions& o) {
  const double rot = rotation_angle(start.linear().transpose() * subgoal.linear());
  if (rot > o.rotation_epsilon)
    return changes_stable_pose(start, subgoal, o) ? MotionKind::kTopple : MotionKind::kPivot;
  const Eigen::Vector3d t = subgoal.translation() - start.translation();
  if (t.norm() < 1e-9) return MotionKind::kPush;  // no motion: degenerate, never generated
  const double cos_nt = std::abs(world_normal.normalized().dot(t.normalized()));
  // Closer to orthogonal (angle > 45 deg) = the hand drags the object by friction: slide.
  return cos_nt < std::cos(M_PI / 4) ? MotionKind::kSlide : MotionKind::kPush;
}

}  // namespace shelfplan
