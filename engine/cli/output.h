#pragma once
// Output helpers shared by subcommands: atomic JSON files, progress lines, JSON for poses.
#include <nlohmann/json.hpp>

#include <string>

#include "geometry/pose.h"

namespace shelfplan::cli {

// Writes `j` to `path` through a temporary file and a rename, so a failed run never leaves a
// half-written file. Throws InputError when the directory is not writable.
void write_json_file(const std::string& path, const nlohmann::json& j);
// Same for any text (CSV, Markdown).
void write_text_file(const std::string& path, const std::string& text);

// Progress on stderr; silent when quiet.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet) {}
  void line(const std::string& text) const;
  // "[k/n] text", rewritten in place on a terminal.
  void step(size_t k, size_t n, const std::string& text) const;
  void done() const;

 private:
  bool quiet_;
};

nlohmann::json pose_to_json(const Pose& pose);  // {position: [x,y,z], quaternion: [w,x,y,z]}
std::string format_pose(const Pose& pose);      // "p=(x, y, z) m  rpy=(r, p, y) deg"

}  // namespace shelfplan::cli
