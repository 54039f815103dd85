// sim/ik.h: solve_ik's starts. A start equal to one already tried (the posture passed as the
// seed, as the reach checks and the straight-line planner do) is skipped, and skipping it does
// not change which random starts follow, so the answers stay the same.
#include "sim/ik.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "sim/panda.h"

namespace shelfplan {
namespace {

struct IkCase {
  const RobotModel& model = panda_model();
  int tcp = model.link_index(panda::kTcpLink);
  Eigen::VectorXd posture = panda_ready_posture();
  // The TCP at a configuration away from the posture: reachable, from several branches.
  Pose reachable() const {
    Eigen::VectorXd q = posture;
    q.head<7>() += (Eigen::VectorXd(7) << 0.6, 0.3, -0.5, -0.4, 0.7, 0.5, -0.8).finished();
    return model.link_pose(Pose::Identity(), q, tcp);
  }
  // 2 m in front of the base: no arm configuration gets there.
  Pose unreachable() const { return make_pose(Eigen::Vector3d(2.0, 0, 0.5)); }
};

TEST(Ik, PostureAsSeedIsSolvedFromOnce) {
  const IkCase c;
  IkOptions o;
  o.seeds = 4;  // seed, posture, 2 random
  const IkResult same =
      solve_ik(c.model, Pose::Identity(), c.tcp, c.unreachable(), c.posture, c.posture, o);
  EXPECT_EQ(same.status, IkStatus::kNotReached);
  EXPECT_EQ(same.seeds_tried, 3);  // the posture repeats the seed: skipped
  Eigen::VectorXd other = c.posture;
  other[0] += 0.3;
  const IkResult distinct =
      solve_ik(c.model, Pose::Identity(), c.tcp, c.unreachable(), other, c.posture, o);
  EXPECT_EQ(distinct.status, IkStatus::kNotReached);
  EXPECT_EQ(distinct.seeds_tried, 4);
}

TEST(Ik, SkippingTheRepeatKeepsTheRandomStarts) {
  // Reject every solution of the branch the posture converges to, so the answer must come
  // from a random start. With the seed equal to the posture (repeat skipped) and with the seed
  // a hair away from it (both solved), the random starts must be the same draws: the same
  // start index wins with the same configuration.
  const IkCase c;
  IkOptions o;
  o.seeds = 12;
  const Pose target = c.reachable();
  const IkResult first =
      solve_ik(c.model, Pose::Identity(), c.tcp, target, c.posture, c.posture, o);
  ASSERT_TRUE(first.ok()) << first.message;
  EXPECT_EQ(first.message, "solved from seed 0");
  const Eigen::VectorXd branch = first.q;
  auto other_branch = [&](const Eigen::VectorXd& q) {
    return (q.head<7>() - branch.head<7>()).cwiseAbs().maxCoeff() > 1e-3;
  };
  const IkResult skipped =
      solve_ik(c.model, Pose::Identity(), c.tcp, target, c.posture, c.posture, o, other_branch);
  Eigen::VectorXd near = c.posture;
  near[0] += 1e-9;
  const IkResult tried =
      solve_ik(c.model, Pose::Identity(), c.tcp, target, near, c.posture, o, other_branch);
  ASSERT_TRUE(skipped.ok()) << skipped.message;
  ASSERT_TRUE(tried.ok()) << tried.message;
  EXPECT_NE(skipped.message, "solved from seed 1");  // a random start, not the posture
  EXPECT_EQ(skipped.message, tried.message);
  EXPECT_EQ(skipped.seeds_tried + 1, tried.seeds_tried);
  EXPECT_LT((skipped.q - tried.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(other_branch(skipped.q));
}

TEST(Ik, AbandoningStalledStartsKeepsTheSolutionsAndSavesTheCrawl) {
  // Unreachable: every start crawls to max_iterations unless the stuck ones are given up.
  const IkCase c;
  IkOptions full;
  full.seeds = 3;
  IkOptions guarded = full;
  guarded.abandon_stalled_starts = true;
  Eigen::VectorXd other = c.posture;
  other[0] += 0.3;
  const IkResult slow =
      solve_ik(c.model, Pose::Identity(), c.tcp, c.unreachable(), other, c.posture, full);
  const IkResult fast =
      solve_ik(c.model, Pose::Identity(), c.tcp, c.unreachable(), other, c.posture, guarded);
  EXPECT_EQ(slow.status, IkStatus::kNotReached);
  EXPECT_EQ(fast.status, IkStatus::kNotReached);
  EXPECT_EQ(fast.stalled, 3);
  EXPECT_LT(2 * fast.iterations, slow.iterations);

  // Reachable targets (the TCP at random configurations, from the posture): the guard never
  // gives up a start that would have converged, so the same targets are solved, to tolerance.
  std::mt19937_64 rng(7);
  const Eigen::VectorXd lo = c.model.lower_limits(), hi = c.model.upper_limits();
  int solved_full = 0, solved_guarded = 0, both = 0;
  for (int k = 0; k < 40; ++k) {
    Eigen::VectorXd q = c.posture;
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(lo[i] + 0.1, hi[i] - 0.1)(rng);
    const Pose target = c.model.link_pose(Pose::Identity(), q, c.tcp);
    const IkResult a =
        solve_ik(c.model, Pose::Identity(), c.tcp, target, c.posture, c.posture, full);
    const IkResult b =
        solve_ik(c.model, Pose::Identity(), c.tcp, target, c.posture, c.posture, guarded);
    solved_full += a.ok();
    solved_guarded += b.ok();
    both += a.ok() && b.ok();
    if (b.ok()) {
      EXPECT_LE(b.position_error, guarded.position_tolerance);
      EXPECT_LE(b.rotation_error, guarded.rotation_tolerance);
    }
  }
  std::printf("reachable targets solved: %d of 40 in full, %d guarded, %d both\n", solved_full,
              solved_guarded, both);
  EXPECT_GE(solved_full, 25);
  EXPECT_EQ(both, solved_full);
}

}  // namespace
}  // namespace shelfplan
