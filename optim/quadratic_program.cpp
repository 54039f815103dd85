#include "optim/quadratic_program.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace shelfplan {
namespace {

std::string dims(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

// First non-finite entry of `m`, as "name(i,j)", or "".
std::string first_non_finite(const Eigen::MatrixXd& m, const std::string& name) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j)))
        return name + "(" + std::to_string(i) + "," + std::to_string(j) + ") is not finite";
  return "";
}

std::string first_non_finite(const Eigen::VectorXd& v, const std::string& name) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v(i))) return name + "[" + std::to_string(i) + "] is not finite";
  return "";
}

// Lower/upper pairs may be infinite, but only outwards, and never NaN or crossed.
std::string check_range(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                        const std::string& lo_name, const std::string& hi_name) {
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (std::isnan(lo(i))) return lo_name + at + " is NaN";
    if (std::isnan(hi(i))) return hi_name + at + " is NaN";
    if (lo(i) == kInf) return lo_name + at + " is +infinity";
    if (hi(i) == -kInf) return hi_name + at + " is -infinity";
    if (lo(i) > hi(i)) {
      std::ostringstream s;
      s << lo_name << at << " = " << lo(i) << " > " << hi_name << at << " = " << hi(i);
      return s.str();
    }
  }
  return "";
}

// Fills in the conventional defaults: empty P = 0, empty A = no rows, empty bounds = free.
QpData normalised(QpData d) {
  const Eigen::Index n = d.q.size();
  if (d.P.size() == 0) d.P = Eigen::MatrixXd::Zero(n, n);
  if (d.A.size() == 0 && d.l.size() == 0 && d.u.size() == 0) d.A.resize(0, n);
  if (d.lb.size() == 0) d.lb = Eigen::VectorXd::Constant(n, -kInf);
  if (d.ub.size() == 0) d.ub = Eigen::VectorXd::Constant(n, kInf);
  return d;
}

std::string check_normalised(const QpData& d) {
  const Eigen::Index n = d.q.size();
  if (n == 0) return "the problem has no variables (q is empty)";
  if (d.P.rows() != n || d.P.cols() != n)
    return "P is " + dims(d.P.rows(), d.P.cols()) + ", expected " + dims(n, n);
  if (d.A.cols() != n)
    return "A has " + std::to_string(d.A.cols()) + " columns, expected " + std::to_string(n);
  const Eigen::Index m = d.A.rows();
  if (d.l.size() != m || d.u.size() != m)
    return "l and u must have " + std::to_string(m) + " entries (rows of A), got " +
           std::to_string(d.l.size()) + " and " + std::to_string(d.u.size());
  if (d.lb.size() != n || d.ub.size() != n)
    return "lb and ub must have " + std::to_string(n) + " entries, got " +
           std::to_string(d.lb.size()) + " and " + std::to_string(d.ub.size());
  for (const std::string& e :
       {first_non_finite(d.P, "P"), first_non_finite(d.q, "q"), first_non_finite(d.A, "A")})
    if (!e.empty()) return e;
  if (!std::isfinite(d.r)) return "r is not finite";
  // Symmetry up to rounding of the input; the stored P is the exact symmetric part.
  const double scale = std::max(1.0, d.P.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i)
      if (std::abs(d.P(i, j) - d.P(j, i)) > 1e-12 * scale)
        return "P is not symmetric: P(" + std::to_string(i) + "," + std::to_string(j) + ") != P(" +
               std::to_string(j) + "," + std::to_string(i) + ")";
  if (std::string e = not_positive_semidefinite_reason(0.5 * (d.P + d.P.transpose())); !e.empty())
    return e;
  if (std::string e = check_range(d.l, d.u, "l", "u"); !e.empty()) return e;
  if (std::string e = check_range(d.lb, d.ub, "lb", "ub"); !e.empty()) return e;
  for (size_t k = 0; k < d.cones.size(); ++k) {
    const SecondOrderCone& c = d.cones[k];
    const std::string at = "cones[" + std::to_string(k) + "].";
    if (c.G.cols() != n || c.G.rows() < 1)
      return at + "G is " + dims(c.G.rows(), c.G.cols()) + ", expected k x " + std::to_string(n) +
             " with k >= 1";
    if (c.h.size() != c.G.rows())
      return at + "h has " + std::to_string(c.h.size()) + " entries, expected " +
             std::to_string(c.G.rows());
    if (c.c.size() != n)
      return at + "c has " + std::to_string(c.c.size()) + " entries, expected " + std::to_string(n);
    for (const std::string& e : {first_non_finite(c.G, at + "G"), first_non_finite(c.h, at + "h"),
                                 first_non_finite(c.c, at + "c")})
      if (!e.empty()) return e;
    if (!std::isfinite(c.d)) return at + "d is not finite";
  }
  return "";
}

}  // namespace

// Relative tolerance of the PSD test: Maros–Meszaros' VALUES, whose P is given to 6 digits,
// has an eigenvalue of about −1e-5·‖P‖ (P + 1e-6·I has no Cholesky factor, P + 1e-4·I has),
// which is the rounding of its data, not a non-convex objective; −‖x‖² is −1·‖P‖.
constexpr double kPsdTolerance = 1e-5;

std::string not_positive_semidefinite_reason(const Eigen::MatrixXd& P) {
  if (P.size() == 0) return "";
  const double norm = P.cwiseAbs().rowwise().sum().maxCoeff();
  const double tau = kPsdTolerance * std::max(1.0, norm);
  char buf[160];
  if (P.isDiagonal(0.0)) {  // the common case (weights, LPs): no factorisation needed
    Eigen::Index k = 0;
    const double least = P.diagonal().minCoeff(&k);
    if (least >= -tau) return "";
    std::snprintf(buf, sizeof buf, "P(%ld,%ld) = %.6g < 0", static_cast<long>(k),
                  static_cast<long>(k), least);
    return std::string("P is not positive semidefinite (the objective is not convex): ") + buf;
  }
  Eigen::MatrixXd shifted = P;
  shifted.diagonal().array() += tau;
  if (Eigen::LLT<Eigen::MatrixXd>(shifted).info() == Eigen::Success) return "";
  std::snprintf(buf, sizeof buf, "P + %.3g I has no Cholesky factor", tau);
  return std::string("P is not positive semidefinite (the objective is not convex): ") + buf;
}

std::string QuadraticProgram::check(const QpData& data) {
  return check_normalised(normalised(data));
}

QuadraticProgram::QuadraticProgram(QpData data) : d_(normalised(std::move(data))) {
  if (std::string e = check_normalised(d_); !e.empty())
    throw std::invalid_argument(d_.name.empty() ? e : d_.name + ": " + e);
  d_.P = 0.5 * (d_.P + d_.P.transpose()).eval();
}

bool QuadraticProgram::has_equalities() const {
  for (Eigen::Index i = 0; i < d_.l.size(); ++i)
    if (d_.l(i) == d_.u(i)) return true;
  return false;
}

bool QuadraticProgram::has_inequalities() const {
  for (Eigen::Index i = 0; i < d_.l.size(); ++i)
    if (d_.l(i) < d_.u(i) && (std::isfinite(d_.l(i)) || std::isfinite(d_.u(i)))) return true;
  return false;
}

bool QuadraticProgram::has_bounds() const {
  return d_.lb.array().isFinite().any() || d_.ub.array().isFinite().any();
}

double QuadraticProgram::objective(const Eigen::VectorXd& x) const {
  return 0.5 * x.dot(d_.P * x) + d_.q.dot(x) + d_.r;
}

}  // namespace shelfplan
