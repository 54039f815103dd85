#pragma once
// Execution of one HFVC skill parameter (appendix B.1/B.3 of the reference): move to a
// pre-contact pose off the contact point along its normal (collision-free, entering through the
// shelf's open front), approach until the force reading detects contact, then re-synthesise the
// HFVC command from the estimated object pose (optim/hfvc) and follow it with the Cartesian
// controller until neither the position nor the rotation error to the subgoal has improved for
// SkillOptions::stall_time, or a time limit or fault. The hand then retreats, the object settles
// and the outcome is read (sim/outcome.h).
#include <string>

#include "geometry/pose.h"
#include "sim/outcome.h"
#include "sim/skill_options.h"
#include "sim/world.h"

namespace shelfplan {

struct HfvcParameter {
  std::string label;
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();     // object frame, on the surface
  Eigen::Vector3d contact_normal = -Eigen::Vector3d::UnitX();  // object frame, outward
  Pose subgoal = Pose::Identity();                             // world
};

// Runs in `world` from its current state (callers restore a snapshot first to try many
// parameters from the same state). `log` may be null.
Outcome execute_hfvc(World& world, const HfvcParameter& parameter, const SkillOptions& options,
                     ExecutionLog* log = nullptr);

// The synthesis problem execute_hfvc solves: sim/hfvc_skill_problem.h.

// The hand-object friction the synthesiser is told: `factor` times the pads' true friction, so
// the force QP keeps a margin of normal force, but above the object-shelf friction whenever the
// pads have more (else a top slide would be infeasible on paper only).
double assumed_hand_friction(double finger_friction, double env_friction, double factor);

// The hand command of an optim/hfvc command, mapped from its hand frame H to the TCP frame.
HandCommand hand_command_from_hfvc(const HfvcCommand& command, const Pose& tcp_pose);

}  // namespace shelfplan
