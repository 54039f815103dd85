#pragma once
// The replanning loop's memory of actions that did not move the object. Re-perceiving after
// such an action shows the same state, so the same plan would be chosen again and fail again
// (the 2026-12-21 100-task evaluation: one pick-and-place per task repeated up to 10 times,
// each ending no_approach). While the perceived pose stays put, the planner's start node does
// not offer an action that matches one already tried from there; once the object moves the
// memory is cleared, since a failure from one pose says little about another.
#include <vector>

#include "engine/planner/action.h"

namespace shelfplan {

// What makes two actions the same attempt, in world coordinates (perception may label the
// primitive's axes differently from one round to the next).
struct AttemptSignature {
  SkillKind kind = SkillKind::kHfvc;
  Pose subgoal = Pose::Identity();                      // subgoal / placement
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();    // HFVC: hand contact point
  Eigen::Vector3d grasp_tcp = Eigen::Vector3d::Zero();  // pick-and-place: TCP at the grasp
  Eigen::Vector3d approach = Eigen::Vector3d::Zero();   // pick-and-place: hand axis at the grasp
};

struct AttemptMatchOptions {
  double position = 0.01;               // m, subgoal, contact and grasp positions
  double rotation = 10.0 * M_PI / 180;  // rad, subgoal rotation and grasp approach axis
};

// `object_pose`: the pose of the state the action was generated at (its primitive's frame).
AttemptSignature attempt_signature(const Action& action, const Pose& object_pose);
bool same_attempt(const AttemptSignature& a, const AttemptSignature& b,
                  const AttemptMatchOptions& o = {});

class FailedAttempts {
 public:
  struct Options {
    double still_position = 0.005;             // m: the object did not move ...
    double still_rotation = 3.0 * M_PI / 180;  // ... rad, between two perceptions
  };
  FailedAttempts() = default;
  explicit FailedAttempts(const Options& o) : o_(o) {}

  // Call with every new perceived pose, before planning from it: forgets everything when the
  // object moved since the last call (then the pending action did move it), otherwise records
  // the action executed from the previous pose as a failed attempt.
  void observe(const Pose& perceived);
  // The action about to be executed from the last observed pose.
  void executing(const Action& action, const Pose& from);
  const std::vector<AttemptSignature>& at_current_pose() const { return failed_; }

 private:
  Options o_;
  bool have_pose_ = false, have_pending_ = false;
  Pose last_ = Pose::Identity();
  AttemptSignature pending_;
  std::vector<AttemptSignature> failed_;
};

}  // namespace shelfplan
