#pragma once
// Hybrid force-velocity control (HFVC) synthesis, appendix B.2 of the reference (after Hou and
// Mason, ICRA 2019) with maximum velocity control:
//   1. contacts and modes (contacts.h), fixed when the synthesiser is built;
//   2. velocity QP (1) → v_o, v_h, with v_h scaled to the speed limits (velocity_qp.h);
//   3. force direction T_f ⟂ v_h closest to the hand normal, T = [T_f; T_v] (force_direction.h);
//   4. force QP (2) → contact forces, η_f and the reactions (force_qp.h).
// Every QP goes through the solver layer (optim/solver_registry.h). The result's diagnostics are
// recomputed here from the decoded forces and velocities, not taken from the solver, and an `ok`
// command satisfies all of them within HfvcOptions::check_tolerance.
//
// Frames: v_o is the object body twist in O (centroid frame); v_h, T, η are in the hand frame H
// (HandContact::object_from_hand: origin at the contact point, z into the object); forces in
// the command are forces on the object in world coordinates. HfvcCommand::hand_frame gives
// W_T_H so a controller can map the command to its own end-effector frame.
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/primitive.h"
#include "geometry/shelf.h"
#include "optim/hfvc/contacts.h"
#include "optim/hfvc/force_qp.h"
#include "optim/hfvc/velocity_qp.h"
#include "optim/solver.h"

namespace shelfplan {

// The physical input of one synthesis.
struct HfvcProblem {
  std::string name;
  Primitive primitive;
  double mass = 0.1;  // kg
  Shelf shelf;
  Pose current = Pose::Identity();  // W_T_O
  Pose subgoal = Pose::Identity();  // W_T_sg
  HandContact hand;
  double env_friction = 0.5;   // object–shelf Coulomb coefficient
  double hand_friction = 0.5;  // hand–object Coulomb coefficient
};

struct HfvcOptions {
  ContactOptions contacts;
  VelocityQpOptions velocity;
  ForceQpOptions force;
  double max_hand_speed = 0.05;                     // m/s, linear part of v_h
  double max_hand_angular_speed = 0.5;              // rad/s, angular part of v_h
  double parallel_tolerance = 0.03490658503988659;  // rad (2°): n_h ∥ v_h → push, n_f = 0
  // The object must move towards the subgoal: v_o·W·v_des ≥ min_progress·‖v_des‖²_W before
  // scaling, else the contact mode blocks the motion (infeasible_velocity).
  double min_progress = 0.05;
  double check_tolerance = 1e-6;          // diagnostics bound for an ok command
  double infeasibility_tolerance = 1e-5;  // elastic slack (N, N·m) above this: infeasible_force
  // When no forces balance the object exactly, accept the elastic QP's closest forces as the
  // command if they leave at most this fraction of the object's weight unmet (the elastic
  // slack, N or N·m, against m·g): the rest is a small acceleration of the object, the
  // quasi-dynamic allowance of the reference's synthesis. The command is then ok, and
  // diagnostics.elastic_slack and wrench_residual say how much. 0 = exact balance only.
  double accept_elastic_slack = 0;
  double gravity = 9.81;  // m/s², along −z of the world
  std::string solver;     // "" = the default (ipopt); "auto"; or a name
  SolverOptions solver_options = default_solver_options();
  bool keep_qps = false;  // copy the velocity and force QPs into the command (for export)

  static SolverOptions default_solver_options() {
    SolverOptions o;
    o.tolerance = 1e-9;
    // A backend's "solved" must meet the solver layer's residual check at 1e-4, not at the
    // tighter tolerance it is asked for. At 1e-6 the exact active-set solver's answers on the
    // skill's force QPs were refused for a dual residual of 1.6e-6 (primal 1e-14): every top
    // slide then ended in synthesis_failed. The dual and gap residuals measure optimality of the
    // least-deviation force, where 1e-4 N is physically irrelevant; the command's physics
    // (balance, cones) is still checked at check_tolerance by the synthesis' own diagnostics.
    o.accept_tolerance = 1e-4;
    o.max_iterations = 300;  // these QPs converge in tens of iterations when they converge
    return o;
  }
};

// kUnreachable: the hand contact is on a face that rests on a shelf surface at the current pose
// (contacts.h: hand_contact_obstruction), so no hand can be there; nothing is synthesised.
enum class HfvcStatus { kOk, kInfeasibleVelocity, kInfeasibleForce, kSolverFailure, kUnreachable };
// "ok", "infeasible_velocity", "infeasible_force", "solver_failure", "unreachable".
const char* to_string(HfvcStatus status);

struct HfvcContactResult {
  bool hand = false;  // false: environment contact
  std::string plane;  // environment: the shelf plane; hand: "hand"
  ContactMode mode = ContactMode::kSticking;
  Eigen::Vector3d object_point = Eigen::Vector3d::Zero();  // O
  Eigen::Vector3d world_point = Eigen::Vector3d::Zero();   // W at the current pose
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();        // W, direction the contact pushes
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();        // W, force on the object (N)
};

struct HfvcDiagnostics {
  double velocity_residual = kInf;   // ‖N·[v_o; v_h]‖∞ over the unreduced rows (m/s)
  double wrench_residual = kInf;     // ‖Σ J_λᵀλ + F_g − M_o a‖∞ (N, N·m)
  double hand_residual = kInf;       // ‖Tᵀη − J_hᵀλ_h‖∞
  double max_cone_violation = kInf;  // Coulomb cones (exact, not the pyramid), sliding on the
                                     // boundary opposing slip, acceleration weights ≥ 0
  double progress = 0;               // v_o·W·v_des / ‖v_des‖²_W before scaling
  double speed_scale = 1;            // factor applied to v_o and v_h for the speed limits
  double elastic_slack = 0;          // when the elastic QP ran
  double force_objective = kInf;  // of the force QP as built (½‖λ − λ^des‖² + regulariser)
  double time_contacts_s = 0, time_velocity_qp_s = 0, time_force_direction_s = 0,
         time_force_qp_s = 0, time_total_s = 0;
  // Hou & Mason's well-posedness: the natural constraints N and the velocity-controlled
  // directions T_v determine the motion, rank [N; 0 T_v] = 12. When it fails (a point push on
  // open floor leaves yaw about the hand point free) the command is still given, and
  // free_motions holds an orthonormal basis of the undetermined (v_o; v_h) twists. Evaluated
  // once T is known (not for infeasible_velocity or unreachable).
  bool well_posed = false;
  int well_posed_rank = 0;
  std::vector<Eigen::VectorXd> free_motions;  // each 12 = [v_o (O); v_h (H)], unit
  int velocity_iterations = 0, force_iterations = 0;
  std::string velocity_solver, force_solver;
  std::string velocity_solver_status, force_solver_status;
};

struct HfvcCommand {
  HfvcStatus status = HfvcStatus::kSolverFailure;
  std::string message;
  int n_v = 6, n_f = 0;
  Matrix6d T = Matrix6d::Identity();         // rows [T_f; T_v], orthonormal, hand frame H
  Eigen::VectorXd eta_v;                     // T_v·v_h (velocity magnitudes, n_v)
  Eigen::VectorXd eta_f;                     // force magnitude along T_f (N, n_f)
  Eigen::VectorXd reaction_v;                // passive wrench along T_v from the force QP (n_v)
  Vector6d v_h = Vector6d::Zero();           // hand body twist in H, scaled
  Vector6d v_o = Vector6d::Zero();           // object body twist in O, scaled like v_h
  Vector6d v_o_desired = Vector6d::Zero();   // log(T_O⁻¹ T_sg), unscaled
  Vector6d acceleration = Vector6d::Zero();  // quasi-dynamic a in O
  Pose hand_frame = Pose::Identity();        // W_T_H at the current pose
  std::vector<HfvcContactResult> contacts;   // environment contacts (all modes), then hand
  HfvcDiagnostics diagnostics;
  std::optional<QpData> velocity_qp, force_qp;  // with HfvcOptions::keep_qps

  bool ok() const { return status == HfvcStatus::kOk; }
  Eigen::MatrixXd T_f() const { return T.topRows(n_f); }
  Eigen::MatrixXd T_v() const { return T.bottomRows(n_v); }
};

// Fixes the contact mode at problem.current (contacts and modes against the subgoal) and then
// synthesises a command per control step from the current object pose estimate.
class HfvcSynthesizer {
 public:
  HfvcSynthesizer(HfvcProblem problem, HfvcOptions options = {});

  // One control step. Env contacts keep their modes (contact_jacobian.h: make_contact_state).
  HfvcCommand synthesize(const Pose& current);

  const HfvcProblem& problem() const { return problem_; }
  const HfvcOptions& options() const { return options_; }
  const std::vector<EnvironmentContact>& environment_contacts() const { return contacts_; }
  double classification_time_s() const { return classification_time_s_; }

 private:
  HfvcCommand synthesize_step(const Pose& current);

  HfvcProblem problem_;
  HfvcOptions options_;
  std::vector<EnvironmentContact> contacts_;
  Matrix6d inertia_;
  double classification_time_s_ = 0;
  // Warm starts for backends that take one, reused when the dimensions agree.
  Eigen::VectorXd last_velocity_x_, last_force_x_;
};

// Contacts and modes at problem.current, then one synthesis: what a control step costs the
// first time. diagnostics.time_contacts_s includes the classification.
HfvcCommand synthesize_hfvc(const HfvcProblem& problem, const HfvcOptions& options = {});

}  // namespace shelfplan
