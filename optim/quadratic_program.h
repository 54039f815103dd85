#pragma once
// A dense convex quadratic program, independent of any solver:
//
//   minimise    ½ xᵀPx + qᵀx + r
//   subject to  l ≤ Ax ≤ u                      (rows with l = u are equalities)
//               lb ≤ x ≤ ub                     (±infinity where unbounded)
//               ‖Gᵢx + hᵢ‖₂ ≤ cᵢᵀx + dᵢ           (optional second-order cones)
//
// QpData is the plain description; QuadraticProgram is a checked, immutable copy: dimensions
// agree, P is symmetric positive semidefinite (within a tolerance), every number is finite except
// infinite bounds, l ≤ u, lb ≤ ub.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace shelfplan {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct SecondOrderCone {
  Eigen::MatrixXd G;  // k × n
  Eigen::VectorXd h;  // k
  Eigen::VectorXd c;  // n
  double d = 0;
};

struct QpData {
  std::string name;
  Eigen::MatrixXd P;       // n × n, symmetric positive semidefinite
  Eigen::VectorXd q;       // n
  double r = 0;            // objective constant
  Eigen::MatrixXd A;       // m × n
  Eigen::VectorXd l, u;    // m
  Eigen::VectorXd lb, ub;  // n (empty = unbounded)
  std::vector<SecondOrderCone> cones;
};

// Why the symmetric P is not positive semidefinite ("" when it is): P + τI must have a
// Cholesky factor, τ = 1e-5 · max(1, ‖P‖∞) (the rounding of
// 6-digit data, see the .cpp). Every backend assumes convexity; a non-convex P
// made several report "solved" at a maximum.
std::string not_positive_semidefinite_reason(const Eigen::MatrixXd& P);

class QuadraticProgram {
 public:
  // Throws std::invalid_argument naming the first defect. Readers turn that into InputError.
  explicit QuadraticProgram(QpData data);
  // The defect that the constructor would throw for, or "" if the data is valid.
  static std::string check(const QpData& data);

  const std::string& name() const { return d_.name; }
  int num_variables() const { return static_cast<int>(d_.q.size()); }
  int num_constraints() const { return static_cast<int>(d_.A.rows()); }
  const Eigen::MatrixXd& P() const { return d_.P; }
  const Eigen::VectorXd& q() const { return d_.q; }
  double r() const { return d_.r; }
  const Eigen::MatrixXd& A() const { return d_.A; }
  const Eigen::VectorXd& l() const { return d_.l; }
  const Eigen::VectorXd& u() const { return d_.u; }
  const Eigen::VectorXd& lb() const { return d_.lb; }  // always size n after construction
  const Eigen::VectorXd& ub() const { return d_.ub; }
  const std::vector<SecondOrderCone>& cones() const { return d_.cones; }
  const QpData& data() const { return d_; }

  bool has_equalities() const;
  bool has_inequalities() const;  // rows with l < u
  bool has_bounds() const;        // any finite lb or ub
  bool has_cones() const { return !d_.cones.empty(); }

  double objective(const Eigen::VectorXd& x) const;

 private:
  QpData d_;
};

}  // namespace shelfplan
