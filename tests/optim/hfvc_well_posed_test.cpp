// HFVC beyond the canonical outcomes: Hou & Mason's well-posedness report, hand contacts the
// hand cannot reach, extreme options, and the optional acceleration bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/input_error.h"
#include "optim/hfvc/hfvc_problem.h"
#include "optim/hfvc/hfvc_synthesis.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

HfvcProblemFile problem(const std::string& name) {
  return load_hfvc_problem(std::string(SHELFPLAN_SOURCE_DIR) + "/problems/hfvc/" + name + ".yaml");
}

HfvcCommand synthesize(const HfvcProblemFile& f) {
  HfvcOptions o = f.options;
  o.solver = "shelfplan-gi";  // exact to rounding on these linear QPs, and fast
  return synthesize_hfvc(f.problem, o);
}

TEST(HfvcWellPosed, PointPushOnOpenFloorLeavesYawFree) {
  const HfvcCommand c = synthesize(problem("box_front_push"));
  ASSERT_TRUE(c.ok()) << c.message;  // reported, not refused
  const HfvcDiagnostics& d = c.diagnostics;
  EXPECT_FALSE(d.well_posed);
  EXPECT_EQ(d.well_posed_rank, 11);
  ASSERT_EQ(d.free_motions.size(), 1u);
  const Eigen::VectorXd& v = d.free_motions[0];
  EXPECT_NEAR(v.norm(), 1, 1e-12);
  // The free motion turns the object about the vertical (ω_z of v_o) and the hand with it.
  EXPECT_GT(std::abs(v(5)), 0.5);
  EXPECT_LT(v.segment<2>(3).norm(), 1e-9);  // no roll or pitch of the object
  EXPECT_NE(c.message.find("not well-posed"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("rank [N; 0 T_v] = 11"), std::string::npos) << c.message;
}

TEST(HfvcWellPosed, PivotAgainstTheWallIsDetermined) {
  const HfvcCommand c = synthesize(problem("box_pivot_wall"));
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_TRUE(c.diagnostics.well_posed);
  EXPECT_EQ(c.diagnostics.well_posed_rank, 12);
  EXPECT_TRUE(c.diagnostics.free_motions.empty());
  EXPECT_EQ(c.message.find("not well-posed"), std::string::npos) << c.message;
}

const char* kBottomContact = R"(
object:
  primitive: {type: cuboid, size: [0.10, 0.08, 0.06]}
  mass: 0.3
shelf: {type: full}
current: {position: [-0.1, 0, 0.03]}
subgoal: {position: [-0.05, 0, 0.03]}
hand: {point: [0, 0, -0.03], normal: [0, 0, -1]}
)";

TEST(HfvcReachability, HandOnTheFaceRestingOnTheFloorIsBadInput) {
  try {
    parse_hfvc_problem(kBottomContact, "t.yaml");
    FAIL() << "a hand contact under the box was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("hand.point"), std::string::npos) << m;
    EXPECT_NE(m.find("floor"), std::string::npos) << m;
  }
  // The same face is fine when the box stands on another one (here: lifted on its side).
  std::string side = kBottomContact;
  side.replace(side.find("[0, 0, -0.03], normal: [0, 0, -1]"), 33,
               "[0, 0.04, 0], normal: [0, 1, 0]");
  EXPECT_NO_THROW(parse_hfvc_problem(side, "t.yaml"));
}

TEST(HfvcReachability, TheApiReportsUnreachable) {
  HfvcProblemFile f = problem("box_front_push");
  const double half_height = 0.5 * f.problem.primitive.size.z();
  f.problem.hand = HandContact::at(Eigen::Vector3d(0, 0, -half_height), -Eigen::Vector3d::UnitZ());
  const HfvcCommand c = synthesize(f);
  EXPECT_EQ(c.status, HfvcStatus::kUnreachable);
  EXPECT_STREQ(to_string(c.status), "unreachable");
  EXPECT_NE(c.message.find("floor"), std::string::npos) << c.message;
  // A patch on that face too (some of its points on the floor).
  f.problem.hand = HandContact::patch_at(Eigen::Vector3d(0, 0, -half_height),
                                         -Eigen::Vector3d::UnitZ(), 0.01, 4);
  EXPECT_EQ(synthesize(f).status, HfvcStatus::kUnreachable);
}

TEST(HfvcOptionsFile, ExtremeAngularWeightIsBadInput) {
  std::string text = R"(
object:
  primitive: {type: cuboid, size: [0.10, 0.08, 0.06]}
shelf: {type: full}
current: {position: [-0.1, 0, 0.03]}
subgoal: {position: [-0.05, 0, 0.03]}
hand: {point: [-0.05, 0, 0], normal: [-1, 0, 0]}
options: {angular_weight: 1e200}
)";
  EXPECT_THROW(parse_hfvc_problem(text, "t.yaml"), InputError);
}

TEST(HfvcSynthesisApi, NonFiniteQpDataIsAStatusNotAnException) {
  HfvcProblemFile f = problem("box_front_push");
  HfvcOptions o = f.options;
  o.velocity.angular_weight = 1e200;  // w² = inf in the velocity QP
  HfvcCommand c;
  EXPECT_NO_THROW(c = synthesize_hfvc(f.problem, o));
  EXPECT_EQ(c.status, HfvcStatus::kSolverFailure);
  EXPECT_NE(c.message.find("not finite"), std::string::npos) << c.message;
}

// The quasi-dynamic model lets a pivot on low floor friction be "ok" through a large
// acceleration; the optional bound caps ‖a‖ (default off).
TEST(HfvcAcceleration, OptionalBoundCapsTheAcceleration) {
  HfvcProblemFile f = problem("box_pivot_wall");
  f.problem.env_friction = 0.1;
  const HfvcCommand free_a = synthesize(f);
  EXPECT_FALSE(std::isfinite(f.options.force.max_acceleration));  // off by default
  constexpr double kBound = 0.05;
  f.options.force.max_acceleration = kBound;
  const HfvcCommand bounded = synthesize(f);
  std::printf("  unbounded: %s |a| = %.3g; bounded: %s |a| = %.3g\n", to_string(free_a.status),
              free_a.acceleration.norm(), to_string(bounded.status), bounded.acceleration.norm());
  ASSERT_TRUE(free_a.ok()) << free_a.message;
  EXPECT_GT(free_a.acceleration.norm(), kBound);
  if (bounded.ok()) {
    EXPECT_LE(bounded.acceleration.norm(), kBound * (1 + 1e-6));
  } else {
    EXPECT_EQ(bounded.status, HfvcStatus::kInfeasibleForce) << bounded.message;
  }
}

// The per-part bounds hold each component of a in O, and only the part they name: bounding the
// turn leaves the translation free and the other way round.
TEST(HfvcAcceleration, PerPartBoundsHoldTheirComponentsOnly) {
  HfvcProblemFile f = problem("box_pivot_wall");
  f.problem.env_friction = 0.1;
  const HfvcCommand free_a = synthesize(f);
  ASSERT_TRUE(free_a.ok()) << free_a.message;
  const double turn = free_a.acceleration.tail<3>().lpNorm<Eigen::Infinity>();
  ASSERT_GT(turn, 0.1);
  const double bound = 0.1 * turn;
  f.options.force.max_angular_acceleration = bound;
  const HfvcCommand held = synthesize(f);
  std::printf("  free: |alpha|inf = %.3g; held to %.3g: %s\n", turn, bound, to_string(held.status));
  if (held.ok()) {
    EXPECT_LE(held.acceleration.tail<3>().lpNorm<Eigen::Infinity>(), bound * (1 + 1e-6));
  } else {
    EXPECT_EQ(held.status, HfvcStatus::kInfeasibleForce) << held.message;
  }
  // A bound on the translation far above what the free solution uses changes nothing.
  f.options.force.max_angular_acceleration = std::numeric_limits<double>::infinity();
  f.options.force.max_linear_acceleration =
      10 * free_a.acceleration.head<3>().lpNorm<Eigen::Infinity>() + 1;
  const HfvcCommand loose = synthesize(f);
  ASSERT_TRUE(loose.ok()) << loose.message;
  EXPECT_NEAR(loose.eta_f.norm(), free_a.eta_f.norm(), 1e-6);
}

}  // namespace
}  // namespace shelfplan
