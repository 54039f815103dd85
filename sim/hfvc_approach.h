#pragma once
// Where the hand goes for an HFVC parameter, decided without stepping a World: the pre-contact
// pose, the hand's tilt and roll, and the arm's IK branch. execute_hfvc (sim/hfvc_skill.h) calls
// exactly this before it moves, so a parameter a filter keeps with plan_hfvc_approach is one the
// skill can approach, and one it drops is one the skill would report as no_approach.
//
// Candidates: hand axis along -normal, then tilted 20/40/60 deg into the shelf (+x) and down,
// then sideways (+-y), four rolls each (SkillOptions::max_approach_tilt bounds the tilt). For
// each, the TCP is placed so that the fingertip's actual touching point — the corner or edge
// of the closed fingertips that is deepest along -normal at that tilt — lands on the contact
// point (the pre-contact pose is SkillOptions::precontact_offset further out along the normal).
// A candidate is kept when, in this order (cheapest first):
//   1. the hand and fingers are collision-free at the pre-contact pose (shelf and object, with
//      SkillOptions::collision_margin) and at the contact pose (shelf; the fingertips, which are
//      at the contact, only must not penetrate);
//   2. the hand, carried rigidly with the object from the start pose to the subgoal (the HFVC
//      hand contact sticks), keeps its palm SkillOptions::follow_margin clear of the shelf
//      (a front push must not scrape the floor) and its fingers out of it;
//   3. the arm reaches the pre-contact pose collision-free (Ceres IK), and from that IK solution
//      the contact pose and the whole carried motion to the subgoal are IK-continuous, within
//      the joint limits (IkOptions::limit_margin) and clear of the shelf — so the roll and the
//      IK branch are chosen for the whole motion, not for the pre-contact pose alone;
//   4. a straight line in through the shelf's open front and a collision-free joint move from
//      the current configuration lead to the pre-contact pose (plan_tcp_approach).
// The first kept candidate wins.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "sim/motion_planning.h"
#include "sim/skill_options.h"

namespace shelfplan {

struct HfvcParameter;

struct HfvcApproach {
  bool feasible = false;
  std::string message;  // why not (the last candidate's reason), or which candidate
  ApproachPlan plan;    // entry + straight line to the pre-contact pose (plan.goal_tcp)
  Pose precontact_tcp = Pose::Identity();
  Pose contact_tcp = Pose::Identity();  // touching point on the contact point
  Pose subgoal_tcp = Pose::Identity();  // the hand once the object is at the subgoal
  Eigen::Vector3d touch_point_tcp = Eigen::Vector3d::Zero();  // TCP frame
  Eigen::VectorXd q_precontact, q_subgoal;                    // the IK branch chosen
  double tilt = 0;                                            // rad, hand axis from -normal
  double roll = 0;  // rad, about the hand axis (frame_from_z)
  int candidate = -1;
  int candidates = 0;                   // generated
  int candidates_ik = 0;                // that passed the cheap checks and went to IK
  std::vector<std::string> rejections;  // one line per rejected candidate, in order
};

// One direction the hand may approach a contact along (world, the TCP's z) and its tilt from
// the contact's -normal.
struct HandAxis {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double tilt = 0;  // rad
};

// The approach directions tried for a contact with outward normal `n` (world), in order:
// straight along -n; tilted into the shelf (+x) or down; tilted into the shelf and down at once;
// sideways either way (so the wrist can lean away from a side wall); 20, 40, 60 deg up to
// `max_tilt`; never from below or from behind the shelf's back. The skill (HfvcApproachPlanner)
// and the planner's reach check (engine/skills/reach_check.h) both use this list.
std::vector<HandAxis> hfvc_hand_axes(const Eigen::Vector3d& n, double max_tilt);

// The fingertip point (TCP frame) that first touches a surface with outward normal `n_tcp`
// (TCP frame) when the hand approaches along -n: the deepest corner of the fingertips, or the
// mean of the corners that tie (an edge, or the tip face's centre when the hand is square on).
Eigen::Vector3d fingertip_touch_point(const Eigen::Vector3d& n_tcp, double finger_opening);

// Plans for one scene (robot, shelf, object pose, current configuration) and many parameters:
// the collision checker is built once (~1 ms), each plan() then costs IK and checks only.
class HfvcApproachPlanner {
 public:
  HfvcApproachPlanner(const PlanningScene& scene, const SkillOptions& options);
  ~HfvcApproachPlanner();
  HfvcApproachPlanner(const HfvcApproachPlanner&) = delete;
  HfvcApproachPlanner& operator=(const HfvcApproachPlanner&) = delete;

  const PlanningScene& scene() const { return scene_; }
  // The parameter's contact is in the object frame at scene().object_pose.
  HfvcApproach plan(const HfvcParameter& parameter) const;

  // Stages 1 and 2 alone (the gripper, no IK), split the way a parameter generator meets them:
  // the first `max_count` candidates (indices into this contact's list, in plan()'s order)
  // whose gripper passes stage 1 at this contact (object frame), which depends on the contact
  // only, and whether one of `candidates` passes stage 2 carried to `subgoal`. plan() runs
  // exactly these checks first.
  std::vector<int> gripper_clear_at_contact(const Eigen::Vector3d& contact_point,
                                            const Eigen::Vector3d& contact_normal,
                                            int max_count = 1 << 30) const;
  bool gripper_clear_when_carried(const Eigen::Vector3d& contact_point,
                                  const Eigen::Vector3d& contact_normal,
                                  const std::vector<int>& candidates, const Pose& subgoal) const;

 private:
  struct CandidatePose;
  struct GripperReport {
    CollisionReport collision;
    const char* stage = "";  // where it collides: "hand at the contact", ...
  };
  std::vector<CandidatePose> candidate_poses(const Eigen::Vector3d& contact_point,
                                             const Eigen::Vector3d& contact_normal) const;
  GripperReport check_at_contact(const CandidatePose& c) const;
  GripperReport check_carried(const CandidatePose& c, const Pose& subgoal) const;
  double fingers() const;

  PlanningScene scene_;
  SkillOptions options_;
  std::unique_ptr<CollisionChecker> checker_;
};

// Whether the motion from `start` to `subgoal` changes the stable pose: the world's up axis,
// seen in the object frame, turns by more than 45 deg.
bool hfvc_is_topple(const Pose& start, const Pose& subgoal);

// Where the hand lets the object go on the way from `start` to `subgoal`: the subgoal itself
// within a stable pose, the pose topple_follow_fraction of the way there for a topple. The
// approach planner carries and checks the hand up to here; generators checking the carried hand
// should too.
Pose hfvc_followed_pose(const Pose& start, const Pose& subgoal, const SkillOptions& options);

// One-off convenience (builds the checker each call).
HfvcApproach plan_hfvc_approach(const PlanningScene& scene, const HfvcParameter& parameter,
                                const SkillOptions& options);

}  // namespace shelfplan
