// YAML QP files: the schema of problems/README.md (section qp), exact round trips through
// qp_to_yaml, and strict errors with file:line:column.
#include <gtest/gtest.h>

#include <filesystem>

#include "geometry/input_error.h"
#include "optim/qp_file.h"
#include "optim/qp_yaml.h"
#include "optim/solver_registry.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

const char* kBox = R"(name: box
P: [[2, 0], [0, 2]]
q: [-2, -5]
r: 1
A: [[1, 1]]
l: [-.inf]
u: [1]
lb: [0, 0]
ub: [.inf, .inf]
reference_objective: -3
)";

TEST(QpYaml, ReadsTheSchema) {
  const QpFile f = read_qp_yaml_string(kBox, "box.yaml");
  EXPECT_EQ(f.qp.name(), "box");
  EXPECT_EQ(f.qp.num_variables(), 2);
  EXPECT_EQ(f.qp.num_constraints(), 1);
  EXPECT_EQ(f.qp.l()(0), -kInf);
  EXPECT_EQ(f.qp.ub()(1), kInf);
  EXPECT_EQ(f.qp.r(), 1);
  ASSERT_TRUE(f.reference_objective);
  // min x1² + x2² − 2x1 − 5x2 + 1 s.t. x1 + x2 ≤ 1, x ≥ 0: x = (0, 1), f = 1 − 5 + 1 = −3?
  // With x1 = 0 the line x2 = 1 gives −3; the KKT point of the face x1 + x2 = 1 is
  // x = (−0.25, 1.25) (infeasible for x1 ≥ 0), so x = (0, 1) and f = −3.
  const SolverResult r = find_solver("cgal-exact")->solve(f.qp);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_DOUBLE_EQ(r.objective, -3);
}

TEST(QpYaml, RoundTripIsExact) {
  QpData d;
  d.name = "round";
  d.P = Eigen::MatrixXd::Identity(3, 3) * (1.0 / 3.0);
  d.q = Eigen::Vector3d(0.1, -1e-300, 12345.678901234567);
  d.A = Eigen::MatrixXd::Ones(2, 3) * M_PI;
  d.l = Eigen::Vector2d(-kInf, 0.2);
  d.u = Eigen::Vector2d(1, kInf);
  d.lb = Eigen::Vector3d(-1, -kInf, 0);
  d.ub = Eigen::Vector3d(1, 2, kInf);
  SecondOrderCone c;
  c.G = Eigen::MatrixXd::Identity(2, 3);
  c.h = Eigen::Vector2d(0.5, -0.25);
  c.c = Eigen::Vector3d(0, 0, 1);
  c.d = 0.125;
  d.cones.push_back(c);
  const QuadraticProgram qp(d);
  const QpFile back = read_qp_yaml_string(qp_to_yaml(qp, 2.5, "a test"), "round.yaml");
  EXPECT_EQ(back.qp.P(), qp.P());
  EXPECT_EQ(back.qp.q(), qp.q());
  EXPECT_EQ(back.qp.A(), qp.A());
  EXPECT_EQ(back.qp.l(), qp.l());
  EXPECT_EQ(back.qp.u(), qp.u());
  EXPECT_EQ(back.qp.lb(), qp.lb());
  EXPECT_EQ(back.qp.ub(), qp.ub());
  ASSERT_EQ(back.qp.cones().size(), 1u);
  EXPECT_EQ(back.qp.cones()[0].G, c.G);
  EXPECT_EQ(back.qp.cones()[0].h, c.h);
  EXPECT_EQ(back.qp.cones()[0].d, c.d);
  EXPECT_EQ(back.reference_objective, 2.5);
}

InputError error_of(const std::string& text) {
  try {
    read_qp_yaml_string(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", 0, 0, "", "");
}

TEST(QpYaml, ErrorsNameLineAndField) {
  {
    const InputError e = error_of("q: [1, 2]\nP: [[1, 0], [0, 1]]\nbogus: 3\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "bogus");
  }
  {
    const InputError e = error_of("q: [1, 2]\nP: [[1, 0], [0]]\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "P[1]");
  }
  EXPECT_EQ(error_of("q: [1, .inf]\n").field(), "q[1]");  // only bounds may be infinite
  EXPECT_NE(error_of("q: [1, 2]\nP: [[1, 2], [0, 1]]\n").message().find("symmetric"),
            std::string::npos);
  EXPECT_NE(error_of("q: [1]\nA: [[1]]\nl: [2]\nu: [1]\n").message().find("l[0]"),
            std::string::npos);
  EXPECT_EQ(error_of("q: [1]\nA: [[1]]\nl: [2]\n").field(), "u");
  EXPECT_EQ(error_of("q: [1]\ncones:\n  - {G: [[1]], h: [0], e: 1}\n").field(), "cones[0].e");
}

TEST(QpYaml, ExampleProblemsInTheRepositoryRead) {
  const std::string dir = std::string(SHELFPLAN_SOURCE_DIR) + "/problems/qp";
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    const QpFile f = read_qp_file(e.path().string());
    ++count;
    // Every example states its optimum, and the exact backend (or Ipopt for cones) meets it.
    ASSERT_TRUE(f.reference_objective) << e.path();
    const Solver& s = f.qp.has_cones() ? *find_solver("ipopt") : *find_solver("cgal-exact");
    const SolverResult r = s.solve(f.qp);
    ASSERT_TRUE(r.ok()) << e.path() << ": " << r.message;
    EXPECT_NEAR(r.objective, *f.reference_objective, 1e-6 * (1 + std::abs(*f.reference_objective)))
        << e.path();
  }
  EXPECT_GE(count, 3);
}

}  // namespace
}  // namespace shelfplan
