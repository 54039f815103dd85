#include "geometry/yaml_fields.h"

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "geometry/input_file.h"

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

// yaml-cpp keeps the first of two equal keys and drops the second without a word; a second
// document after `---` is dropped the same way. Both hide a user's edit, so both are errors.
// Aliases are walked where they are used; the node budget keeps an alias bomb from hanging.
void reject_duplicate_keys(const YAML::Node& n, const std::string& name, const std::string& path,
                           size_t* budget) {
  if (*budget == 0)
    fail_at(n, name, path, "document too large (more than 10^6 nodes counting aliases)");
  --*budget;
  if (n.IsSequence()) {
    size_t i = 0;
    for (const YAML::Node& child : n)
      reject_duplicate_keys(child, name, path + "[" + std::to_string(i++) + "]", budget);
  } else if (n.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
      const std::string field = path.empty() ? key : path + "." + key;
      if (it->first.IsScalar()) {
        const auto [first, inserted] = seen.emplace(key, it->first.Mark());
        if (!inserted)
          fail_at(
              it->first, name, field,
              "duplicate key (first given at line " + std::to_string(first->second.line + 1) + ")");
      }
      reject_duplicate_keys(it->second, name, field, budget);
    }
  }
}

// Counts the documents of a stream without building nodes. yaml-cpp 0.7's LoadAll loops forever
// on some malformed inputs (hfvc_problem_fuzz found one: its parser keeps reporting documents
// without consuming input), so the parser is asked for at most two documents here.
class DocumentCounter : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

YamlDocument parse(std::istream& in, const std::string& name) {
  try {
    std::stringstream text;
    text << in.rdbuf();
    const std::string content = text.str();
    std::istringstream counted(content);
    YAML::Parser parser(counted);
    DocumentCounter counter;
    if (!parser.HandleNextDocument(counter)) throw InputError(name, 0, 0, "", "file is empty");
    if (parser.HandleNextDocument(counter) && counter.starts.size() > 1)
      throw InputError(name, counter.starts[1].line + 1, counter.starts[1].column + 1, "",
                       "a second YAML document (after `---`); a file holds exactly one");
    YamlDocument doc{name, YAML::Load(content)};
    if (!doc.root.IsDefined() || doc.root.IsNull())
      throw InputError(name, 0, 0, "", "file is empty");
    size_t budget = 1000000;
    reject_duplicate_keys(doc.root, name, "", &budget);
    return doc;
  } catch (const YAML::ParserException& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg);
  }
}

}  // namespace

YamlDocument load_yaml_file(const std::string& path) {
  std::istringstream in(read_input_file(path));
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
    fail_at(
        n, file_, field(key),
        "must have " + std::to_string(expected_size) + " numbers, got " + std::to_string(n.size()));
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
