// Contacts, modes, Jacobians and force directions of HFVC synthesis (optim/hfvc/contacts.h,
// contact_jacobian.h, force_direction.h), checked against geometry and finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/scene.h"
#include "optim/hfvc/contact_jacobian.h"
#include "optim/hfvc/contacts.h"
#include "optim/hfvc/force_direction.h"

namespace shelfplan {
namespace {

int count(const std::vector<EnvironmentContact>& cs, ContactMode m, const std::string& plane = "") {
  int n = 0;
  for (const auto& c : cs) n += c.mode == m && (plane.empty() || c.plane == plane);
  return n;
}

Pose rotation_about_line(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double angle) {
  Pose R = Pose::Identity();
  R.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return Eigen::Translation3d(point) * R * Eigen::Translation3d(-point);
}

TEST(HfvcContacts, BoxOnFloorSlidesWhenTranslated) {
  const Primitive box = Primitive::cuboid(0.1, 0.08, 0.06);
  const Pose current = make_pose({0, 0, 0.03}, Eigen::Matrix3d::Identity());
  const Pose subgoal = make_pose({0.05, 0, 0.03}, Eigen::Matrix3d::Identity());
  const auto cs = find_environment_contacts(box, current, subgoal, Shelf{}.planes());
  ASSERT_EQ(cs.size(), 4u);  // the four bottom corners, no wall nearby
  EXPECT_EQ(count(cs, ContactMode::kSliding, "floor"), 4);
  for (const auto& c : cs) {
    EXPECT_NEAR(c.world_point.z(), 0, 1e-12);
    EXPECT_NEAR(c.displacement.x(), 0.05, 1e-12);
    EXPECT_EQ(c.normal, Eigen::Vector3d::UnitZ());
  }
}

TEST(HfvcContacts, StandingStillSticksAndLiftingSeparates) {
  const Primitive box = Primitive::cuboid(0.1, 0.08, 0.06);
  const Pose current = make_pose({0, 0, 0.03}, Eigen::Matrix3d::Identity());
  EXPECT_EQ(count(find_environment_contacts(box, current, current, Shelf{}.planes()),
                  ContactMode::kSticking),
            4);
  const Pose up = make_pose({0, 0, 0.04}, Eigen::Matrix3d::Identity());
  EXPECT_EQ(count(find_environment_contacts(box, current, up, Shelf{}.planes()),
                  ContactMode::kSeparating),
            4);
}

TEST(HfvcContacts, PivotAboutBottomEdgeSticksOnTheEdgeOnly) {
  const Primitive box = Primitive::cuboid(0.06, 0.1, 0.16);
  const Pose current = make_pose({0, 0, 0.08}, Eigen::Matrix3d::Identity());
  // Bottom back edge: x = +0.03, z = 0, along y; tip the top towards +x.
  const Pose subgoal = rotation_about_line({0.03, 0, 0}, Eigen::Vector3d::UnitY(), 0.3) * current;
  const auto cs = find_environment_contacts(box, current, subgoal, Shelf{}.planes());
  ASSERT_EQ(cs.size(), 4u);
  for (const auto& c : cs) {
    const bool on_edge = std::abs(c.world_point.x() - 0.03) < 1e-9;
    EXPECT_EQ(c.mode, on_edge ? ContactMode::kSticking : ContactMode::kSeparating);
  }
}

TEST(HfvcContacts, CylinderPivotSeparatesTheRimNeighbours) {
  const Primitive can = Primitive::cylinder(0.033, 0.1);
  const Pose current = make_pose({0, 0, 0.05}, Eigen::Matrix3d::Identity());
  const Pose subgoal =
      rotation_about_line({0.033, 0, 0}, Eigen::Vector3d::UnitY(), 20 * M_PI / 180) * current;
  const auto cs = find_environment_contacts(can, current, subgoal, Shelf{}.planes());
  ASSERT_EQ(cs.size(), 16u);  // bottom rim ring
  EXPECT_EQ(count(cs, ContactMode::kSticking), 1);
  EXPECT_EQ(count(cs, ContactMode::kSeparating), 15);
}

TEST(HfvcContacts, WallContactsCarryTheWallNormal) {
  const Shelf shelf;
  const Primitive box = Primitive::cuboid(0.08, 0.06, 0.05);
  const double y = 0.5 * shelf.width() - 0.03;  // touching the left wall
  const Pose current = make_pose({0, y, 0.025}, Eigen::Matrix3d::Identity());
  const Pose subgoal = make_pose({0.05, y, 0.025}, Eigen::Matrix3d::Identity());
  const auto cs = find_environment_contacts(box, current, subgoal, shelf.planes());
  EXPECT_EQ(count(cs, ContactMode::kSliding, "floor"), 4);
  EXPECT_EQ(count(cs, ContactMode::kSliding, "left"), 4);
  for (const auto& c : cs)
    if (c.plane == "left") {
      EXPECT_EQ(c.normal, -Eigen::Vector3d::UnitY());
    }
  // Moving away from the wall separates its contacts.
  const Pose away = make_pose({0, y - 0.02, 0.025}, Eigen::Matrix3d::Identity());
  EXPECT_EQ(count(find_environment_contacts(box, current, away, shelf.planes()),
                  ContactMode::kSeparating, "left"),
            4);
}

TEST(HfvcContacts, HandFrameHasZIntoTheObject) {
  for (const Eigen::Vector3d& n : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, -1),
                                   Eigen::Vector3d(0.6, 0.8, 0), Eigen::Vector3d(1, 2, 3)}) {
    const HandContact h = HandContact::at({0.01, 0.02, 0.03}, n);
    const Pose T = h.object_from_hand();
    EXPECT_TRUE((T.linear().transpose() * T.linear()).isIdentity(1e-12));
    EXPECT_NEAR(T.linear().determinant(), 1, 1e-12);
    EXPECT_TRUE(T.linear().col(2).isApprox(-n.normalized(), 1e-12));
    EXPECT_TRUE(T.translation().isApprox(h.point));
  }
  const HandContact patch = HandContact::patch_at({0, 0, 0.02}, {0, 0, 1}, 0.01, 5);
  ASSERT_EQ(patch.num_points(), 5);
  for (const auto& q : patch.points()) {
    EXPECT_NEAR(q.norm(), 0.01, 1e-12);
    EXPECT_EQ(q.z(), 0);
  }
}

// Every velocity row must equal the derivative of the constrained distance along the motion:
// integrate a small body twist and difference the material points.
TEST(HfvcContacts, VelocityRowsMatchFiniteDifferences) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  const Primitive box = Primitive::cuboid(0.1, 0.08, 0.06);
  const Pose current = make_pose({0.01, -0.02, 0.03}, Eigen::Matrix3d::Identity());
  // A pivot about the bottom edge x = 0.05 (2 sticking, 2 separating), then a slide (4 sliding).
  const Pose pivot = rotation_about_line({0.05, 0, 0}, Eigen::Vector3d::UnitY(), 0.2) * current;
  const Pose slide = make_pose({0.05, 0.02, 0.03}, Eigen::Matrix3d::Identity());
  for (int which = 0; which < 2; ++which) {
    const Pose& subgoal = which == 0 ? pivot : slide;
    const auto cs = find_environment_contacts(box, current, subgoal, Shelf{}.planes());
    const HandContact hand = HandContact::patch_at({-0.05, 0, 0.01}, {-1, 0, 0}, 0.005, 3);
    const ContactState s = make_contact_state(cs, hand, current);
    ASSERT_EQ(s.env.size(), which == 0 ? 2u : 4u);
    Eigen::MatrixXd N;
    velocity_constraints(s, &N);
    ASSERT_EQ(N.rows(), s.num_velocity_rows());
    for (int trial = 0; trial < 5; ++trial) {
      Vector6d vo, vh;
      for (int i = 0; i < 6; ++i) vo(i) = g(rng), vh(i) = g(rng);
      const double h = 1e-6;
      const Pose To = current * se3_exp(h * vo);
      const Pose H0 = current * s.object_from_hand;
      const Pose Th = H0 * se3_exp(h * vh);
      const Eigen::VectorXd rows = N * (Eigen::VectorXd(12) << vo, vh).finished();
      int r = 0;
      for (size_t i = 0; i < s.env.size(); ++i) {
        const Eigen::Vector3d dx = (To * s.env[i].point - current * s.env[i].point) / h;
        const Eigen::Matrix3d& R = current.linear();
        EXPECT_NEAR(rows(r++), dx.dot(R * s.env[i].normal), 1e-5);
        if (s.env_modes[i] != ContactMode::kSticking) continue;
        EXPECT_NEAR(rows(r++), dx.dot(R * s.env[i].t1), 1e-5);
        EXPECT_NEAR(rows(r++), dx.dot(R * s.env[i].t2), 1e-5);
      }
      for (size_t k = 0; k < s.hand.size(); ++k) {
        const Eigen::Vector3d d_obj = (To * s.hand[k].point - current * s.hand[k].point) / h;
        const Eigen::Vector3d d_hand = (Th * s.hand_local[k] - H0 * s.hand_local[k]) / h;
        for (int j = 0; j < 3; ++j)
          EXPECT_NEAR(rows(r++), (d_obj - d_hand).dot(H0.linear().col(j)), 1e-5);
      }
    }
  }
}

TEST(HfvcContacts, IndependentRowsKeepTheRowSpace) {
  const Primitive box = Primitive::cuboid(0.1, 0.08, 0.06);
  const Pose current = make_pose({0, 0, 0.03}, Eigen::Matrix3d::Identity());
  const auto cs = find_environment_contacts(box, current, current, Shelf{}.planes());
  const ContactState s =
      make_contact_state(cs, HandContact::at({-0.05, 0, 0}, {-1, 0, 0}), current);
  Eigen::MatrixXd N;
  velocity_constraints(s, &N);
  ASSERT_EQ(N.rows(), 15);  // 4 sticking corners + hand
  const Eigen::MatrixXd B = independent_rows(N);
  EXPECT_EQ(B.rows(), 9);  // object fixed (6) + hand point fixed (3)
  EXPECT_TRUE((B * B.transpose()).isIdentity(1e-12));
  // Same null space: N·x = 0 ⇔ B·x = 0 (project N's rows on B's span).
  EXPECT_LT((N - N * B.transpose() * B).norm(), 1e-12);
  // Four sticking corners leave no motion.
  EXPECT_EQ(environment_motion_basis(s).cols(), 0);
}

TEST(HfvcContacts, SpatialInertiaOfKnownShapes) {
  const Matrix6d Mb = spatial_inertia(Primitive::cuboid(0.1, 0.2, 0.3), 2.0);
  EXPECT_NEAR(Mb(0, 0), 2.0, 1e-15);
  EXPECT_NEAR(Mb(3, 3), 2.0 / 12 * (0.04 + 0.09), 1e-15);
  EXPECT_NEAR(Mb(5, 5), 2.0 / 12 * (0.01 + 0.04), 1e-15);
  const Matrix6d Mc = spatial_inertia(Primitive::cylinder(0.05, 0.2), 1.0);
  EXPECT_NEAR(Mc(5, 5), 0.5 * 0.05 * 0.05, 1e-15);
  EXPECT_NEAR(Mc(3, 3), (3 * 0.0025 + 0.04) / 12, 1e-15);
}

TEST(HfvcForceDirection, OrthonormalOrthogonalToMotionAndClosestToNormal) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  Vector6d n_h = Vector6d::Zero();
  n_h(2) = 1;
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d v;
    for (int i = 0; i < 6; ++i) v(i) = g(rng);
    const ForceDirection d = compute_force_direction(v, n_h, 2 * M_PI / 180);
    ASSERT_EQ(d.n_f, 1);
    EXPECT_TRUE((d.T * d.T.transpose()).isIdentity(1e-12));
    const Vector6d tf = d.T.row(0).transpose();
    EXPECT_NEAR(tf.dot(v), 0, 1e-12);
    // Closest to n_h among unit vectors orthogonal to v: compare with random candidates.
    for (int k = 0; k < 20; ++k) {
      Vector6d c;
      for (int i = 0; i < 6; ++i) c(i) = g(rng);
      c -= c.dot(v) / v.squaredNorm() * v;
      c.normalize();
      EXPECT_LE((tf - n_h).norm(), (c - n_h).norm() + 1e-12);
    }
    // T_vᵀ(T_v v) = v: the velocity directions carry all of v_h.
    const Eigen::MatrixXd Tv = d.T.bottomRows(5);
    EXPECT_TRUE((Tv.transpose() * (Tv * v)).isApprox(v, 1e-12));
  }
}

TEST(HfvcForceDirection, ParallelMotionIsAPureVelocityPush) {
  Vector6d n_h = Vector6d::Zero(), v = Vector6d::Zero();
  n_h(2) = 1;
  v(2) = 0.05;
  v(0) = 0.05 * std::tan(1 * M_PI / 180);  // 1 degree off, inside the 2 degree tolerance
  const ForceDirection d = compute_force_direction(v, n_h, 2 * M_PI / 180);
  EXPECT_EQ(d.n_f, 0);
  EXPECT_TRUE((d.T * d.T.transpose()).isIdentity(1e-12));
  EXPECT_TRUE(d.T.row(0).transpose().isApprox(v.normalized(), 1e-12));
  // No motion at all: the force direction is the normal itself.
  const ForceDirection still = compute_force_direction(Vector6d::Zero(), n_h, 2 * M_PI / 180);
  EXPECT_EQ(still.n_f, 1);
  EXPECT_TRUE(still.T.row(0).transpose().isApprox(n_h));
}

}  // namespace
}  // namespace shelfplan
