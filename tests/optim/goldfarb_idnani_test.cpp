// shelfplan-gi on QPs large enough for its Householder update (more than 24 free columns; the
// conformance suite's problems are too small for it), checked against shelfplan-ipm, an
// independent method: same objective, and gi's own residuals at rounding level.
#include "optim/solvers/goldfarb_idnani_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "hfvc_like_qp.h"
#include "optim/solvers/interior_point_solver.h"

namespace shelfplan {
namespace {

TEST(GoldfarbIdnani, AgreesWithInteriorPointAboveTheHouseholderThreshold) {
  for (int n : {30, 60})
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      const QuadraticProgram qp = testing::hfvc_like_qp(n, seed);
      const SolverResult gi = goldfarb_idnani_solver().solve(qp);
      const SolverResult ipm = interior_point_solver().solve(qp);
      ASSERT_EQ(gi.status, SolverStatus::kSolved) << gi.message;
      ASSERT_EQ(ipm.status, SolverStatus::kSolved) << ipm.message;
      EXPECT_NEAR(gi.objective, ipm.objective, 1e-6 * (1 + std::abs(ipm.objective)));
      EXPECT_LE(gi.residuals.primal, 1e-9);
      EXPECT_LE(gi.residuals.dual, 1e-9);
      EXPECT_LE(gi.residuals.gap, 1e-9);
      EXPECT_LE((gi.x - ipm.x).lpNorm<Eigen::Infinity>(), 1e-4);
    }
}

}  // namespace
}  // namespace shelfplan
