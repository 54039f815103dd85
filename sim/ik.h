#pragma once
// Inverse kinematics as bounded nonlinear least squares (Ceres): a pose residual of one link,
// the joint limits as parameter bounds, a small posture term; several seeds, the first solution
// within tolerance that the caller accepts (e.g. collision-free) wins.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>

#include "geometry/pose.h"
#include "sim/robot_model.h"

namespace shelfplan {

struct IkOptions {
  int num_dofs = 7;                  // the first num_dofs joints move (the Panda's arm)
  double rotation_weight = 0.2;      // m per rad in the residual
  double posture_weight = 1e-2;      // residual weight of (q - posture), per rad
  double limit_margin = 0.02;        // rad kept from every joint limit
  double position_tolerance = 1e-3;  // m
  double rotation_tolerance = 5e-3;  // rad
  // Starts: the given seed, the posture, then uniform random configurations; a start equal to
  // an earlier one (the posture given as the seed) is skipped, not solved twice.
  int seeds = 12;
  uint64_t random_seed = 1;
  int max_iterations = 60;
  // Give up on a start stuck in a local minimum away from the target (sim/ik.cpp StallGuard):
  // its pose error, in units of the tolerances, still above stall_far_factor and fallen by less
  // than stall_min_decrease (a fraction) over the last stall_iterations iterations. Starts that
  // converge never trigger it; false = every start runs to Ceres' own convergence.
  bool abandon_stalled_starts = false;
  double stall_far_factor = 20;
  int stall_iterations = 10;
  double stall_min_decrease = 0.02;
  // Try a few damped least-squares steps from the seed first (joint limits clamped), and take
  // that solution when it converges and is accepted: for the waypoints of a straight line,
  // which start next to their solution, this costs ~10 us against ~0.2 ms per Ceres solve.
  bool local_first = false;
};

enum class IkStatus { kSolved, kNotReached, kRejected };
const char* to_string(IkStatus s);

struct IkResult {
  IkStatus status = IkStatus::kNotReached;
  Eigen::VectorXd q;  // full configuration (unmoved joints copied from the seed)
  double position_error = 0, rotation_error = 0;
  int seeds_tried = 0;  // starts actually solved from (repeats skipped)
  int iterations = 0;   // Ceres iterations over every start and pass (the work done)
  int stalled = 0;      // starts given up as stuck (IkOptions::abandon_stalled_starts)
  std::string message;
  bool ok() const { return status == IkStatus::kSolved; }
};

// `accept` (optional) vetoes solutions, e.g. colliding ones; kRejected = reached but vetoed.
IkResult solve_ik(const RobotModel& model, const Pose& base, int link, const Pose& target,
                  const Eigen::VectorXd& seed, const Eigen::VectorXd& posture,
                  const IkOptions& options = {},
                  const std::function<bool(const Eigen::VectorXd&)>& accept = {});

}  // namespace shelfplan
