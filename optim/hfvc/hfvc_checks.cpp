#include "optim/hfvc/hfvc_checks.h"

#include <algorithm>
#include <cmath>

namespace shelfplan {
namespace {

// World velocity of the object's material point at object-frame point p.
Eigen::Vector3d object_point_velocity(const HfvcCheckInput& in, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = in.v_o.head<3>(), w = in.v_o.tail<3>();
  return in.current.linear() * (v + w.cross(p));
}

}  // namespace

double velocity_residual(const HfvcCheckInput& in) {
  const ContactState& s = *in.state;
  const Eigen::Matrix3d& R = in.current.linear();
  double worst = 0;
  for (size_t i = 0; i < s.env.size(); ++i) {
    const Eigen::Vector3d u = object_point_velocity(in, s.env[i].point);
    if (s.env_modes[i] == ContactMode::kSticking)
      worst = std::max(worst, u.lpNorm<Eigen::Infinity>());
    else
      worst = std::max(worst, std::abs(u.dot(R * s.env[i].normal)));
  }
  const Pose W_T_H = in.current * s.object_from_hand;
  for (size_t k = 0; k < s.hand.size(); ++k) {
    const Eigen::Vector3d& q = s.hand_local[k];
    const Eigen::Vector3d u_hand = W_T_H.linear() * (in.v_h.head<3>() + in.v_h.tail<3>().cross(q));
    const Eigen::Vector3d u_obj = object_point_velocity(in, s.hand[k].point);
    worst = std::max(worst, (u_hand - u_obj).lpNorm<Eigen::Infinity>());
  }
  return worst;
}

double wrench_residual(const HfvcCheckInput& in) {
  const ContactState& s = *in.state;
  const Eigen::Matrix3d& R = in.current.linear();
  const Eigen::Vector3d com = in.current.translation();
  Eigen::Vector3d force = in.mass * Eigen::Vector3d(0, 0, -in.gravity);
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  auto add = [&](const Eigen::Vector3d& p_obj, const Eigen::Vector3d& f) {
    force += f;
    torque += (in.current * p_obj - com).cross(f);
  };
  for (size_t i = 0; i < s.env.size(); ++i) add(s.env[i].point, in.env_force_world[i]);
  for (size_t k = 0; k < s.hand.size(); ++k) add(s.hand[k].point, in.hand_force_world[k]);
  // M_o a in the body frame, rotated to the world.
  const Vector6d Ma = in.inertia * in.acceleration;
  force -= R * Ma.head<3>();
  torque -= R * Ma.tail<3>();
  return std::max(force.lpNorm<Eigen::Infinity>(), torque.lpNorm<Eigen::Infinity>());
}

double hand_residual(const HfvcCheckInput& in) {
  const ContactState& s = *in.state;
  const Eigen::Matrix3d R_WH = (in.current * s.object_from_hand).linear();
  Vector6d w = Vector6d::Zero();
  for (size_t k = 0; k < s.hand.size(); ++k) {
    const Eigen::Vector3d f = R_WH.transpose() * in.hand_force_world[k];
    w.head<3>() += f;
    w.tail<3>() += s.hand_local[k].cross(f);
  }
  return (in.T.transpose() * in.eta - w).lpNorm<Eigen::Infinity>();
}

double max_cone_violation(const HfvcCheckInput& in) {
  const ContactState& s = *in.state;
  const Eigen::Matrix3d& R = in.current.linear();
  double worst = 0;
  auto cone = [&](const Eigen::Vector3d& f, const Eigen::Vector3d& n, double mu) {
    const double fn = f.dot(n);
    const double ft = (f - fn * n).norm();
    worst = std::max({worst, -fn, ft - mu * fn});
    return fn;
  };
  for (size_t i = 0; i < s.env.size(); ++i) {
    const Eigen::Vector3d n = R * s.env[i].normal;
    const Eigen::Vector3d& f = in.env_force_world[i];
    const double fn = cone(f, n, in.env_friction);
    if (s.env_modes[i] != ContactMode::kSliding) continue;
    Eigen::Vector3d u = object_point_velocity(in, s.env[i].point);
    u -= u.dot(n) * n;
    if (u.norm() < 1e-12) continue;  // no slip to oppose at this step
    const Eigen::Vector3d boundary = fn * (n - in.env_friction * u.normalized());
    worst = std::max(worst, (f - boundary).lpNorm<Eigen::Infinity>());
  }
  const Eigen::Matrix3d R_WH = (in.current * s.object_from_hand).linear();
  for (size_t k = 0; k < s.hand.size(); ++k)
    cone(in.hand_force_world[k], R_WH.col(2), in.hand_friction);
  for (Eigen::Index k = 0; k < in.weights.size(); ++k) worst = std::max(worst, -in.weights(k));
  return worst;
}

}  // namespace shelfplan
