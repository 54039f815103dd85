// sim/ik.h: solve_ik's starts. A start equal to one already tried (the posture passed as the
// seed, as the reach checks and the straight-line planner do) is skipped, and skipping it does
// not change which random starts follow, so the answers stay the same.
#include "sim/ik.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace shelfplan
