#include "optim/qps_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "geometry/input_error.h"
#include "geometry/input_file.h"

namespace shelfplan {
namespace {

constexpr double kMpsInfinity = 1e30;

enum class Section {
  kNone,
  kName,
  kRows,
  kColumns,
  kRhs,
  kRanges,
  kBounds,
  kQuadobj,
  kQmatrix,
  kObjsense,
  kEnd
};

const char* section_name(Section s) {
  switch (s) {
    case Section::kNone:
      return "";
    case Section::kName:
      return "NAME";
    case Section::kRows:
      return "ROWS";
    case Section::kColumns:
      return "COLUMNS";
    case Section::kRhs:
      return "RHS";
    case Section::kRanges:
      return "RANGES";
    case Section::kBounds:
      return "BOUNDS";
    case Section::kQuadobj:
      return "QUADOBJ";
    case Section::kQmatrix:
      return "QMATRIX";
    case Section::kObjsense:
      return "OBJSENSE";
    case Section::kEnd:
      return "ENDATA";
  }
  return "";
}

struct Row {
  char type;  // 'E', 'L', 'G'
  double rhs = 0;
  std::optional<double> range;
};

class QpsParser {
 public:
  explicit QpsParser(std::string file) : file_(std::move(file)) {}

  QuadraticProgram parse(std::istream& in) {
    std::string line;
    while (std::getline(in, line)) {
      ++line_no_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '*') continue;
      std::vector<std::string> f = split(line);
      if (f.empty()) continue;
      if (!std::isspace(static_cast<unsigned char>(line[0]))) {
        header(f);
        if (section_ == Section::kEnd) break;
        continue;
      }
      // Free format first; names with spaces (fixed MPS, as in QFORPLAN or QGROW7) only parse
      // by columns, so a line that fails is read again in the fixed layout. Handlers validate
      // a whole line before they change anything, so a failed attempt leaves no trace.
      try {
        data(f);
      } catch (const InputError&) {
        const std::vector<std::string> fixed = split_fixed(line);
        if (fixed == f || fixed.empty()) throw;
        try {
          data(fixed);
        } catch (const InputError&) {
          data(f);  // report the free-format error
        }
      }
    }
    if (section_ != Section::kEnd) fail("ENDATA", "file ends without ENDATA");
    if (objective_row_.empty()) fail("ROWS", "no objective (N) row");
    return build();
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw InputError(file_, line_no_, 0, field, message);
  }
  [[noreturn]] void fail(const std::string& message) const {
    fail(section_name(section_), message);
  }

  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream s(line);
    std::string w;
    while (s >> w) out.push_back(w);
    return out;
  }

  // Fixed MPS fields (1-based columns 2–3, 5–12, 15–22, 25–36, 40–47, 50–61), trimmed, the
  // empty ones dropped.
  static std::vector<std::string> split_fixed(const std::string& line) {
    static const std::pair<size_t, size_t> kFields[] = {{1, 2},   {4, 8},  {14, 8},
                                                        {24, 12}, {39, 8}, {49, 12}};
    std::vector<std::string> out;
    for (const auto& [start, len] : kFields) {
      if (start >= line.size()) break;
      std::string f = line.substr(start, len);
      const size_t b = f.find_first_not_of(" \t");
      if (b == std::string::npos) continue;
      f = f.substr(b, f.find_last_not_of(" \t") - b + 1);
      out.push_back(f);
    }
    // Text beyond the last field is not fixed format.
    if (line.size() > 61 && line.find_first_not_of(" \t", 61) != std::string::npos) return {};
    return out;
  }

  double number(const std::string& text) const {
    const char* b = text.data();
    const char* e = b + text.size();
    if (b != e && *b == '+') ++b;
    double v = 0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e || std::isnan(v)) fail("'" + text + "' is not a number");
    if (v >= kMpsInfinity) return kInf;
    if (v <= -kMpsInfinity) return -kInf;
    return v;
  }

  void header(const std::vector<std::string>& f) {
    static const std::map<std::string, Section> kSections = {
        {"NAME", Section::kName},         {"ROWS", Section::kRows},
        {"COLUMNS", Section::kColumns},   {"RHS", Section::kRhs},
        {"RANGES", Section::kRanges},     {"BOUNDS", Section::kBounds},
        {"QUADOBJ", Section::kQuadobj},   {"QMATRIX", Section::kQmatrix},
        {"OBJSENSE", Section::kObjsense}, {"ENDATA", Section::kEnd}};
    const auto it = kSections.find(f[0]);
    if (it == kSections.end()) fail("", "unknown section '" + f[0] + "'");
    if (seen_.count(it->second)) fail(f[0], "section given twice");
    seen_.insert({it->second, true});
    section_ = it->second;
    if (section_ == Section::kName) {
      if (f.size() > 2) fail("NAME", "expected one name");
      if (f.size() == 2) name_ = f[1];
    } else if (section_ == Section::kObjsense) {
      if (f.size() == 2) objsense(f[1]);
    } else if (f.size() != 1) {
      fail(f[0], "unexpected text after the section name");
    }
    if ((section_ == Section::kQuadobj || section_ == Section::kQmatrix) &&
        (seen_.count(Section::kQuadobj) + seen_.count(Section::kQmatrix) > 1))
      fail(f[0], "QUADOBJ and QMATRIX are exclusive");
  }

  void objsense(const std::string& s) {
    if (s == "MIN" || s == "MINIMIZE") return;
    if (s == "MAX" || s == "MAXIMIZE")
      fail("OBJSENSE", "MAX is not supported (a convex QP minimises)");
    fail("OBJSENSE", "expected MIN or MAX, got '" + s + "'");
  }

  void data(const std::vector<std::string>& f) {
    switch (section_) {
      case Section::kNone:
        fail("", "data before any section");
      case Section::kName:
        fail("NAME", "unexpected data line");
      case Section::kObjsense:
        if (f.size() != 1) fail("expected MIN or MAX");
        return objsense(f[0]);
      case Section::kRows:
        return rows(f);
      case Section::kColumns:
        return columns(f);
      case Section::kRhs:
        return rhs(f);
      case Section::kRanges:
        return ranges(f);
      case Section::kBounds:
        return bounds(f);
      case Section::kQuadobj:
      case Section::kQmatrix:
        return quadratic(f);
      case Section::kEnd:
        return;
    }
  }

  void rows(const std::vector<std::string>& f) {
    if (f.size() != 2) fail("expected: TYPE NAME");
    const std::string& type = f[0];
    const std::string& name = f[1];
    if (row_index_.count(name) || name == objective_row_ || free_rows_.count(name))
      fail("row '" + name + "' defined twice");
    if (type == "N") {
      if (objective_row_.empty())
        objective_row_ = name;
      else
        free_rows_.insert({name, true});
      return;
    }
    if (type != "E" && type != "L" && type != "G")
      fail("row type must be N, E, L or G, got '" + type + "'");
    row_index_[name] = static_cast<int>(rows_.size());
    rows_.push_back(Row{type[0], 0, std::nullopt});
  }

  int column(const std::string& name) const {
    const auto it = col_index_.find(name);
    if (it == col_index_.end()) fail("unknown column '" + name + "'");
    return it->second;
  }

  // -1 for the objective row, -2 for an ignored free row.
  int row(const std::string& name) const {
    if (name == objective_row_) return -1;
    if (free_rows_.count(name)) return -2;
    const auto it = row_index_.find(name);
    if (it == row_index_.end()) fail("unknown row '" + name + "'");
    return it->second;
  }

  void columns(const std::vector<std::string>& f) {
    if (f.size() >= 2 && f[1] == "'MARKER'") fail("integer variables are not supported");
    if (f.size() != 3 && f.size() != 5) fail("expected: COLUMN ROW VALUE [ROW VALUE]");
    const std::string& name = f[0];
    std::vector<std::pair<int, double>> values;
    for (size_t k = 1; k + 1 < f.size(); k += 2) {
      const int i = row(f[k]);
      const double v = number(f[k + 1]);
      if (!std::isfinite(v))
        fail("coefficient of '" + name + "' in row '" + f[k] + "' is infinite");
      values.push_back({i, v});
    }
    // Entries of one column are usually contiguous; a column named again later is still the
    // same column (duplicate entries are caught below).
    auto it = col_index_.find(name);
    if (it == col_index_.end()) {
      it = col_index_.emplace(name, static_cast<int>(col_names_.size())).first;
      col_names_.push_back(name);
      q_.push_back(0);
    }
    const int j = it->second;
    for (size_t k = 1; k + 1 < f.size(); k += 2) {
      const int i = values[(k - 1) / 2].first;
      const double v = values[(k - 1) / 2].second;
      if (i == -1) {
        q_[j] += v;
      } else if (i >= 0) {
        if (!entries_.emplace(std::make_pair(i, j), v).second)
          fail("coefficient of '" + name + "' in row '" + f[k] + "' given twice");
      }
    }
  }

  // RHS and RANGES lines: [SET] ROW VALUE [ROW VALUE]; the set name is optional.
  template <typename Apply>
  void row_values(const std::vector<std::string>& f, Apply apply) {
    size_t start;
    if (f.size() == 2 || f.size() == 4)
      start = 0;
    else if (f.size() == 3 || f.size() == 5)
      start = 1;
    else
      fail("expected: [SET] ROW VALUE [ROW VALUE]");
    std::vector<double> values;
    for (size_t k = start; k + 1 < f.size(); k += 2) {
      row(f[k]);  // validates the name
      values.push_back(number(f[k + 1]));
    }
    for (size_t k = start; k + 1 < f.size(); k += 2) apply(f[k], values[(k - start) / 2]);
  }

  void rhs(const std::vector<std::string>& f) {
    row_values(f, [&](const std::string& name, double v) {
      const int i = row(name);
      if (i == -1)
        constant_ = -v;  // the QPS convention: the objective row's RHS is minus the constant
      else if (i >= 0)
        rows_[i].rhs = v;
    });
  }

  void ranges(const std::vector<std::string>& f) {
    row_values(f, [&](const std::string& name, double v) {
      const int i = row(name);
      if (i < 0) fail("range on the objective or a free row '" + name + "'");
      if (rows_[i].range) fail("range of row '" + name + "' given twice");
      rows_[i].range = v;
    });
  }

  void bounds(const std::vector<std::string>& f) {
    if (f.empty()) return;
    const std::string& type = f[0];
    const bool needs_value = type == "UP" || type == "LO" || type == "FX";
    const bool no_value = type == "FR" || type == "MI" || type == "PL" || type == "BV";
    if (!needs_value && !no_value) {
      if (type == "LI" || type == "UI" || type == "SC")
        fail("integer/semicontinuous bound type '" + type + "' is not supported");
      fail("bound type must be UP, LO, FX, FR, MI, PL or BV, got '" + type + "'");
    }
    // TYPE [SET] COLUMN [VALUE]
    std::string col;
    std::optional<double> value;
    if (needs_value) {
      if (f.size() == 4) {
        col = f[2];
      } else if (f.size() == 3) {
        col = f[1];
      } else {
        fail("expected: " + type + " [SET] COLUMN VALUE");
      }
      value = number(f.back());
    } else {
      // BV may carry an (ignored) value; FR/MI/PL never do.
      if (f.size() == 2) {
        col = f[1];
      } else if (f.size() == 3 && type != "BV") {
        col = f[2];
      } else if (f.size() == 3) {
        col = col_index_.count(f[2]) ? f[2] : f[1];
      } else if (f.size() == 4 && type == "BV") {
        col = f[2];
      } else {
        fail("expected: " + type + " [SET] COLUMN");
      }
    }
    const int j = column(col);
    ensure_bounds();
    if (type == "UP") {
      if (*value == -kInf) fail("upper bound of '" + col + "' is -infinity");
      ub_[j] = *value;
      if (*value < 0 && lb_[j] == 0 && !lb_set_[j]) lb_[j] = -kInf;
    } else if (type == "LO") {
      if (*value == kInf) fail("lower bound of '" + col + "' is +infinity");
      lb_[j] = *value;
      lb_set_[j] = true;
    } else if (type == "FX") {
      if (!std::isfinite(*value)) fail("fixed value of '" + col + "' is infinite");
      lb_[j] = ub_[j] = *value;
      lb_set_[j] = true;
    } else if (type == "FR") {
      lb_[j] = -kInf;
      ub_[j] = kInf;
      lb_set_[j] = true;
    } else if (type == "MI") {
      lb_[j] = -kInf;
      lb_set_[j] = true;
    } else if (type == "PL") {
      ub_[j] = kInf;
    } else {  // BV: the continuous relaxation
      lb_[j] = 0;
      ub_[j] = 1;
      lb_set_[j] = true;
    }
  }

  void ensure_bounds() {
    const size_t n = col_names_.size();
    if (lb_.size() == n) return;
    lb_.assign(n, 0.0);
    ub_.assign(n, kInf);
    lb_set_.assign(n, false);
  }

  void quadratic(const std::vector<std::string>& f) {
    if (f.size() != 3) fail("expected: COLUMN COLUMN VALUE");
    const int i = column(f[0]), j = column(f[1]);
    const double v = number(f[2]);
    if (!std::isfinite(v)) fail("quadratic coefficient is infinite");
    const auto key = std::make_pair(std::max(i, j), std::min(i, j));
    if (section_ == Section::kQuadobj) {
      if (!quad_.emplace(key, v).second)
        fail("entry (" + f[0] + ", " + f[1] +
             ") given twice (QUADOBJ lists each off-diagonal entry once)");
    } else {
      qmatrix_[{i, j}] = v;
    }
  }

  QuadraticProgram build() {
    ensure_bounds();
    const int n = static_cast<int>(col_names_.size());
    const int m = static_cast<int>(rows_.size());
    QpData d;
    d.name = name_;
    d.q = Eigen::Map<const Eigen::VectorXd>(q_.data(), n);
    d.r = constant_;
    d.P = Eigen::MatrixXd::Zero(n, n);
    for (const auto& [ij, v] : quad_) {
      d.P(ij.first, ij.second) = v;
      d.P(ij.second, ij.first) = v;
    }
    for (const auto& [ij, v] : qmatrix_) d.P(ij.first, ij.second) = v;
    d.A = Eigen::MatrixXd::Zero(m, n);
    for (const auto& [ij, v] : entries_) d.A(ij.first, ij.second) = v;
    d.l.resize(m);
    d.u.resize(m);
    for (int i = 0; i < m; ++i) {
      const Row& r = rows_[i];
      double lo = r.type == 'L' ? -kInf : r.rhs, hi = r.type == 'G' ? kInf : r.rhs;
      if (r.range) {
        const double R = std::abs(*r.range);
        if (r.type == 'E') {
          if (*r.range > 0)
            hi = r.rhs + R;
          else
            lo = r.rhs - R;
        } else if (r.type == 'L') {
          lo = r.rhs - R;
        } else {
          hi = r.rhs + R;
        }
      }
      d.l(i) = lo;
      d.u(i) = hi;
    }
    d.lb = Eigen::Map<const Eigen::VectorXd>(lb_.data(), n);
    d.ub = Eigen::Map<const Eigen::VectorXd>(ub_.data(), n);
    if (std::string e = QuadraticProgram::check(d); !e.empty())
      throw InputError(file_, 0, 0, "", e);
    return QuadraticProgram(std::move(d));
  }

  std::string file_;
  int line_no_ = 0;
  Section section_ = Section::kNone;
  std::map<Section, bool> seen_;
  std::string name_;
  std::string objective_row_;
  std::unordered_map<std::string, bool> free_rows_;
  std::unordered_map<std::string, int> row_index_, col_index_;
  std::vector<Row> rows_;
  std::vector<std::string> col_names_;
  std::vector<double> q_;
  std::map<std::pair<int, int>, double> entries_, quad_, qmatrix_;
  std::vector<double> lb_, ub_;
  std::vector<bool> lb_set_;
  double constant_ = 0;
};

}  // namespace

QuadraticProgram read_qps_string(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return QpsParser(name).parse(in);
}

QuadraticProgram read_qps_file(const std::string& path) {
  std::istringstream in(read_input_file(path));
  return QpsParser(path).parse(in);
}

}  // namespace shelfplan
