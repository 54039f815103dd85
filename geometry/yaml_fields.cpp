#include "geometry/yaml_fields.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace shelfplan {
namespace {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }
int column_of(const YAML::Node& n) { return n.Mark().column >= 0 ? n.Mark().column + 1 : 0; }

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string describe(Range r) {
  std::ostringstream s;
  s << (r.min_open ? "(" : "[") << r.min << ", " << r.max << "]";
  return s.str();
}

YamlDocument parse(std::istream& in, const std::string& name) {
  try {
    YamlDocument doc{name, YAML::Load(in)};
    if (!doc.root.IsDefined() || doc.root.IsNull())
      throw InputError(name, 0, 0, "", "file is empty");
    return doc;
  } catch (const YAML::ParserException& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg);
  }
}

}  // namespace

YamlDocument load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "", "cannot open file");
  return parse(in, path);
}

YamlDocument load_yaml_string(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return parse(in, name);
}

void fail_at(const YAML::Node& node, const std::string& file, const std::string& field,
             const std::string& message) {
  throw InputError(file, line_of(node), column_of(node), field, message);
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(node),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsMap())
    fail_at(node_, file_, path_.empty() ? "<root>" : path_, "must be a mapping of key: value");
}

std::string YamlMap::field(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::fail(const std::string& key, const std::string& message) const {
  YAML::Node n = node_[key];
  fail_at(n.IsDefined() ? n : node_, file_, field(key), message);
}

void YamlMap::fail_here(const std::string& message) const {
  fail_at(node_, file_, path_.empty() ? "<root>" : path_, message);
}

bool YamlMap::has(const std::string& key) const {
  used_->insert(key);
  return node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlMap::require(const std::string& key) const {
  used_->insert(key);
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) fail_at(node_, file_, field(key), "missing required field");
  return n;
}

YAML::Node YamlMap::node(const std::string& key) const { return require(key); }

double YamlMap::to_number(const YAML::Node& n, const std::string& key, Range range) const {
  if (!n.IsScalar()) fail_at(n, file_, field(key), "must be a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(n, file_, field(key), "must be a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail_at(n, file_, field(key), "must be finite");
  bool below = range.min_open ? v <= range.min : v < range.min;
  if (below || v > range.max)
    fail_at(n, file_, field(key), "value " + n.Scalar() + " out of range " + describe(range));
  return v;
}

double YamlMap::number(const std::string& key, Range range) const {
  return to_number(require(key), key, range);
}

double YamlMap::number_or(const std::string& key, double fallback, Range range) const {
  return has(key) ? number(key, range) : fallback;
}

int YamlMap::integer_or(const std::string& key, int fallback, int min, int max) const {
  if (!has(key)) return fallback;
  YAML::Node n = require(key);
  int v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    fail_at(n, file_, field(key), "must be an integer");
  }
  if (v < min || v > max)
    fail_at(n, file_, field(key),
            "value " + std::to_string(v) + " out of range [" + std::to_string(min) + ", " +
                std::to_string(max) + "]");
  return v;
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  YAML::Node n = require(key);
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail_at(n, file_, field(key), "must be true or false");
  }
}

std::string YamlMap::string(const std::string& key) const {
  YAML::Node n = require(key);
  if (!n.IsScalar()) fail_at(n, file_, field(key), "must be a string");
  return n.Scalar();
}

std::string YamlMap::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& choices) const {
  std::string v = string(key);
  if (choices.empty()) return v;
  for (const auto& c : choices)
    if (c == v) return v;
  fail(key, "'" + v + "' is not one of: " + join(choices));
}

std::string YamlMap::choice_or(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) const {
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> YamlMap::numbers(const std::string& key, size_t expected_size,
                                     Range range) const {
  YAML::Node n = require(key);
  if (!n.IsSequence()) fail_at(n, file_, field(key), "must be a list of numbers");
  if (expected_size && n.size() != expected_size)
    fail_at(n, file_, field(key),
            "must have " + std::to_string(expected_size) + " numbers, got " +
                std::to_string(n.size()));
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i)
    out.push_back(to_number(n[i], key + "[" + std::to_string(i) + "]", range));
  return out;
}

Eigen::Vector3d YamlMap::vec3(const std::string& key, Range range) const {
  auto v = numbers(key, 3, range);
  return {v[0], v[1], v[2]};
}

YamlMap YamlMap::map(const std::string& key) const {
  return YamlMap(require(key), file_, field(key));
}

std::vector<YAML::Node> YamlMap::sequence(const std::string& key) const {
  YAML::Node n = require(key);
  if (!n.IsSequence()) fail_at(n, file_, field(key), "must be a list");
  return {n.begin(), n.end()};
}

void YamlMap::finish() const {
  std::vector<std::string> known(used_->begin(), used_->end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!used_->count(key))
      fail_at(it->first, file_, field(key), "unknown key (known here: " + join(known) + ")");
  }
}

}  // namespace shelfplan
