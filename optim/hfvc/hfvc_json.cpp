#include "optim/hfvc/hfvc_json.h"

#include <Eigen/Geometry>
#include <cmath>

namespace shelfplan {
namespace {

// JSON has no infinity: a value never computed is null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v(i)));
  return a;
}

nlohmann::json pose(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vec(T.translation())}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

}  // namespace

nlohmann::json hfvc_command_to_json(const HfvcCommand& c) {
  nlohmann::json T = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) T.push_back(vec(c.T.row(r).transpose()));
  nlohmann::json contacts = nlohmann::json::array();
  for (const HfvcContactResult& k : c.contacts) {
    contacts.push_back({{"kind", k.hand ? "hand" : "environment"},
                        {"plane", k.plane},
                        {"mode", to_string(k.mode)},
                        {"object_point", vec(k.object_point)},
                        {"world_point", vec(k.world_point)},
                        {"normal", vec(k.normal)},
                        {"lambda", vec(k.lambda)}});
  }
  const HfvcDiagnostics& d = c.diagnostics;
  nlohmann::json free_motions = nlohmann::json::array();
  for (const Eigen::VectorXd& v : d.free_motions) free_motions.push_back(vec(v));
  return {
      {"status", to_string(c.status)},
      {"message", c.message},
      {"n_v", c.n_v},
      {"n_f", c.n_f},
      {"T", T},
      {"eta_v", vec(c.eta_v)},
      {"eta_f", vec(c.eta_f)},
      {"reaction_v", vec(c.reaction_v)},
      {"v_h", vec(c.v_h)},
      {"v_o", vec(c.v_o)},
      {"v_o_desired", vec(c.v_o_desired)},
      {"acceleration", vec(c.acceleration)},
      {"hand_frame", pose(c.hand_frame)},
      {"contacts", contacts},
      {"diagnostics",
       {{"velocity_residual", number(d.velocity_residual)},
        {"wrench_residual", number(d.wrench_residual)},
        {"hand_residual", number(d.hand_residual)},
        {"max_cone_violation", number(d.max_cone_violation)},
        {"progress", number(d.progress)},
        {"speed_scale", number(d.speed_scale)},
        {"elastic_slack", number(d.elastic_slack)},
        {"force_objective", number(d.force_objective)},
        {"well_posed", d.well_posed},
        {"well_posed_rank", d.well_posed_rank},
        {"free_motions", free_motions},
        {"time_s",
         {{"contacts", d.time_contacts_s},
          {"velocity_qp", d.time_velocity_qp_s},
          {"force_direction", d.time_force_direction_s},
          {"force_qp", d.time_force_qp_s},
          {"total", d.time_total_s}}},
        {"velocity_solver", d.velocity_solver},
        {"velocity_solver_status", d.velocity_solver_status},
        {"velocity_iterations", d.velocity_iterations},
        {"force_solver", d.force_solver},
        {"force_solver_status", d.force_solver_status},
        {"force_iterations", d.force_iterations}}},
  };
}

}  // namespace shelfplan
