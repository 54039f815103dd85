#include "optim/hfvc/qp_export.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "optim/qp_yaml.h"

namespace shelfplan {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string field(const std::string& a, const std::string& b, const std::string& c) {
  return "    " + a + std::string(a.size() < 10 ? 10 - a.size() : 1, ' ') + b +
         std::string(b.size() < 10 ? 10 - b.size() : 1, ' ') + c + "\n";
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string qp_to_qps(const QpData& qp) {
  if (!qp.cones.empty())
    throw std::invalid_argument("QPS cannot hold second-order cones (use the pyramid model)");
  const Eigen::Index n = qp.q.size(), m = qp.A.rows();
  auto x = [](Eigen::Index j) { return "x" + std::to_string(j); };
  auto c = [](Eigen::Index i) { return "c" + std::to_string(i); };
  std::vector<char> kind(static_cast<size_t>(m), 0);  // E, L, G, or 0 (free row: left out)
  for (Eigen::Index i = 0; i < m; ++i) {
    const double l = qp.l(i), u = qp.u(i);
    if (l == u)
      kind[i] = 'E';
    else if (std::isfinite(l))
      kind[i] = 'G';
    else if (std::isfinite(u))
      kind[i] = 'L';
  }
  std::string out = "NAME          " + (qp.name.empty() ? std::string("QP") : qp.name) + "\n";
  out += "ROWS\n N  obj\n";
  for (Eigen::Index i = 0; i < m; ++i)
    if (kind[i]) out += std::string(" ") + kind[i] + "  " + c(i) + "\n";
  out += "COLUMNS\n";
  for (Eigen::Index j = 0; j < n; ++j) {
    if (qp.q(j) != 0) out += field(x(j), "obj", num(qp.q(j)));
    for (Eigen::Index i = 0; i < m; ++i)
      if (kind[i] && qp.A(i, j) != 0) out += field(x(j), c(i), num(qp.A(i, j)));
    if (qp.q(j) == 0 && (m == 0 || (qp.A.col(j).array() == 0).all()))
      out += field(x(j), "obj", "0");  // keep the column declared
  }
  out += "RHS\n";
  if (qp.r != 0) out += field("rhs", "obj", num(-qp.r));
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!kind[i]) continue;
    const double v = kind[i] == 'L' ? qp.u(i) : qp.l(i);
    if (v != 0) out += field("rhs", c(i), num(v));
  }
  bool ranges = false;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (kind[i] != 'G' || !std::isfinite(qp.u(i))) continue;
    if (!ranges) out += "RANGES\n";
    ranges = true;
    out += field("rng", c(i), num(qp.u(i) - qp.l(i)));
  }
  out += "BOUNDS\n";
  for (Eigen::Index j = 0; j < n; ++j) {
    const double lb = qp.lb.size() ? qp.lb(j) : -kInf, ub = qp.ub.size() ? qp.ub(j) : kInf;
    if (lb == ub) {
      out += " FX " + field("bnd", x(j), num(lb)).substr(4);
      continue;
    }
    if (!std::isfinite(lb) && !std::isfinite(ub)) {
      out += " FR bnd       " + x(j) + "\n";
      continue;
    }
    if (std::isfinite(lb))
      out += " LO " + field("bnd", x(j), num(lb)).substr(4);
    else
      out += " MI bnd       " + x(j) + "\n";
    if (std::isfinite(ub)) out += " UP " + field("bnd", x(j), num(ub)).substr(4);
  }
  bool quad = false;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j; i < n; ++i) {
      if (qp.P(i, j) == 0) continue;
      if (!quad) out += "QUADOBJ\n";
      quad = true;
      out += field(x(j), x(i), num(qp.P(i, j)));
    }
  }
  out += "ENDATA\n";
  return out;
}

bool is_qp_export_path(const std::string& path) {
  return ends_with(path, ".qps") || ends_with(path, ".QPS") || ends_with(path, ".yaml") ||
         ends_with(path, ".yml");
}

std::string export_qp_text(const QpData& qp, const std::string& path,
                           const std::optional<double>& reference_objective,
                           const std::string& description) {
  if (ends_with(path, ".qps") || ends_with(path, ".QPS")) return qp_to_qps(qp);
  if (ends_with(path, ".yaml") || ends_with(path, ".yml"))
    return qp_to_yaml(QuadraticProgram(qp), reference_objective, description);
  throw std::invalid_argument("unknown QP file extension in '" + path + "' (use .yaml or .qps)");
}

}  // namespace shelfplan
