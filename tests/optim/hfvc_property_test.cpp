// Property tests of HFVC synthesis over seeded random configurations
// (hfvc_random_problems.h): every ok command satisfies its constraints within 1e-6, checked
// here from the command's own output; T is orthonormal; the cones hold; an infeasible_force
// verdict comes with a measured imbalance; and every backend that accepts the QPs gives the
// same command as the reference backend within tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>

#include "hfvc_random_problems.h"
#include "optim/solver_registry.h"

namespace shelfplan {
namespace {

constexpr int kConfigurations = 1000;
constexpr uint64_t kSeed = 20240611;

// World velocity of the material point of the object at world point x.
Eigen::Vector3d point_velocity(const HfvcProblem& p, const HfvcCommand& c,
                               const Eigen::Vector3d& x) {
  const Eigen::Matrix3d& R = p.current.linear();
  const Eigen::Vector3d r = R.transpose() * (x - p.current.translation());
  return R * (c.v_o.head<3>() + c.v_o.tail<3>().cross(r));
}

// Checks an ok command from its public output only (not the diagnostics).
void check_ok_command(const HfvcProblem& p, const HfvcOptions& o, const HfvcCommand& c) {
  constexpr double tol = 1e-6;
  const HfvcDiagnostics& d = c.diagnostics;
  EXPECT_LE(d.velocity_residual, tol);
  EXPECT_LE(d.wrench_residual, tol);
  EXPECT_LE(d.hand_residual, tol);
  EXPECT_LE(d.max_cone_violation, tol);
  // T orthonormal, T_f ⟂ v_h, η_v = T_v v_h carries all of v_h, speed limits.
  ASSERT_EQ(c.n_f + c.n_v, 6);
  EXPECT_TRUE((c.T * c.T.transpose()).isIdentity(1e-9));
  if (c.n_f == 1) {
    EXPECT_NEAR(c.T.row(0).dot(c.v_h), 0, 1e-9);
    ASSERT_EQ(c.eta_f.size(), 1);
  } else {
    // Push: the hand normal (z_H) is parallel to v_h within the tolerance.
    const double cosine = std::abs(c.v_h(2)) / c.v_h.norm();
    EXPECT_GE(cosine, std::cos(o.parallel_tolerance) - 1e-12);
  }
  EXPECT_TRUE(c.eta_v.isApprox(c.T.bottomRows(c.n_v) * c.v_h, 1e-12) || c.v_h.norm() < 1e-12);
  EXPECT_LT((c.T.bottomRows(c.n_v).transpose() * c.eta_v - c.v_h).norm(), 1e-12);
  EXPECT_LE(c.v_h.head<3>().norm(), o.max_hand_speed * (1 + 1e-12));
  EXPECT_LE(c.v_h.tail<3>().norm(), o.max_hand_angular_speed * (1 + 1e-12));

  // Newton–Euler about the centroid from the reported world forces and points.
  const Eigen::Matrix3d& R = p.current.linear();
  const Eigen::Vector3d com = p.current.translation();
  Eigen::Vector3d force = p.mass * Eigen::Vector3d(0, 0, -o.gravity);
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (const HfvcContactResult& k : c.contacts) {
    const double mu = k.hand ? p.hand_friction : p.env_friction;
    if (k.mode == ContactMode::kSeparating) {
      EXPECT_EQ(k.lambda.norm(), 0);
      continue;
    }
    force += k.lambda;
    torque += (k.world_point - com).cross(k.lambda);
    const double fn = k.lambda.dot(k.normal);
    EXPECT_GE(fn, -tol);
    EXPECT_LE((k.lambda - fn * k.normal).norm() - mu * fn, tol);
    if (k.hand) continue;
    // Contact kinematics of the mode, from v_o.
    const Eigen::Vector3d u = point_velocity(p, c, k.world_point);
    if (k.mode == ContactMode::kSticking) {
      EXPECT_LE(u.norm(), tol);
    } else {
      EXPECT_LE(std::abs(u.dot(k.normal)), tol);
      const Eigen::Vector3d slip = u - u.dot(k.normal) * k.normal;
      if (slip.norm() > 1e-9) {
        // Sliding friction on the cone boundary, opposite to the slip.
        const Eigen::Vector3d expected = fn * (k.normal - mu * slip.normalized());
        EXPECT_LE((k.lambda - expected).norm(), tol);
      }
    }
  }
  EXPECT_LE((force - p.mass * R * c.acceleration.head<3>()).lpNorm<Eigen::Infinity>(), tol);
  // Torque: I_c α in the world (the inertia is diagonal in the object frame).
  Eigen::Vector3d I;
  const Eigen::Vector3d s = p.primitive.size;
  if (p.primitive.type == PrimitiveType::kCuboid) {
    I << s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
        s.x() * s.x() + s.y() * s.y();
    I *= p.mass / 12;
  } else {
    const double r = p.primitive.radius(), h = p.primitive.height();
    I << p.mass * (3 * r * r + h * h) / 12, p.mass * (3 * r * r + h * h) / 12, 0.5 * p.mass * r * r;
  }
  const Eigen::Vector3d Ia = R * I.cwiseProduct(c.acceleration.tail<3>());
  EXPECT_LE((torque - Ia).lpNorm<Eigen::Infinity>(), tol);
  // Hand velocity: the hand point moves with the object point it touches.
  for (const HfvcContactResult& k : c.contacts) {
    if (!k.hand) continue;
    const Eigen::Vector3d q = c.hand_frame.inverse() * k.world_point;
    const Eigen::Vector3d u_hand =
        c.hand_frame.linear() * (c.v_h.head<3>() + c.v_h.tail<3>().cross(q));
    EXPECT_LE((u_hand - point_velocity(p, c, k.world_point)).norm(), tol);
  }
}

TEST(HfvcProperty, RandomConfigurationsGiveValidCommands) {
  // Draw configurations until kConfigurations of them gave ok commands (each checked), and
  // check the verdict of every other one too.
  std::mt19937_64 rng(kSeed);
  std::map<std::string, int> statuses;
  int ok = 0, drawn = 0;
  while (ok < kConfigurations && drawn < 10 * kConfigurations) {
    testing::RandomHfvc r = testing::random_hfvc(rng);
    ++drawn;
    // The fastest backend for the cone model (shelfplan-gi takes no cones); the next test
    // compares backends.
    r.options.solver =
        r.options.force.cone_model == ConeModel::kPyramid ? "shelfplan-gi" : "nlopt-slsqp";
    const HfvcCommand c = synthesize_hfvc(r.problem, r.options);
    ++statuses[std::string(to_string(c.status)) + "/" + r.kind];
    SCOPED_TRACE("configuration " + std::to_string(drawn) + " (" + r.kind + "): " + c.message);
    if (c.ok()) {
      ++ok;
      check_ok_command(r.problem, r.options, c);
    } else if (c.status == HfvcStatus::kInfeasibleForce) {
      EXPECT_GT(c.diagnostics.elastic_slack, r.options.infeasibility_tolerance);
    }
    if (::testing::Test::HasFailure()) break;  // one configuration's report is enough
  }
  std::printf("  %d configurations drawn for %d ok commands\n", drawn, ok);
  for (const auto& [k, n] : statuses) std::printf("  %-32s %d\n", k.c_str(), n);
  EXPECT_GE(ok, kConfigurations);
  // A backend may fail now and then, but not as a habit.
  int failures = 0;
  for (const auto& [k, n] : statuses)
    if (k.rfind("solver_failure", 0) == 0) failures += n;
  // 1 in 40: SLSQP (the cone configurations) now reports `inaccurate` when shelfplan's
  // estimate of its multipliers misses 1e-6 (74 of 3319 drawn; 1 in 50 before that check).
  EXPECT_LE(failures, drawn / 40);
}

// Different backends on the same configurations: when both accept the QPs, the statuses agree
// and an ok command is the same within tolerance (unique optimum: the cost is strictly convex
// in λ, and η and w are pinned or regularised). The reference is cgal-exact (exact
// arithmetic); Ipopt, ~50 ms a synthesis here, joins on the first kComparedIpopt.
TEST(HfvcProperty, BackendsAgree) {
  const std::set<std::string> known_defects = {"clp"};  // see hfvc_canonical_test.cpp
  constexpr int kCompared = 100, kComparedIpopt = 20;
  std::mt19937_64 rng(kSeed + 1);
  std::map<std::string, int> agreed, failed, compared;
  for (int i = 0; i < kCompared; ++i) {
    testing::RandomHfvc r = testing::random_hfvc(rng);
    // Pyramids, so that every QP backend can take the force QP.
    r.options.force.cone_model = ConeModel::kPyramid;
    r.options.solver = "cgal-exact";
    const HfvcCommand ref = synthesize_hfvc(r.problem, r.options);
    ASSERT_NE(ref.status, HfvcStatus::kSolverFailure) << ref.message;
    for (const Solver* solver : all_solvers()) {
      if (!solver->available() || solver->name() == "cgal-exact" ||
          known_defects.count(solver->name()) || (solver->name() == "ipopt" && i >= kComparedIpopt))
        continue;
      HfvcOptions o = r.options;
      o.solver = solver->name();
      const HfvcCommand c = synthesize_hfvc(r.problem, o);
      if (c.diagnostics.velocity_solver_status == "unsupported" ||
          c.diagnostics.force_solver_status == "unsupported")
        continue;
      ++compared[solver->name()];
      SCOPED_TRACE("configuration " + std::to_string(i) + " (" + r.kind + ") " + solver->name() +
                   ": " + c.message + " | cgal-exact: " + ref.message);
      if (c.status == HfvcStatus::kSolverFailure) {
        ++failed[solver->name()];
        continue;
      }
      EXPECT_EQ(c.status, ref.status);
      if (c.status != HfvcStatus::kOk || ref.status != HfvcStatus::kOk) {
        if (c.status == ref.status) ++agreed[solver->name()];
        continue;
      }
      // Tolerances from the backends' declared accuracy (1e-6 relative on QPs whose velocities
      // are ~0.05 and forces ~1): 1e-5 m/s, and T, which follows v_h/‖v_h‖, within 1e-3.
      EXPECT_LT((c.v_o - ref.v_o).norm(), 1e-5);
      EXPECT_LT((c.v_h - ref.v_h).norm(), 1e-5);
      ASSERT_EQ(c.n_f, ref.n_f);
      EXPECT_LT((c.T - ref.T).norm(), 1e-3);
      if (c.n_f) {
        EXPECT_NEAR(c.eta_f(0), ref.eta_f(0), 1e-3 * (1 + std::abs(ref.eta_f(0))));
      }
      double scale = 1;
      for (const auto& k : ref.contacts) scale = std::max(scale, k.lambda.norm());
      for (size_t j = 0; j < c.contacts.size(); ++j)
        EXPECT_LT((c.contacts[j].lambda - ref.contacts[j].lambda).norm(), 1e-3 * scale);
      if (!::testing::Test::HasFailure()) ++agreed[solver->name()];
    }
    if (::testing::Test::HasFailure()) break;
  }
  for (const auto& [name, n] : compared) {
    std::printf("  %-14s compared %3d  agreed %3d  solver_failure %3d\n", name.c_str(), n,
                agreed[name], failed[name]);
    // SLSQP: see RandomConfigurationsGiveValidCommands (estimated multipliers, 2 of 35).
    EXPECT_LE(failed[name], name == "nlopt-slsqp" ? n / 10 : n / 20) << name;
  }
}

}  // namespace
}  // namespace shelfplan
