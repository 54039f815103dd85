#include "optim/hfvc/hfvc_synthesis.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "optim/hfvc/contact_jacobian.h"
#include "optim/hfvc/force_direction.h"
#include "optim/hfvc/hfvc_checks.h"
#include "optim/solver_registry.h"

namespace shelfplan {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string fmt(const char* format, double a, double b = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

std::string mode_summary(const ContactState& s) {
  int stick = 0, slide = 0;
  for (ContactMode m : s.env_modes) (m == ContactMode::kSticking ? stick : slide)++;
  return std::to_string(stick) + " sticking, " + std::to_string(slide) + " sliding";
}

// Weighted squared norm of the velocity-QP cost, W = diag(1, 1, 1, w², w², w²).
double weighted_dot(const Vector6d& a, const Vector6d& b, double angular_weight) {
  return a.head<3>().dot(b.head<3>()) +
         angular_weight * angular_weight * a.tail<3>().dot(b.tail<3>());
}

// The previous step's solution when the dimensions agree, else `fallback` (may be empty).
SolverOptions with_start(SolverOptions o, const Eigen::VectorXd& previous, Eigen::Index n,
                         const Eigen::VectorXd& fallback = {}) {
  if (previous.size() == n)
    o.warm_start_x = previous;
  else if (fallback.size() == n)
    o.warm_start_x = fallback;
  return o;
}

}  // namespace

const char* to_string(HfvcStatus status) {
  switch (status) {
    case HfvcStatus::kOk:
      return "ok";
    case HfvcStatus::kInfeasibleVelocity:
      return "infeasible_velocity";
    case HfvcStatus::kInfeasibleForce:
      return "infeasible_force";
    case HfvcStatus::kSolverFailure:
      return "solver_failure";
  }
  return "solver_failure";
}

HfvcSynthesizer::HfvcSynthesizer(HfvcProblem problem, HfvcOptions options)
    : problem_(std::move(problem)), options_(std::move(options)) {
  if (!options_.solver.empty() && options_.solver != "auto" && !find_solver(options_.solver)) {
    std::string names;
    for (const std::string& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown solver '" + options_.solver + "' (known: " + names + ")");
  }
  if (options_.force.cone_model == ConeModel::kPyramid && options_.force.pyramid_sides < 4)
    throw std::invalid_argument("a friction pyramid needs at least 4 sides");
  const auto start = Clock::now();
  contacts_ = find_environment_contacts(problem_.primitive, problem_.current, problem_.subgoal,
                                        problem_.shelf.planes(), options_.contacts);
  inertia_ = spatial_inertia(problem_.primitive, problem_.mass);
  classification_time_s_ = seconds_since(start);
}

HfvcCommand HfvcSynthesizer::synthesize(const Pose& current) {
  const auto start = Clock::now();
  const HfvcOptions& o = options_;
  HfvcCommand cmd;
  HfvcDiagnostics& diag = cmd.diagnostics;

  // --- contacts at this step -------------------------------------------------------------
  auto t = Clock::now();
  const ContactState state = make_contact_state(contacts_, problem_.hand, current);
  Eigen::MatrixXd N;
  velocity_constraints(state, &N);
  const Eigen::MatrixXd rows = independent_rows(N);
  cmd.hand_frame = current * state.object_from_hand;
  const Eigen::Matrix3d& R = current.linear();
  // Contact list of the command: every environment contact with its mode (forces filled below).
  for (const EnvironmentContact& c : contacts_) {
    HfvcContactResult r;
    r.plane = c.plane;
    r.mode = c.mode;
    r.normal = c.normal;
    r.object_point = c.mode == ContactMode::kSticking
                         ? Eigen::Vector3d(current.inverse() * c.world_point)
                         : c.object_point;
    r.world_point = current * r.object_point;
    cmd.contacts.push_back(r);
  }
  for (const ContactFrame& f : state.hand) {
    HfvcContactResult r;
    r.hand = true;
    r.plane = "hand";
    r.mode = ContactMode::kSticking;
    r.object_point = f.point;
    r.world_point = current * f.point;
    r.normal = R * f.normal;
    cmd.contacts.push_back(r);
  }
  diag.time_contacts_s = seconds_since(t);

  auto finish = [&](HfvcStatus status, std::string message) -> HfvcCommand& {
    cmd.status = status;
    cmd.message = std::move(message);
    diag.time_total_s = seconds_since(start);
    return cmd;
  };

  // --- velocity QP (1) -------------------------------------------------------------------
  t = Clock::now();
  cmd.v_o_desired = desired_object_twist(current, problem_.subgoal);
  QuadraticProgram vqp(build_velocity_qp(rows, cmd.v_o_desired, o.velocity));
  const Solver& vsolver = resolve_solver(o.solver, vqp);
  const SolverResult vres = vsolver.solve(vqp, with_start(o.solver_options, last_velocity_x_, 12));
  diag.velocity_solver = vres.solver;
  diag.velocity_solver_status = to_string(vres.status);
  diag.velocity_iterations = vres.iterations;
  if (o.keep_qps) cmd.velocity_qp = vqp.data();
  diag.time_velocity_qp_s = seconds_since(t);
  if (!vres.ok()) {
    return finish(vres.status == SolverStatus::kInfeasible ? HfvcStatus::kInfeasibleVelocity
                                                           : HfvcStatus::kSolverFailure,
                  "velocity QP: " + std::string(to_string(vres.status)) + ": " + vres.message);
  }
  last_velocity_x_ = vres.x;
  cmd.v_o = vres.x.head<6>();
  cmd.v_h = vres.x.tail<6>();
  const double w = o.velocity.angular_weight;
  const double des2 = weighted_dot(cmd.v_o_desired, cmd.v_o_desired, w);
  diag.progress = des2 > 1e-18 ? weighted_dot(cmd.v_o, cmd.v_o_desired, w) / des2 : 1.0;
  if (des2 > 1e-18 && diag.progress < o.min_progress) {
    return finish(HfvcStatus::kInfeasibleVelocity,
                  "the contact mode (" + mode_summary(state) +
                      ") admits no motion towards the subgoal: progress " +
                      fmt("%.3g < min_progress %.3g", diag.progress, o.min_progress));
  }
  const double lin = cmd.v_h.head<3>().norm(), ang = cmd.v_h.tail<3>().norm();
  double scale = 1;
  if (lin > o.max_hand_speed) scale = std::min(scale, o.max_hand_speed / lin);
  if (ang > o.max_hand_angular_speed) scale = std::min(scale, o.max_hand_angular_speed / ang);
  diag.speed_scale = scale;
  cmd.v_o *= scale;
  cmd.v_h *= scale;

  // --- force direction -------------------------------------------------------------------
  t = Clock::now();
  Vector6d n_h = Vector6d::Zero();
  n_h(2) = 1;  // a push along z_H through the contact point (force_direction.h)
  const ForceDirection dir = compute_force_direction(cmd.v_h, n_h, o.parallel_tolerance);
  cmd.n_f = dir.n_f;
  cmd.n_v = 6 - dir.n_f;
  cmd.T = dir.T;
  cmd.eta_v = cmd.T.bottomRows(cmd.n_v) * cmd.v_h;
  diag.time_force_direction_s = seconds_since(t);

  // --- force QP (2) ----------------------------------------------------------------------
  t = Clock::now();
  ForceQpProblem fp;
  fp.state = &state;
  fp.env_friction = problem_.env_friction;
  fp.hand_friction = problem_.hand_friction;
  fp.T = cmd.T;
  fp.n_f = cmd.n_f;
  fp.inertia = inertia_;
  fp.gravity_wrench.head<3>() = R.transpose() * Eigen::Vector3d(0, 0, -o.gravity * problem_.mass);
  fp.slip.resize(state.env.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < state.env.size(); ++i) {
    if (state.env_modes[i] != ContactMode::kSliding) continue;
    const ContactFrame& f = state.env[i];
    Eigen::Vector3d u = cmd.v_o.head<3>() + cmd.v_o.tail<3>().cross(f.point);
    u -= u.dot(f.normal) * f.normal;
    if (u.norm() < 1e-9) {
      // No slip at this step (e.g. the object is at rest): oppose the planned displacement.
      u = R.transpose() * contacts_[state.env_source[i]].displacement;
      u -= u.dot(f.normal) * f.normal;
    }
    fp.slip[i] = u.norm() > 1e-12 ? Eigen::Vector3d(u.normalized()) : Eigen::Vector3d::Zero();
  }
  fp.generators = acceleration_generators(cmd.v_o, environment_motion_basis(state), o.force);

  ForceQpLayout layout;
  QuadraticProgram fqp(build_force_qp(fp, o.force, &layout));
  if (o.keep_qps) cmd.force_qp = fqp.data();
  const Solver& fsolver = resolve_solver(o.solver, fqp);
  const SolverResult fres =
      fsolver.solve(fqp, with_start(o.solver_options, last_force_x_, layout.num_variables,
                                    force_qp_start(fp, o.force, layout)));
  diag.force_solver = fres.solver;
  diag.force_solver_status = to_string(fres.status);
  diag.force_iterations = fres.iterations;
  diag.force_objective = fres.objective;

  HfvcCheckInput check;
  check.state = &state;
  check.current = current;
  check.v_o = cmd.v_o;
  check.v_h = cmd.v_h;
  check.T = cmd.T;
  check.mass = problem_.mass;
  check.inertia = inertia_;
  check.gravity = o.gravity;
  check.env_friction = problem_.env_friction;
  check.hand_friction = problem_.hand_friction;
  diag.velocity_residual = velocity_residual(check);

  auto evaluate = [&](const ForceSolution& sol) {
    const Eigen::Matrix3d R_WH = cmd.hand_frame.linear();
    check.env_force_world.clear();
    check.hand_force_world.clear();
    for (const Eigen::Vector3d& f : sol.env_force) check.env_force_world.push_back(R * f);
    for (const Eigen::Vector3d& f : sol.hand_force) check.hand_force_world.push_back(R_WH * f);
    check.eta = sol.eta;
    check.acceleration = sol.acceleration;
    check.weights = sol.weights;
    diag.wrench_residual = wrench_residual(check);
    diag.hand_residual = hand_residual(check);
    diag.max_cone_violation = max_cone_violation(check);
  };
  auto fill_forces = [&](const ForceSolution& sol) {
    for (size_t i = 0; i < state.env.size(); ++i)
      cmd.contacts[state.env_source[i]].lambda = check.env_force_world[i];
    for (size_t k = 0; k < state.hand.size(); ++k)
      cmd.contacts[contacts_.size() + k].lambda = check.hand_force_world[k];
    cmd.eta_f = sol.eta.head(cmd.n_f);
    cmd.reaction_v = sol.eta.tail(cmd.n_v);
    cmd.acceleration = sol.acceleration;
  };

  const double tol = o.check_tolerance;
  std::string failure;
  if (fres.x.size() == layout.num_variables) {
    const ForceSolution sol = decode_force_solution(fp, layout, fres.x);
    evaluate(sol);
    const bool physical = diag.velocity_residual <= tol && diag.wrench_residual <= tol &&
                          diag.hand_residual <= tol && diag.max_cone_violation <= tol;
    if (fres.ok() && physical) {
      last_force_x_ = fres.x;
      fill_forces(sol);
      diag.time_force_qp_s = seconds_since(t);
      return finish(HfvcStatus::kOk,
                    "ok: " + mode_summary(state) + ", n_f = " + std::to_string(cmd.n_f));
    }
    if (fres.ok()) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "the solution fails the physical checks (velocity %.3g, wrench %.3g, hand "
                    "%.3g, cone %.3g; tolerance %.3g)",
                    diag.velocity_residual, diag.wrench_residual, diag.hand_residual,
                    diag.max_cone_violation, tol);
      failure = buf;
    }
  }
  if (failure.empty()) failure = std::string(to_string(fres.status)) + ": " + fres.message;

  // Not solved: tell an infeasible force QP from a solver that failed on a feasible one with
  // the elastic QP, which is always feasible and measures the smallest balance residual.
  ForceQpLayout elayout;
  QuadraticProgram eqp(build_elastic_force_qp(fp, o.force, &elayout));
  const Solver& esolver = resolve_solver(o.solver, eqp);
  const SolverResult eres =
      esolver.solve(eqp, with_start(o.solver_options, {}, elayout.num_variables,
                                    force_qp_start(fp, o.force, elayout)));
  diag.force_iterations += eres.iterations;
  diag.time_force_qp_s = seconds_since(t);
  if (eres.ok() && eres.x.size() == elayout.num_variables) {
    const ForceSolution esol = decode_force_solution(fp, elayout, eres.x);
    diag.elastic_slack = esol.max_slack;
    if (esol.max_slack > o.infeasibility_tolerance) {
      evaluate(esol);
      fill_forces(esol);
      return finish(HfvcStatus::kInfeasibleForce,
                    "no contact forces balance the object in this mode (" + mode_summary(state) +
                        "): the closest forces leave " +
                        fmt("%.3g N or N·m of the balance unmet", esol.max_slack) +
                        " (force QP: " + failure + ")");
    }
    return finish(HfvcStatus::kSolverFailure,
                  "force QP " +
                      std::string(o.force.cone_model == ConeModel::kPyramid
                                      ? "is feasible"
                                      : "is feasible with circumscribed friction pyramids") +
                      " (elastic slack " + fmt("%.3g", esol.max_slack) + ") but " + fres.solver +
                      " did not solve it: " + failure);
  }
  if (fres.status == SolverStatus::kInfeasible)
    return finish(HfvcStatus::kInfeasibleForce, "force QP: " + failure);
  return finish(HfvcStatus::kSolverFailure, "force QP: " + failure + "; elastic QP: " +
                                                to_string(eres.status) + ": " + eres.message);
}

HfvcCommand synthesize_hfvc(const HfvcProblem& problem, const HfvcOptions& options) {
  const auto start = Clock::now();
  HfvcSynthesizer synth(problem, options);
  HfvcCommand cmd = synth.synthesize(problem.current);
  cmd.diagnostics.time_contacts_s += synth.classification_time_s();
  cmd.diagnostics.time_total_s = seconds_since(start);
  return cmd;
}

}  // namespace shelfplan
