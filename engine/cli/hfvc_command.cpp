// `shelfplan hfvc FILE [--solver NAME] [--json OUT] [--repeat K] [--export-qp OUT]`: one HFVC
// synthesis (contacts, velocity QP, force direction, force QP) for an HFVC problem file; prints
// the command and its physical diagnostics. Exit 0 when the command is ok, 1 when the synthesis
// ran but found the motion infeasible or the solver failed, 2 for bad input.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "engine/cli/command.h"
#include "engine/cli/option_checks.h"
#include "engine/cli/output.h"
#include "geometry/input_error.h"
#include "optim/hfvc/hfvc_json.h"
#include "optim/hfvc/hfvc_problem.h"
#include "optim/hfvc/qp_export.h"
#include "optim/solver_registry.h"

namespace shelfplan::cli {
namespace {

std::string vec_text(const Eigen::VectorXd& v, const char* format = "%9.4f") {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, format, v(i));
    s += (i ? " " : "") + std::string(buf);
  }
  return s + "]";
}

class HfvcCommandLine : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("problem", path_, "HFVC problem file (problems/hfvc/*.yaml)")->required();
    app.add_option("--repeat", repeat_, "Synthesise K times and report the median time")
        ->check(integer_in(1, 1000000));
    add_output_file(app, "--export-qp", export_path_,
                    "Write the force QP (2) to FILE (.yaml: the YAML QP format, .qps: QPS)");
  }

  int run(const CommonOptions& common) override {
    Progress progress(common.quiet);
    progress.line("loading " + path_);
    HfvcProblemFile file = load_hfvc_problem(path_);
    if (!common.solver.empty()) {
      if (common.solver != "auto" && !find_solver(common.solver)) {
        std::string names;
        for (const std::string& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
        throw InputError("", 0, 0, "--solver",
                         "unknown solver '" + common.solver + "' (known: " + names + ")");
      }
      file.options.solver = common.solver;
    }
    if (!export_path_.empty() && !is_qp_export_path(export_path_))
      throw InputError("", 0, 0, "--export-qp", "'" + export_path_ + "' must end in .yaml or .qps");
    file.options.keep_qps = !export_path_.empty();
    const HfvcProblem& p = file.problem;

    HfvcCommand cmd = synthesize_hfvc(p, file.options);
    std::vector<double> times{cmd.diagnostics.time_total_s};
    file.options.keep_qps = false;
    for (int k = 1; k < repeat_; ++k)
      times.push_back(synthesize_hfvc(p, file.options).diagnostics.time_total_s);
    std::sort(times.begin(), times.end());
    const double median = times[times.size() / 2];

    print(file, cmd, median);
    if (!export_path_.empty()) {
      if (!cmd.force_qp) {
        throw InputError(path_, 0, 0, "--export-qp",
                         "no force QP was built (" + std::string(to_string(cmd.status)) + ": " +
                             cmd.message + ")");
      }
      // The solver's optimum becomes the file's reference objective only for an ok command,
      // whose forces passed the physical checks.
      std::optional<double> reference;
      if (cmd.ok()) reference = cmd.diagnostics.force_objective;
      const bool cones = !cmd.force_qp->cones.empty();
      if (cones && export_path_.size() > 4 &&
          export_path_.substr(export_path_.size() - 4) == ".qps")
        throw InputError(path_, 0, 0, "--export-qp",
                         "QPS cannot hold the second-order friction cones; use .yaml");
      write_text_file(export_path_, export_qp_text(*cmd.force_qp, export_path_, reference,
                                                   "HFVC force QP (2) of " + file.file + " (" +
                                                       to_string(cmd.status) + ")"));
      progress.line("wrote " + export_path_);
    }
    if (!common.json_path.empty()) {
      nlohmann::json j = hfvc_command_to_json(cmd);
      j["problem"] = p.name;
      j["file"] = file.file;
      j["solver"] =
          file.options.solver.empty() ? std::string(kDefaultSolverName) : file.options.solver;
      j["repeat"] = repeat_;
      j["median_time_s"] = median;
      write_json_file(common.json_path, j);
    }
    return cmd.ok() ? kExitOk : kExitTaskFailed;
  }

 private:
  void print(const HfvcProblemFile& file, const HfvcCommand& c, double median) const {
    const HfvcProblem& p = file.problem;
    const HfvcDiagnostics& d = c.diagnostics;
    std::printf("problem      %s\n", p.name.c_str());
    std::printf("object       %s (%s %.3f x %.3f x %.3f m, %.3f kg), friction env %.2f hand %.2f\n",
                file.object_name.c_str(), to_string(p.primitive.type), p.primitive.size.x(),
                p.primitive.size.y(), p.primitive.size.z(), p.mass, p.env_friction,
                p.hand_friction);
    std::printf("current      %s\n", format_pose(p.current).c_str());
    std::printf("subgoal      %s\n", format_pose(p.subgoal).c_str());
    std::printf("solvers      velocity QP: %s (%s, %d it), force QP: %s (%s, %d it)\n",
                d.velocity_solver.c_str(), d.velocity_solver_status.c_str(), d.velocity_iterations,
                d.force_solver.c_str(), d.force_solver_status.c_str(), d.force_iterations);
    std::printf("status       %s\nmessage      %s\n", to_string(c.status), c.message.c_str());
    std::printf("n_v, n_f     %d, %d\n", c.n_v, c.n_f);
    std::printf("v_o desired  %s\n", vec_text(c.v_o_desired).c_str());
    std::printf("v_o          %s  (scale %.3g, progress %.3f)\n", vec_text(c.v_o).c_str(),
                d.speed_scale, d.progress);
    std::printf("v_h (hand)   %s\n", vec_text(c.v_h).c_str());
    std::printf("hand frame   %s\n", format_pose(c.hand_frame).c_str());
    if (c.n_f > 0) {
      const Eigen::Vector3d world = c.hand_frame.linear() * c.T.row(0).head<3>().transpose();
      std::printf("T_f          %s  (force part in world %s)\n",
                  vec_text(c.T.row(0).transpose()).c_str(), vec_text(world).c_str());
    }
    std::printf("eta_v        %s\n", vec_text(c.eta_v).c_str());
    std::printf("eta_f        %s N\n", vec_text(c.eta_f).c_str());
    std::printf("reaction_v   %s\n", vec_text(c.reaction_v).c_str());
    std::printf("contacts     %zu\n", c.contacts.size());
    for (const HfvcContactResult& k : c.contacts) {
      std::printf("  %-6s %-10s at %s  lambda %s N\n", k.plane.c_str(), to_string(k.mode),
                  vec_text(k.world_point, "%7.4f").c_str(), vec_text(k.lambda, "%8.4f").c_str());
    }
    if (d.well_posed_rank > 0) {
      std::printf("well-posed   %s (rank [N; 0 T_v] = %d of 12)\n", d.well_posed ? "yes" : "no",
                  d.well_posed_rank);
      for (const Eigen::VectorXd& v : d.free_motions)
        std::printf("  free motion v_o %s  v_h %s\n", vec_text(v.head(6), "%7.3f").c_str(),
                    vec_text(v.tail(6), "%7.3f").c_str());
    }
    std::printf("residuals    velocity %.2e  wrench %.2e  hand %.2e  cone %.2e\n",
                d.velocity_residual, d.wrench_residual, d.hand_residual, d.max_cone_violation);
    std::printf(
        "time         contacts %.1f us, velocity QP %.1f us, direction %.1f us, force QP "
        "%.1f us, total %.1f us",
        1e6 * d.time_contacts_s, 1e6 * d.time_velocity_qp_s, 1e6 * d.time_force_direction_s,
        1e6 * d.time_force_qp_s, 1e6 * d.time_total_s);
    if (repeat_ > 1) std::printf("; median of %d: %.1f us", repeat_, 1e6 * median);
    std::printf("\n");
  }

  std::string path_;
  std::string export_path_;
  int repeat_ = 1;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(HfvcCommandLine, "hfvc",
                           "HFVC synthesis (velocity QP, force direction, force QP) for an HFVC "
                           "problem file")

}  // namespace shelfplan::cli
