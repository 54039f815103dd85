#pragma once
// Feasibility of hand poses for parameter generation, without a simulation: the hand's
// collision shapes (link 7, hand, fingers from the robot's URDF) against the shelf and the
// object with FCL, the straight entry through the shelf's open front swept with the same
// shapes, and Ceres IK whose solutions must keep the whole arm clear (sim/collision_checker.h).
// Mirrors what the skills do before moving (sim/hfvc_skill.cpp pre-contact candidates,
// SkillRunner::plan_approach, the pick-and-place planner's grasp and place poses), but checks
// only the end poses of the arm, not every waypoint: cheaper, and an optimistic filter.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/skills/skill_parameter.h"
#include "geometry/collision.h"
#include "sim/collision_checker.h"

namespace shelfplan {

// The hand's solids in the TCP frame at a finger opening (m per finger).
class HandShapes {
 public:
  HandShapes(const RobotModel& model, double per_finger);
  // World solids with the TCP at `tcp`; `fingers` false leaves the two fingers out.
  std::vector<CollisionSolid> at(const Pose& tcp, bool fingers = true) const;

 private:
  struct Local {
    CollisionSolid solid;  // pose relative to the TCP
    bool finger = false;
  };
  std::vector<Local> local_;
};

enum class ReachStatus { kOk, kCollides, kUnreachable };

class ReachChecker {
 public:
  ReachChecker(const SkillContext& context, const ReachOptions& reach, const IkOptions& ik);
  ~ReachChecker();

  // The HFVC pre-contact for a contact at world `point` with outward world `normal`: the hand
  // candidates of sim/hfvc_skill.cpp (along -normal, tilted up to max_approach_tilt, 4 rolls),
  // `precontact_offset` off the point, fingers closed. kCollides: every candidate's hand hits
  // the shelf or the object there or on the way in; kUnreachable: no IK solution with the arm
  // clear. `q` receives the solution.
  // `free_poses` (optional) receives the pre-contact TCP poses whose hand was collision-free,
  // the IK-solved one first, at most ReachOptions::max_carried_poses.
  ReachStatus precontact(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                         Eigen::VectorXd* q, std::vector<Pose>* free_poses = nullptr);
  // Whether the closed hand at `tcp` is clear of the shelf (penetration, no margin).
  bool hand_clear_of_shelf(const Pose& tcp) const { return hand_free(tcp, closed_, false, true); }
  // A grasp of the object at the context's pose: hand at `grasp_tcp` with the fingers open,
  // coming from `pregrasp_tcp`; the fingers straddle the object (checked with `finger_margin`).
  ReachStatus grasp(const Pose& pregrasp_tcp, const Pose& grasp_tcp, double finger_margin,
                    Eigen::VectorXd* q);
  // Placing: the object held at `placement`, hand at `place_tcp` and leaving to `post_tcp`; the
  // arm and hand must clear the shelf (the object is in the hand).
  // With ReachOptions::memoize_place, answered from a per-thread memo of earlier checkers whose
  // shelf, robot and options were the same: exactly what it would compute again.
  ReachStatus place(const Pose& place_tcp, const Pose& post_tcp, Eigen::VectorXd* q);
  static constexpr size_t kPlaceMemoCapacity = 50000;  // entries (~0.4 kB each); cleared when full

  int ik_calls() const { return ik_calls_; }

 private:
  bool hand_free(const Pose& tcp, const HandShapes& hand, bool with_object, bool fingers) const;
  bool entry_free(const Pose& tcp, const HandShapes& hand, bool with_object) const;
  bool within_reach(const Pose& tcp) const;
  ReachStatus place_uncached(const Pose& place_tcp, const Pose& post_tcp, Eigen::VectorXd* q);
  std::vector<uint64_t> place_signature() const;
  ReachStatus solve(const Pose& tcp, double per_finger, int mode, double finger_margin,
                    Eigen::VectorXd* q);

  SkillContext context_;
  const RobotModel* model_;
  ReachOptions reach_;
  IkOptions ik_;
  int tcp_link_ = -1;
  HandShapes closed_, open_;
  std::vector<CollisionSolid> shelf_, object_;
  std::unique_ptr<CollisionChecker> checker_;
  std::vector<uint64_t> place_signature_;  // computed at the first place()
  Eigen::Vector3d shoulder_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d link7_in_tcp_ = Eigen::Vector3d::Zero();
  double reach_bound_ = 1e9;  // m, joint 2 to joint 7's origin at most (triangle inequality)
  int ik_calls_ = 0;
};

// Hand poses to try for a contact with outward world normal `n` at `point` (as
// sim/hfvc_skill.cpp): TCP `offset` off the point along n, axis along -n, then tilted towards
// +x and down, then sideways, by 20/40/60 deg up to max_tilt, 4 rolls each.
std::vector<Pose> precontact_hand_poses(const Eigen::Vector3d& point, const Eigen::Vector3d& n,
                                        double offset, double max_tilt);

}  // namespace shelfplan
