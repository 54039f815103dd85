#include "optim/hfvc/velocity_qp.h"

namespace shelfplan {

Vector6d desired_object_twist(const Pose& current, const Pose& subgoal) {
  return se3_log(current.inverse() * subgoal);
}

QpData build_velocity_qp(const Eigen::MatrixXd& rows, const Vector6d& v_des,
                         const VelocityQpOptions& options) {
  QpData qp;
  qp.name = "hfvc_velocity";
  Eigen::VectorXd w(12);
  const double wa = options.angular_weight * options.angular_weight;
  w << 1, 1, 1, wa, wa, wa, Eigen::VectorXd::Constant(6, options.hand_regularisation);
  // ½xᵀPx + qᵀx + r = ½ Σ w_i (x_i − x_des,i)² with x_des = [v_des; 0] (half the cost of (1):
  // the same minimiser, and P = I on v_o, the initial Hessian of quasi-Newton backends).
  qp.P = w.asDiagonal();
  qp.q = Eigen::VectorXd::Zero(12);
  qp.q.head<6>() = -w.head<6>().cwiseProduct(v_des);
  qp.r = 0.5 * v_des.dot(w.head<6>().cwiseProduct(v_des));
  qp.A = rows;
  qp.l = Eigen::VectorXd::Zero(rows.rows());
  qp.u = qp.l;
  return qp;
}

}  // namespace shelfplan
