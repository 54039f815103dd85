#pragma once
#include <limits>
// Options shared by the skill executions (HFVC, pick-and-place) and the execution log.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "optim/hfvc/hfvc_synthesis.h"
#include "sim/controller.h"
#include "sim/ik.h"
#include "sim/outcome.h"

namespace shelfplan {

class World;

// The largest pose-estimate noise the command line accepts: a 1 m / 180 deg standard deviation
// is no estimate at all, and much larger values only overflow the pose arithmetic.
constexpr double kMaxPoseNoisePosition = 1.0;   // m
constexpr double kMaxPoseNoiseRotation = M_PI;  // rad

struct SkillOptions {
  // Free motion.
  double joint_speed = 1.0;         // rad/s, largest joint speed of planned joint moves
  double cartesian_speed = 0.08;    // m/s, straight hand moves
  double collision_margin = 0.005;  // m, planning clearance robot-shelf and robot-object
  double entry_clearance = 0.10;    // m, TCP in front of the shelf opening before entering
  // Skip simulating the free motion to the end of the entry line (the joint move and the line
  // in: 70-80 % of an HFVC execution's simulated time): the arm is set there at rest. The
  // approach is still planned and collision-checked; only collisions the planned motion would
  // meet dynamically go unseen. For what-if simulations (the est-primitive scorer), never for
  // labels or the executed actions, which keep the whole motion.
  bool teleport_transit = false;
  // Pick-and-place only, what-ifs only like teleport_transit: skip simulating the transfer (the
  // carry between the lift and the lower, 50-60 % of a pick-and-place's simulated time): arm and
  // object are set at the transfer's end with the object where the hand held it after the lift,
  // then held briefly. The grasp, the lift, the lower, the release and the retreat are
  // simulated; a slip during the transfer itself goes unseen (the transfer is planned and
  // collision-checked either way).
  bool teleport_carry = false;
  // Pick-and-place grasps only: when the arm cannot reach that far back on the grasp's IK branch
  // (a hand tilted down into the middle of the shelf would fold the arm onto its base), the
  // line may start as close as this to the opening; the joint move to it is collision-checked
  // like any other. HFVC pre-contacts keep the full line: allowing it there picked other
  // pre-contact poses than before, and on bench-labels' brick-front-push one whose finger then
  // touched the shelf during the push.
  double min_entry_clearance = 0.03;             // m
  double max_approach_tilt = 60.0 * M_PI / 180;  // rad, hand axis tilt from the contact normal
  // The hand carried rigidly with the object to the subgoal (sim/hfvc_approach.h) must stay this
  // far from the shelf at follow_samples poses (the palm must not scrape the floor), and the arm
  // IK-continuous (at most max_joint_jump rad between 1 cm / 0.05 rad waypoints).
  double follow_margin = 0.008;  // m
  int follow_samples = 4;
  double max_joint_jump = 0.2;  // rad
  // Subgoals in another stable pose (topples: the up axis turns by more than 45 deg): the
  // approach planner (and the generator's carried-hand check) follows the hand with the object
  // over this fraction of the motion only; the execution still aims at the subgoal, guarded by
  // the fault rules. Past its tipping point the object falls the rest of the way by itself, and
  // a hand made to follow it to the end turns 90 deg into the shelf, so with 1 the skill refuses
  // natural topples (a high push on the face away from the fall). 0.5 together with
  // topple_rotation_stiffness laid more topples down on suite100 (docs/sim.md, "Both together");
  // the default since gen-data behaviour 13.
  double topple_follow_fraction = 0.5;
  // The Cartesian controller's rotational stiffness (N m/rad) for topples (the same test as
  // topple_follow_fraction, on the estimated start pose); 0 keeps cartesian.stiffness. The
  // reference's Table 4 gives 300 in rotation as in translation, at which the hand resists the
  // object's turn and the fingertip slides off before the tipping point. Topples only, so that
  // every other HFVC execution (and its label in older data) stays as with the reference's gains;
  // 10 N m/rad for every HFVC skill measured no better (docs/sim.md, "Both together").
  double topple_rotation_stiffness = 10;
  // Approach and contact.
  double precontact_offset = 0.03;   // m off the contact point along its normal
  double approach_speed = 0.03;      // m/s
  double approach_overshoot = 0.03;  // m past the contact point before giving up
  double contact_force = 1.0;        // N on the filtered F/T reading = contact
  // A light object (a 28 g foam brick) slides away under the approaching hand before the F/T
  // reading reaches contact_force: the object moving this far (or turning contact_rotation) from
  // where it stood is contact too (the hand is the only thing that can have moved it).
  double contact_motion = 0.001;               // m
  double contact_rotation = 1.0 * M_PI / 180;  // rad
  // The hand contact the synthesiser assumes: a fingertip touches with a small patch, not a
  // point, so it can resist a little torsion about the normal and the yaw a point push leaves
  // free; hand_patch_points on a circle of hand_patch_radius (<= 1 point: a point contact).
  double hand_patch_radius = 0.005;  // m
  int hand_patch_points = 4;
  // HFVC loop.
  int synthesis_period = 1;  // control steps per re-synthesis (1 = every step)
  double stall_time = 0.1;   // s without improvement of position or rotation = done
  // The stall rule counts only once the command is established: the object has moved
  // establish_motion / establish_rotation from its start, or the hand can do no more — the
  // measured wrench along the commanded force reaches establish_force_fraction of eta_f AND the
  // velocity-controlled target leads the hand by establish_lead_fraction of the controller's
  // bound (it pushes as hard as it will). Never established within establish_time_limit after
  // contact: the skill ends (nothing moved, so not satisfied).
  double establish_force_fraction = 0.8;
  double establish_lead_fraction = 0.8;
  double establish_motion = 0.002;               // m
  double establish_rotation = 1.0 * M_PI / 180;  // rad
  double establish_time_limit = 2.0;             // s
  // The HFVC command (force and velocity) ramps up linearly over this time after contact
  // (0 = at once): a gentle start, and the way tests make a slide whose force takes 1 s to build.
  double command_ramp_time = 0;    // s
  double improve_position = 2e-4;  // m: a smaller decrease is no improvement
  double improve_rotation = 2e-3;  // rad
  double hfvc_time_limit = 8.0;    // s
  // Hand friction the synthesiser assumes, as a fraction of the true finger friction: below 1,
  // the force QP asks for more normal force than the bare minimum, so a hand contact that must
  // stick (top slides) keeps a margin against the controller's tracking errors.
  double hand_friction_factor = 0.5;
  double synthesis_failure_time = 0.2;  // s of consecutive failed syntheses = fault
  // A failed synthesis this close to the subgoal (position and rotation) ends the skill as
  // completed instead.
  double arrived_position = 0.01;              // m
  double arrived_rotation = 5.0 * M_PI / 180;  // rad
  // The commanded hand force (|eta_f|, with the fed-forward reaction scaled alike) is capped here.
  // Near the subgoal the remaining motion is tiny and the force QP asks for spikes (60 N on a
  // bottle 2 mm from its subgoal): joint 5's torque (12 N m) clipped and a reached subgoal became
  // a fault. A larger synthesis is a near-singular spike rather than a plan.
  double max_hand_force = 40.0;  // N
  // The start synthesis (the generator's check, and the skill's before it moves) refuses a
  // command whose press exceeds max_hand_force: the cap would then hold the whole motion below
  // what the synthesis needs (a slender box dragged from its top needs ~68 N not to tip).
  // On since 2026-12-24 (gen-data behaviour 11): over two task suites, 140 tasks, ours solved
  // 56 -> 62 and no-pc 59 -> 64 with it (docs/planning.md).
  bool refuse_start_press_above_cap = true;
  // A pivot (a turn of more than pivot_turn in the same stable pose) is synthesised with the
  // object's angular acceleration bounded per axis (ForceQpOptions::max_angular_acceleration):
  // unbounded, the quasi-dynamic force QP "balances" the tipping moment of the finger's drag by
  // a large predicted turn acceleration and commands a press too light to turn the object
  // (docs/sim.md, "Why pivots fail"). +inf = unbounded, as every other motion.
  double pivot_max_angular_acceleration = std::numeric_limits<double>::infinity();  // rad/s^2
  double pivot_turn = 10.0 * M_PI / 180;                                            // rad
  // After the skill.
  // Before the retreat the hand is braked to rest where it is (a hold on its current pose), at
  // most brake_time_limit: retreating from a hand still moving with the push carried its
  // momentum into the shelf (robot_shelf_collision after successful pushes).
  double brake_speed = 0.005;      // m/s of the TCP = at rest
  double brake_time_limit = 0.25;  // s
  double retreat_distance = 0.02;  // m back along the approach
  double settle_time = 0.3;        // s of holding after a pick-and-place before the retreat
  // The outcome is read once the object has been below these speeds for rest_window, or after
  // rest_time_limit (Outcome::settle_capped).
  double rest_speed = 0.005;                   // m/s
  double rest_angular_speed = 5 * M_PI / 180;  // rad/s
  double rest_window = 0.15;                   // s
  double rest_time_limit = 2.0;                // s
  // Closed fingers (an HFVC contact, any move with the hand shut) can be held shut by the
  // motor's force instead of the 300 N/m position spring: the Panda's gripper is driven through
  // a self-locking spindle, so a real closed finger does not give way to a contact's shear. The
  // spring lets a top slide's drag along the opening axis push one finger 10 mm open while the
  // object stands still (docs/sim.md). Off (0 = the spring): measured on 140 tasks it solved
  // fewer (ours 72 -> 69, no-pc 70 -> 63) with the data and model made with the spring.
  double closed_finger_force = 0;      // N per finger (the Panda hand: 70 N continuous)
  double closed_finger_width = 0.001;  // m per finger: at most this open counts as closed
  // Or, closer to the spindle: closed fingers locked in place (World::set_finger_lock) unless a
  // load above this back-drives them. Force mode leaves the fingers' coupling spring, and a
  // pressing finger whose joint axis is tilted into the contact normal chatters on it: top
  // slides whose hand-object force was zero in most steps while the object stood still
  // (docs/sim.md). 0 = off: measured at 100 N, no-pc 126 -> 133 of the three suites' 240 tasks
  // (suite100 +5, seed 3 -1, seed 2 +3), not yet enough to remake the data and model.
  double closed_finger_lock_force = 0;  // N per finger
  // Pick-and-place.
  double grasp_force = 20;         // N per finger
  double lift_height = 0.04;       // m
  double place_clearance = 0.005;  // m above the placement when the fingers open
  double max_grasp_width = 0.075;  // m, object width the open hand takes (opening 0.08)
  // Faults.
  double shelf_force_limit = 5.0;        // N normal force robot-shelf
  double shelf_depth_limit = 0.003;      // m penetration robot-shelf
  double joint_limit_margin = 0.005;     // rad
  double torque_saturation_time = 0.02;  // s of clipped torques in a row
  // Pose estimate fed to HFVC synthesis: ground truth plus Gaussian noise, unless the caller
  // gives `pose_estimator` (e.g. perception on rendered views), which then replaces both. It is
  // called at most every `pose_estimator_period` s of simulated time (0 = at every synthesis;
  // perception costs ~45 ms, so callers pick a period) and its last answer is used in between,
  // as a real system acts on a stale estimate.
  double pose_noise_position = 0;  // m, per axis
  double pose_noise_rotation = 0;  // rad, per axis
  uint64_t noise_seed = 0;
  std::function<Pose(const World&)> pose_estimator;
  double pose_estimator_period = 0;  // s
  // Logging (CSV time series) every `log_period` steps; 0 = no log.
  int log_period = 0;

  CartesianControllerOptions cartesian;
  JointControllerOptions joint;
  IkOptions ik;
  HfvcOptions hfvc = fast_hfvc_options();
  // shelfplan-gi with pyramid cones: ~45 µs per synthesis, nlopt-slsqp ~0.5 ms, Ipopt ~18 ms
  // (docs/hfvc.md, docs/sim.md).
  // Contact modes: the library's 0.5 mm stick/separation tolerances are far below the
  // pose-estimate error the skill acts on (perception ~0.4 mm median, several mm at worst, and
  // the object's own wobble under the hand), so modes flipped between syntheses; 3 mm here.
  static constexpr double kSkillModeTolerance = 0.003;  // m
  // Exact balance (HfvcOptions::accept_elastic_slack 0): accepting the closest forces within 5 %
  // of the object's weight was measured and lost 3 of 16 solved tasks (docs/sim.md).
  static HfvcOptions fast_hfvc_options() {
    HfvcOptions h;
    h.solver = "shelfplan-gi";
    h.contacts.stick_tolerance = kSkillModeTolerance;
    h.contacts.separation_tolerance = kSkillModeTolerance;
    return h;
  }
  PreconditionThresholds thresholds;
};

struct LogRow {
  double t = 0;
  std::string phase;
  Pose object = Pose::Identity();
  Pose tcp = Pose::Identity();
  Pose target = Pose::Identity();
  Vector6d ft = Vector6d::Zero();
  Eigen::VectorXd q, tau;
  double hand_object_force = 0, robot_shelf_force = 0;
  // The Cartesian controller's command in the TCP frame when it drives the arm (HFVC: the
  // synthesised T = [T_f; T_v], eta_f, eta_v mapped to the TCP frame); cartesian false for
  // joint-space moves. wrench_commanded: the controller's hand wrench (S_v e + S_f f_e - D v);
  // wrench_measured: the wrench the hand applies to the environment (-F/T), both [f; m] TCP.
  bool cartesian = false;
  int n_f = 0;
  Matrix6d T = Matrix6d::Identity();
  Vector6d eta = Vector6d::Zero();  // eta_f (n_f entries) then eta_v
  Vector6d wrench_commanded = Vector6d::Zero(), wrench_measured = Vector6d::Zero();
};

struct ExecutionLog {
  std::vector<LogRow> rows;
  // t, phase, object xyz + quaternion wxyz, tcp xyz + wxyz, target xyz, F/T (6), forces, q, tau,
  // then the command: cartesian, n_f, T (36, row-major), eta (6), commanded and measured wrench.
  std::string to_csv() const;
};

}  // namespace shelfplan
