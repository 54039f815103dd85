#include "engine/planner/failed_attempts.h"

#include <cmath>

namespace shelfplan {

AttemptSignature attempt_signature(const Action& a, const Pose& object_pose) {
  AttemptSignature s;
  s.kind = a.kind;
  s.subgoal = a.subgoal;
  if (a.kind == SkillKind::kHfvc) {
    s.contact = a.contact_world;
  } else if (a.pick_place.grasp) {
    const Pose G = object_pose * a.pick_place.grasp->object_T_tcp;
    s.grasp_tcp = G.translation();
    s.approach = G.linear().col(2);
  }
  return s;
}

bool same_attempt(const AttemptSignature& a, const AttemptSignature& b,
                  const AttemptMatchOptions& o) {
  if (a.kind != b.kind || !poses_within(a.subgoal, b.subgoal, o.position, o.rotation)) return false;
  if ((a.contact - b.contact).norm() > o.position) return false;
  if ((a.grasp_tcp - b.grasp_tcp).norm() > o.position) return false;
  const bool axes = a.approach.squaredNorm() > 0 && b.approach.squaredNorm() > 0;
  return !axes || a.approach.dot(b.approach) >= std::cos(o.rotation);
}

void FailedAttempts::observe(const Pose& perceived) {
  const bool still =
      have_pose_ && poses_within(last_, perceived, o_.still_position, o_.still_rotation);
  if (!still) {
    failed_.clear();
    last_ = perceived;  // the reference pose of the new stay
  } else if (have_pending_) {
    failed_.push_back(pending_);
  }
  have_pose_ = true;
  have_pending_ = false;
}

void FailedAttempts::executing(const Action& action, const Pose& from) {
  pending_ = attempt_signature(action, from);
  have_pending_ = true;
}

}  // namespace shelfplan
