#include "optim/hfvc/contact_jacobian.h"

#include <Eigen/QR>

namespace shelfplan {

Row6d point_row(const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  Row6d r;
  r.head<3>() = d.transpose();
  r.tail<3>() = p.cross(d).transpose();
  return r;
}

void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d* t1, Eigen::Vector3d* t2) {
  // Start from the axis least aligned with n: well conditioned, and deterministic, so the same
  // plane gives the same tangents at every control step.
  int least = 0;
  n.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(least);
  *t1 = (e - e.dot(n) * n).normalized();
  *t2 = n.cross(*t1);
}

int ContactState::num_velocity_rows() const {
  int rows = 3 * static_cast<int>(hand.size());
  for (ContactMode m : env_modes) rows += m == ContactMode::kSticking ? 3 : 1;
  return rows;
}

ContactState make_contact_state(const std::vector<EnvironmentContact>& contacts,
                                const HandContact& hand, const Pose& current) {
  ContactState s;
  const Eigen::Matrix3d Rt = current.linear().transpose();
  const Pose inv = current.inverse();
  for (size_t i = 0; i < contacts.size(); ++i) {
    const EnvironmentContact& c = contacts[i];
    if (c.mode == ContactMode::kSeparating) continue;
    // Tangents are built in the world (fixed per plane) and rotated in, so the force
    // components of one contact mean the same directions at every step.
    Eigen::Vector3d t1, t2;
    tangent_basis(c.normal, &t1, &t2);
    ContactFrame f;
    f.point =
        c.mode == ContactMode::kSticking ? Eigen::Vector3d(inv * c.world_point) : c.object_point;
    f.normal = Rt * c.normal;
    f.t1 = Rt * t1;
    f.t2 = Rt * t2;
    s.env.push_back(f);
    s.env_modes.push_back(c.mode);
    s.env_source.push_back(static_cast<int>(i));
  }
  s.object_from_hand = hand.object_from_hand();
  const Eigen::Matrix3d& RH = s.object_from_hand.linear();
  for (const Eigen::Vector3d& q : hand.points()) {
    ContactFrame f;
    f.point = s.object_from_hand * q;
    f.normal = RH.col(2);
    f.t1 = RH.col(0);
    f.t2 = RH.col(1);
    s.hand.push_back(f);
    s.hand_local.push_back(q);
  }
  return s;
}

void velocity_constraints(const ContactState& state, Eigen::MatrixXd* N) {
  N->setZero(state.num_velocity_rows(), 12);
  int row = 0;
  for (size_t i = 0; i < state.env.size(); ++i) {
    const ContactFrame& f = state.env[i];
    N->block<1, 6>(row++, 0) = point_row(f.point, f.normal);
    if (state.env_modes[i] != ContactMode::kSticking) continue;
    N->block<1, 6>(row++, 0) = point_row(f.point, f.t1);
    N->block<1, 6>(row++, 0) = point_row(f.point, f.t2);
  }
  const Eigen::Matrix3d& RH = state.object_from_hand.linear();
  for (size_t k = 0; k < state.hand.size(); ++k) {
    for (int j = 0; j < 3; ++j) {
      // The object's material point and the hand's coincide at c_k and move together: the
      // same velocity component along hand axis j, seen from the object and from the hand.
      N->block<1, 6>(row, 0) = point_row(state.hand[k].point, RH.col(j));
      N->block<1, 6>(row, 6) = -point_row(state.hand_local[k], Eigen::Vector3d::Unit(j));
      ++row;
    }
  }
}

Eigen::MatrixXd independent_rows(const Eigen::MatrixXd& N, double tolerance) {
  if (N.rows() == 0) return Eigen::MatrixXd(0, N.cols());
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(N.transpose());
  qr.setThreshold(tolerance);
  const Eigen::Index r = qr.rank();
  const Eigen::MatrixXd Q = qr.householderQ();
  return Q.leftCols(r).transpose();
}

Eigen::MatrixXd environment_motion_basis(const ContactState& state) {
  int rows = 0;
  for (ContactMode m : state.env_modes) rows += m == ContactMode::kSticking ? 3 : 1;
  if (rows == 0) return Eigen::MatrixXd::Identity(6, 6);
  Eigen::MatrixXd Ne(rows, 6);
  int row = 0;
  for (size_t i = 0; i < state.env.size(); ++i) {
    const ContactFrame& f = state.env[i];
    Ne.row(row++) = point_row(f.point, f.normal);
    if (state.env_modes[i] != ContactMode::kSticking) continue;
    Ne.row(row++) = point_row(f.point, f.t1);
    Ne.row(row++) = point_row(f.point, f.t2);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ne.transpose());
  qr.setThreshold(1e-10);
  const Eigen::Index r = qr.rank();
  const Eigen::MatrixXd Q = qr.householderQ();
  return Q.rightCols(6 - r);
}

Matrix6d spatial_inertia(const Primitive& primitive, double mass) {
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d s = primitive.size;
  Eigen::Vector3d I;
  if (primitive.type == PrimitiveType::kCuboid) {
    I << s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
        s.x() * s.x() + s.y() * s.y();
    I *= mass / 12.0;
  } else {
    const double r = primitive.radius(), h = primitive.height();
    I << mass * (3 * r * r + h * h) / 12.0, mass * (3 * r * r + h * h) / 12.0, 0.5 * mass * r * r;
  }
  M.bottomRightCorner<3, 3>() = I.asDiagonal();
  return M;
}

}  // namespace shelfplan
