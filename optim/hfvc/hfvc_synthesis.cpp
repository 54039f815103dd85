#include "optim/hfvc/hfvc_synthesis.h"

#include <Eigen/SVD>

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

// rank [N; 0 T_v] and the null space of that stack (Hou & Mason 2019, well-posedness).
void check_well_posed(const Eigen::MatrixXd& N, const Eigen::MatrixXd& T_v, HfvcDiagnostics& d) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N.rows() + T_v.rows(), 12);
  M.topRows(N.rows()) = N;
  M.bottomRightCorner(T_v.rows(), 6) = T_v;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double cutoff = 1e-9 * std::max(1.0, sv.size() ? sv(0) : 0.0);
  int rank = 0;
  for (Eigen::Index k = 0; k < sv.size(); ++k)
    if (sv(k) > cutoff) ++rank;
  d.well_posed_rank = rank;
  d.well_posed = rank == 12;
  d.free_motions.clear();
  for (int k = rank; k < 12; ++k) {
    Eigen::VectorXd v = svd.matrixV().col(k);
    // Sign convention: the largest entry positive, so the output is deterministic.
    Eigen::Index i = 0;
    v.cwiseAbs().maxCoeff(&i);
    if (v(i) < 0) v = -v;
    for (Eigen::Index j = 0; j < v.size(); ++j)
      if (std::abs(v(j)) < 1e-12) v(j) = 0;
    d.free_motions.push_back(v);
  }
}

std::string free_motion_text(const HfvcDiagnostics& d) {
  if (d.well_posed) return "";
  std::string s =
      "; not well-posed (Hou & Mason: rank [N; 0 T_v] = " + std::to_string(d.well_posed_rank) +
      " < 12), free motion(s) [v_o; v_h] =";
  for (const Eigen::VectorXd& v : d.free_motions) {
    s += " [";
    for (Eigen::Index j = 0; j < v.size(); ++j) s += (j ? " " : "") + fmt("%.3g", v(j));
    s += "]";
  }
  return s;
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
    case HfvcStatus::kUnreachable:
      return "unreachable";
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
  try {
    return synthesize_step(current);
  } catch (const std::invalid_argument& e) {
    // A QP whose data the solver layer refuses (non-finite numbers from extreme options or
    // poses): a failed synthesis with the reason, never an escaping exception.
    HfvcCommand cmd;
    cmd.status = HfvcStatus::kSolverFailure;
    cmd.message = std::string("could not build the HFVC QPs: ") + e.what();
    return cmd;
  }
}

HfvcCommand HfvcSynthesizer::synthesize_step(const Pose& current) {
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
    if (diag.well_posed_rank > 0) cmd.message += free_motion_text(diag);  // once T is known
    diag.time_total_s = seconds_since(start);
    return cmd;
  };

  // A hand on a face that rests on a shelf surface is inside the shelf: nothing to synthesise.
  if (std::string why = hand_contact_obstruction(problem_.hand, current, problem_.shelf.planes(),
                                                 o.contacts.contact_tolerance);
      !why.empty())
    return finish(HfvcStatus::kUnreachable, why);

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
  check_well_posed(N, cmd.T.bottomRows(cmd.n_v), diag);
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
      // Within the allowed imbalance, with cones, hand and motion rows exact: a command.
      const bool exact_rest = diag.velocity_residual <= tol && diag.hand_residual <= tol &&
                              diag.max_cone_violation <= tol;
      if (exact_rest && esol.max_slack <= o.accept_elastic_slack * problem_.mass * o.gravity)
        return finish(HfvcStatus::kOk,
                      "ok: " + mode_summary(state) + ", n_f = " + std::to_string(cmd.n_f) +
                          fmt(", balance within %.3g N or N·m (elastic)", esol.max_slack));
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
