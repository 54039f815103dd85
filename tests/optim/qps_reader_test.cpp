// The QPS reader against fixtures whose content is known entry by entry, and its error
// messages (file:line) on malformed input.
#include <gtest/gtest.h>

#include <string>

#include "geometry/input_error.h"
#include "optim/qp_file.h"
#include "optim/qps_reader.h"
#include "optim/solver_registry.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

const std::string kData = std::string(SHELFPLAN_SOURCE_DIR) + "/tests/optim/data/";

TEST(QpsReader, ReadsEverySectionAndBoundType) {
  const QuadraticProgram qp = read_qps_file(kData + "features.qps");
  EXPECT_EQ(qp.name(), "FEATURES");
  ASSERT_EQ(qp.num_variables(), 8);
  ASSERT_EQ(qp.num_constraints(), 4);  // the second N row is a free row and dropped
  Eigen::VectorXd q(8);
  q << 1, -2, 0, 0, 0.5, 0, 0, -1;
  EXPECT_EQ(qp.q(), q);
  EXPECT_EQ(qp.r(), 1.5);  // RHS of the objective row is minus the constant
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 8);
  A(0, 0) = 1, A(0, 3) = 1;                // EQP
  A(1, 1) = 1, A(1, 6) = 2;                // EQN
  A(2, 0) = 1, A(2, 2) = 2;                // LE
  A(3, 1) = 1, A(3, 2) = -1, A(3, 5) = 3;  // GE
  EXPECT_EQ(qp.A(), A);
  // RANGES: E with R > 0 → [b, b+R]; E with R < 0 → [b−|R|, b]; L → [b−|R|, b]; G → [b, b+|R|].
  EXPECT_EQ(qp.l(), Eigen::Vector4d(1, -1, 2.5, -1));
  EXPECT_EQ(qp.u(), Eigen::Vector4d(3, 2, 4, 1.5));
  Eigen::VectorXd lb(8), ub(8);
  lb << 0, -1, 0.5, -kInf, -kInf, 0, 0, -kInf;  // H: UP < 0 with default lower → −inf
  ub << 4, 1, 0.5, kInf, 7, kInf, 1, -2;
  EXPECT_EQ(qp.lb(), lb);
  EXPECT_EQ(qp.ub(), ub);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(8, 8);
  P(0, 0) = 2, P(1, 1) = 4, P(0, 1) = P(1, 0) = 0.5;  // QUADOBJ: the lower triangle, mirrored
  EXPECT_EQ(qp.P(), P);
  EXPECT_FALSE(qp.has_equalities());  // both E rows carry ranges
  EXPECT_TRUE(qp.has_inequalities());
  EXPECT_TRUE(qp.has_bounds());
}

TEST(QpsReader, Hs21ObjectiveConstantConventionGivesThePublishedOptimum) {
  const QuadraticProgram qp = read_qps_file(kData + "hs21.qps");
  // The published optimum of HS21 is −99.96 at x = (2, 0).
  EXPECT_DOUBLE_EQ(qp.objective(Eigen::Vector2d(2, 0)), -99.96);
  const SolverResult r = find_solver("ipopt")->solve(qp);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.objective, -99.96, 1e-6);
  EXPECT_NEAR(r.x(0), 2, 1e-6);
  EXPECT_NEAR(r.x(1), 0, 1e-6);
}

TEST(QpsReader, DispatchesByExtension) {
  EXPECT_TRUE(is_qp_file("a/b.QPS"));
  EXPECT_TRUE(is_qp_file("b.yaml"));
  EXPECT_FALSE(is_qp_file("b.mps"));
  EXPECT_EQ(read_qp_file(kData + "hs21.qps").qp.num_variables(), 2);
  EXPECT_THROW(read_qp_file(kData + "missing.qps"), InputError);
}

// The error for `text`, which must be an InputError.
InputError error_of(const std::string& text) {
  try {
    read_qps_string(text, "bad.qps");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", 0, 0, "", "");
}

const char* kHeader =
    "NAME T\n"
    "ROWS\n"
    " N OBJ\n"
    " L R1\n"
    "COLUMNS\n"
    "    X R1 1.0\n";

TEST(QpsReader, ErrorsNameFileLineAndSection) {
  {
    const InputError e = error_of(std::string(kHeader) + "    Y NOPE 1.0\nENDATA\n");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.field(), "COLUMNS");
    EXPECT_NE(e.message().find("unknown row 'NOPE'"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.qps:7: COLUMNS: ", 0), 0u) << e.what();
  }
  {
    const InputError e = error_of(std::string(kHeader) + "RHS\n    RHS R1 1.x\nENDATA\n");
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(e.message().find("'1.x' is not a number"), std::string::npos) << e.what();
  }
  EXPECT_NE(error_of(kHeader).message().find("ENDATA"), std::string::npos);
  EXPECT_EQ(error_of(std::string(kHeader) + "BOUNDS\n XX BND X 1\nENDATA\n").line(), 8);
  EXPECT_EQ(error_of(std::string(kHeader) + "BOUNDS\n UP BND Z 1\nENDATA\n").line(), 8);
  EXPECT_EQ(error_of(std::string(kHeader) + "QUADOBJ\n    X X 1\n    X X 2\nENDATA\n").line(), 9);
  EXPECT_NE(error_of(std::string(kHeader) + "    M 'MARKER' 'INTORG'\nENDATA\n")
                .message()
                .find("integer"),
            std::string::npos);
  EXPECT_NE(error_of("NAME T\nROWS\n L R1\nCOLUMNS\n X R1 1\nENDATA\n").message().find("objective"),
            std::string::npos);
  EXPECT_EQ(error_of(std::string(kHeader) + "SOMETHING\nENDATA\n").line(), 7);
  // Checks of the assembled problem: a fixed value outside, crossed bounds.
  EXPECT_NE(error_of(std::string(kHeader) + "BOUNDS\n LO B X 3\n UP B X 1\nENDATA\n")
                .message()
                .find("lb[0]"),
            std::string::npos);
}

TEST(QpsReader, FixedFormatNamesWithSpaces) {
  // Columns 2–3, 5–12, 15–22, 25–36, 40–47, 50–61 (as in QFORPLAN of Maros–Meszaros).
  const QuadraticProgram qp = read_qps_string(
      "NAME          FIXED\n"
      "ROWS\n"
      " N  COST\n"
      " G  ROW 1\n"
      "COLUMNS\n"
      "    X 1       COST               1.0   ROW 1              2.0\n"
      "    X2        ROW 1              1.0\n"
      "RHS\n"
      "    RHS       ROW 1              4.0\n"
      "BOUNDS\n"
      " UP BND       X 1                3.0\n"
      "ENDATA\n",
      "fixed.qps");
  ASSERT_EQ(qp.num_variables(), 2);
  EXPECT_EQ(qp.q()(0), 1);
  EXPECT_EQ(qp.A()(0, 0), 2);
  EXPECT_EQ(qp.A()(0, 1), 1);
  EXPECT_EQ(qp.l()(0), 4);
  EXPECT_EQ(qp.ub()(0), 3);
}

TEST(QpsReader, InfinityAndSetNamesAreOptional) {
  const QuadraticProgram qp = read_qps_string(
      std::string(kHeader) + "RHS\n    R1 1e30\nBOUNDS\n UP X 1e31\nENDATA\n", "inf.qps");
  EXPECT_EQ(qp.u()(0), kInf);
  EXPECT_EQ(qp.ub()(0), kInf);
}

}  // namespace
}  // namespace shelfplan
