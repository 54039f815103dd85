// HFVC problem files (optim/hfvc/hfvc_problem.h): what they read, and the file:line: field:
// message of every kind of bad input. Also the QP export formats (optim/hfvc/qp_export.h).
#include <gtest/gtest.h>

#include <string>

#include "geometry/input_error.h"
#include "optim/hfvc/hfvc_problem.h"
#include "optim/hfvc/qp_export.h"
#include "optim/qp_yaml.h"
#include "optim/qps_reader.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

const char* kValid = R"(
name: test_push
object:
  primitive: {type: cuboid, size: [0.10, 0.08, 0.06]}
  mass: 0.3
shelf: {type: full}
current: {position: [-0.1, 0, 0.03]}
subgoal: {position: [-0.05, 0, 0.03]}
hand: {point: [-0.05, 0, 0], normal: [-1, 0, 0]}
friction: {environment: 0.4, hand: 0.7}
cone: {model: pyramid, sides: 6}
solver: nlopt-slsqp
options: {desired_normal_force: 0.5, max_hand_speed: 0.02, acceleration_half_angle_deg: 5}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The InputError message for `text`, or "" when it loads.
std::string error_of(const std::string& text) {
  try {
    parse_hfvc_problem(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HfvcProblemFile, ReadsEveryField) {
  const HfvcProblemFile f = parse_hfvc_problem(kValid, "t.yaml");
  EXPECT_EQ(f.problem.name, "test_push");
  EXPECT_EQ(f.object_name, "cuboid");
  EXPECT_DOUBLE_EQ(f.problem.mass, 0.3);
  EXPECT_TRUE(f.problem.subgoal.translation().isApprox(Eigen::Vector3d(-0.05, 0, 0.03)));
  EXPECT_TRUE(f.problem.hand.normal.isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_EQ(f.problem.hand.num_points(), 1);
  EXPECT_DOUBLE_EQ(f.problem.env_friction, 0.4);
  EXPECT_DOUBLE_EQ(f.problem.hand_friction, 0.7);
  EXPECT_EQ(f.options.force.cone_model, ConeModel::kPyramid);
  EXPECT_EQ(f.options.force.pyramid_sides, 6);
  EXPECT_EQ(f.options.solver, "nlopt-slsqp");
  EXPECT_DOUBLE_EQ(f.options.force.desired_normal_force, 0.5);
  EXPECT_DOUBLE_EQ(f.options.max_hand_speed, 0.02);
  EXPECT_NEAR(f.options.force.acceleration_half_angle, 5 * M_PI / 180, 1e-15);
}

TEST(HfvcProblemFile, DefaultsAndAlternatives) {
  // Catalogue object (its friction is the default environment friction), placements, a grid
  // point and a patch, second-order cones.
  const std::string text = R"(
object: {catalogue: tomato_soup_can, friction: 0.35}
shelf: {type: full}
current: {placement: {position: [0.0, 0.0]}}
subgoal: {placement: {position: [0.05, 0.0], stable_pose: z-}}
hand: {grid_point: 0, patch: {radius: 0.005, points: 5}}
cone: {model: soc}
)";
  const HfvcProblemFile f = parse_hfvc_problem(text, "dir/can.yaml");
  EXPECT_EQ(f.problem.name, "can");
  EXPECT_DOUBLE_EQ(f.problem.env_friction, 0.35);
  EXPECT_DOUBLE_EQ(f.problem.hand_friction, 0.5);
  EXPECT_NEAR(f.problem.current.translation().z(), 0.0505, 1e-12);
  EXPECT_EQ(f.problem.hand.num_points(), 5);
  EXPECT_EQ(f.options.force.cone_model, ConeModel::kSecondOrder);
  EXPECT_EQ(f.options.solver, "");
}

TEST(HfvcProblemFile, RejectsBadInputWithFileLineAndField) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"mass: 0.3", "mass: 0.3\n  colour: red", "object.colour"},
      {"name: test_push", "name: test_push\nspeed: 3", "speed"},
      {"hand: {point: [-0.05, 0, 0]", "hand: {point: [-0.07, 0, 0]", "from the object's surface"},
      {"normal: [-1, 0, 0]", "normal: [0, 0, 1]", "outward surface normal"},
      {"normal: [-1, 0, 0]", "normal: [0, 0, 0]", "must not be zero"},
      {"solver: nlopt-slsqp", "solver: gurobi", "unknown solver 'gurobi'"},
      {"sides: 6", "sides: 3", "cone.sides"},
      {"model: pyramid, sides: 6", "model: soc, sides: 6", "only a pyramid has sides"},
      {"model: pyramid", "model: cone", "cone.model"},
      {"environment: 0.4", "environment: -0.4", "friction.environment"},
      {"subgoal: {position: [-0.05, 0, 0.03]}", "subgoal: {position: [0.5, 0, 0.03]}",
       "subgoal.position"},
      {"current: {position: [-0.1, 0, 0.03]}", "current: {position: [-0.1, 0, 0.01]}",
       "current.position"},
      {"hand: {point: [-0.05, 0, 0], normal: [-1, 0, 0]}",
       "hand: {point: [-0.05, 0, 0], grid_point: 2}", "exactly one of"},
      {"max_hand_speed: 0.02", "max_hand_speed: 0", "options.max_hand_speed"},
      {"hand: {point: [-0.05, 0, 0], normal: [-1, 0, 0]}",
       "hand: {point: [-0.05, 0, 0], patch: {radius: 0.005, points: 2}}", "hand.patch.points"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(replace(kValid, c.from, c.to));
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.to << " → " << msg;
    EXPECT_EQ(msg.rfind("t.yaml:", 0), 0u) << msg;  // file:line:column first
  }
  EXPECT_NE(error_of("object: [1, 2]").find("t.yaml"), std::string::npos);
  EXPECT_NE(error_of("{").find("t.yaml"), std::string::npos);  // YAML syntax
}

TEST(HfvcProblemFile, EveryShippedProblemLoads) {
  int n = 0;
  for (const char* name :
       {"box_front_push", "cylinder_front_push", "box_top_slide", "cylinder_top_slide",
        "box_wall_slide", "cylinder_wall_slide", "box_pivot_wall", "cylinder_pivot_wall",
        "box_topple", "cylinder_topple", "box_drag_low_friction", "cylinder_drag_low_friction",
        "cylinder_pull_front", "box_lift_top"}) {
    EXPECT_NO_THROW(
        load_hfvc_problem(std::string(SHELFPLAN_SOURCE_DIR) + "/problems/hfvc/" + name + ".yaml"))
        << name;
    ++n;
  }
  EXPECT_EQ(n, 14);
}

// Export of a force QP: the QPS and YAML texts read back as the same QP.
TEST(HfvcQpExport, QpsAndYamlRoundTrip) {
  HfvcProblemFile f = parse_hfvc_problem(kValid, "t.yaml");
  f.options.keep_qps = true;
  const HfvcCommand c = synthesize_hfvc(f.problem, f.options);
  ASSERT_TRUE(c.force_qp.has_value()) << c.message;
  const QpData& qp = *c.force_qp;
  for (const std::string path : {"x.qps", "x.yaml"}) {
    const std::string text = export_qp_text(qp, path, 1.5, "test");
    const QuadraticProgram back =
        path == "x.qps" ? read_qps_string(text, path) : read_qp_yaml_string(text, path).qp;
    ASSERT_EQ(back.num_variables(), qp.q.size()) << path;
    EXPECT_EQ(back.P(), qp.P) << path;
    EXPECT_EQ(back.q(), qp.q) << path;
    EXPECT_DOUBLE_EQ(back.r(), qp.r) << path;
    // QPS drops no row here (all rows are bounded) and writes every bound explicitly.
    EXPECT_EQ(back.A(), qp.A) << path;
    EXPECT_EQ(back.l(), qp.l) << path;
    EXPECT_EQ(back.u(), qp.u) << path;
    EXPECT_EQ(back.lb(), qp.lb) << path;
    EXPECT_EQ(back.ub(), qp.ub) << path;
  }
  QpData with_cone = qp;
  with_cone.cones.push_back({Eigen::MatrixXd::Zero(1, qp.q.size()), Eigen::VectorXd::Zero(1),
                             Eigen::VectorXd::Zero(qp.q.size()), 1.0});
  EXPECT_THROW(export_qp_text(with_cone, "x.qps"), std::invalid_argument);
  EXPECT_THROW(export_qp_text(qp, "x.txt"), std::invalid_argument);
}

}  // namespace
}  // namespace shelfplan
