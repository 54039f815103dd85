#include "optim/qp_yaml.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "geometry/yaml_fields.h"

namespace shelfplan {
namespace {

double scalar(const YAML::Node& n, const std::string& file, const std::string& field,
              bool allow_infinite) {
  if (!n.IsScalar()) fail_at(n, file, field, "must be a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(n, file, field, "must be a number, got '" + n.Scalar() + "'");
  }
  if (std::isnan(v) || (!allow_infinite && !std::isfinite(v)))
    fail_at(n, file, field, allow_infinite ? "must not be NaN" : "must be finite");
  return v;
}

Eigen::VectorXd vector(const YamlMap& map, const std::string& key, Eigen::Index expected,
                       bool allow_infinite) {
  const YAML::Node n = map.node(key);
  const std::string field = map.field(key);
  if (!n.IsSequence()) fail_at(n, map.file(), field, "must be a list of numbers");
  if (expected >= 0 && static_cast<Eigen::Index>(n.size()) != expected)
    fail_at(n, map.file(), field,
            "must have " + std::to_string(expected) + " entries, got " + std::to_string(n.size()));
  Eigen::VectorXd v(static_cast<Eigen::Index>(n.size()));
  for (size_t i = 0; i < n.size(); ++i)
    v(static_cast<Eigen::Index>(i)) =
        scalar(n[i], map.file(), field + "[" + std::to_string(i) + "]", allow_infinite);
  return v;
}

// A list of rows, each of `cols` numbers; rows = −1 means any number of rows.
Eigen::MatrixXd matrix(const YamlMap& map, const std::string& key, Eigen::Index rows,
                       Eigen::Index cols) {
  const YAML::Node n = map.node(key);
  const std::string field = map.field(key);
  if (!n.IsSequence()) fail_at(n, map.file(), field, "must be a list of rows");
  if (rows >= 0 && static_cast<Eigen::Index>(n.size()) != rows)
    fail_at(n, map.file(), field,
            "must have " + std::to_string(rows) + " rows, got " + std::to_string(n.size()));
  Eigen::MatrixXd m(static_cast<Eigen::Index>(n.size()), cols);
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node row = n[i];
    const std::string rf = field + "[" + std::to_string(i) + "]";
    if (!row.IsSequence()) fail_at(row, map.file(), rf, "must be a list of numbers");
    if (static_cast<Eigen::Index>(row.size()) != cols)
      fail_at(row, map.file(), rf,
              "must have " + std::to_string(cols) + " entries, got " + std::to_string(row.size()));
    for (size_t j = 0; j < row.size(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          scalar(row[j], map.file(), rf + "[" + std::to_string(j) + "]", false);
  }
  return m;
}

QpFile parse(const YamlDocument& doc) {
  if (!doc.root.IsMap()) fail_at(doc.root, doc.file, "", "a QP file must be a mapping");
  const YamlMap map(doc.root, doc.file, "");
  QpData d;
  d.name = map.string_or("name", std::filesystem::path(doc.file).stem().string());
  map.string_or("description", "");
  d.q = vector(map, "q", -1, false);
  const Eigen::Index n = d.q.size();
  if (n == 0) map.fail("q", "must have at least one entry");
  d.P = map.has("P") ? matrix(map, "P", n, n) : Eigen::MatrixXd::Zero(n, n);
  d.r = map.number_or("r", 0.0);
  if (map.has("A")) {
    d.A = matrix(map, "A", -1, n);
    d.l = vector(map, "l", d.A.rows(), true);
    d.u = vector(map, "u", d.A.rows(), true);
  } else {
    if (map.has("l") || map.has("u")) map.fail("A", "l and u need the matrix A");
    d.A.resize(0, n);
    d.l.resize(0);
    d.u.resize(0);
  }
  d.lb = map.has("lb") ? vector(map, "lb", n, true) : Eigen::VectorXd::Constant(n, -kInf);
  d.ub = map.has("ub") ? vector(map, "ub", n, true) : Eigen::VectorXd::Constant(n, kInf);
  if (map.has("cones")) {
    const std::vector<YAML::Node> cones = map.sequence("cones");
    for (size_t k = 0; k < cones.size(); ++k) {
      const std::string path = map.field("cones") + "[" + std::to_string(k) + "]";
      if (!cones[k].IsMap()) fail_at(cones[k], doc.file, path, "must be a mapping");
      const YamlMap cm(cones[k], doc.file, path);
      SecondOrderCone c;
      c.G = matrix(cm, "G", -1, n);
      if (c.G.rows() == 0) cm.fail("G", "must have at least one row");
      c.h = vector(cm, "h", c.G.rows(), false);
      c.c = cm.has("c") ? vector(cm, "c", n, false) : Eigen::VectorXd::Zero(n);
      c.d = cm.number_or("d", 0.0);
      cm.finish();
      d.cones.push_back(std::move(c));
    }
  }
  std::optional<double> reference;
  if (map.has("reference_objective")) reference = map.number("reference_objective");
  map.finish();
  if (std::string e = QuadraticProgram::check(d); !e.empty()) fail_at(doc.root, doc.file, "", e);
  return {QuadraticProgram(std::move(d)), reference};
}

std::string num(double v) {
  if (v == kInf) return ".inf";
  if (v == -kInf) return "-.inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string list(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v(i));
  return s + "]";
}

std::string rows(const Eigen::MatrixXd& m, const std::string& indent) {
  std::string s;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    s += indent + "- " + list(m.row(i).transpose()) + "\n";
  return s;
}

}  // namespace

QpFile read_qp_yaml_file(const std::string& path) { return parse(load_yaml_file(path)); }

QpFile read_qp_yaml_string(const std::string& text, const std::string& name) {
  return parse(load_yaml_string(text, name));
}

std::string qp_to_yaml(const QuadraticProgram& qp, const std::optional<double>& reference,
                       const std::string& description) {
  std::ostringstream o;
  o << "name: \"" << qp.name() << "\"\n";
  if (!description.empty()) o << "description: \"" << description << "\"\n";
  o << "P:\n" << rows(qp.P(), "  ");
  o << "q: " << list(qp.q()) << "\n";
  o << "r: " << num(qp.r()) << "\n";
  if (qp.num_constraints() > 0) {
    o << "A:\n" << rows(qp.A(), "  ");
    o << "l: " << list(qp.l()) << "\n";
    o << "u: " << list(qp.u()) << "\n";
  }
  o << "lb: " << list(qp.lb()) << "\n";
  o << "ub: " << list(qp.ub()) << "\n";
  if (qp.has_cones()) {
    o << "cones:\n";
    for (const SecondOrderCone& c : qp.cones()) {
      o << "  - G:\n" << rows(c.G, "      ");
      o << "    h: " << list(c.h) << "\n";
      o << "    c: " << list(c.c) << "\n";
      o << "    d: " << num(c.d) << "\n";
    }
  }
  if (reference) o << "reference_objective: " << num(*reference) << "\n";
  return o.str();
}

}  // namespace shelfplan
