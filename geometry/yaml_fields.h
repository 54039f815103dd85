#pragma once
// Strict reading of YAML mappings into plain values. Every accessor records the key as used;
// finish() rejects keys nobody asked for. Errors carry file, line, column and the dotted field
// path, so a user sees `task.yaml:12:5: object.scale: must be in [0.1, 10]`.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "geometry/input_error.h"

namespace shelfplan {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: value must be > min rather than >= min
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false}; }
};

// A parsed YAML file: its root node and the file name used in messages.
struct YamlDocument {
  std::string file;
  YAML::Node root;
};

// Reads and parses a YAML file; syntax errors and missing files become InputError.
YamlDocument load_yaml_file(const std::string& path);
YamlDocument load_yaml_string(const std::string& text, const std::string& name);

class YamlMap {
 public:
  // `node` must be a mapping; `path` is the dotted name of this mapping ("" for the root).
  YamlMap(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, Range range = {}) const;
  double number_or(const std::string& key, double fallback, Range range = {}) const;
  int integer_or(const std::string& key, int fallback, int min, int max) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  // One of `choices` (any string when `choices` is empty); the message lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const;
  std::vector<double> numbers(const std::string& key, size_t expected_size = 0,
                              Range range = {}) const;
  Eigen::Vector3d vec3(const std::string& key, Range range = {}) const;
  YamlMap map(const std::string& key) const;
  std::vector<YAML::Node> sequence(const std::string& key) const;
  YAML::Node node(const std::string& key) const;  // raw access, marks the key used

  // Throws for every key not read through an accessor.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;
  std::string field(const std::string& key) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }

 private:
  YAML::Node require(const std::string& key) const;
  double to_number(const YAML::Node& n, const std::string& key, Range range) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
};

// Error at an arbitrary node (for sequence elements): file:line:col: field: message.
[[noreturn]] void fail_at(const YAML::Node& node, const std::string& file, const std::string& field,
                          const std::string& message);

}  // namespace shelfplan
