#pragma once
// Output helpers shared by subcommands: checked output paths, atomic files, progress lines, JSON
// for poses.
//
// Output paths. Every option that names something the command writes is declared with
// add_output_file / add_output_directory instead of add_option. The frame (main.cpp) checks all
// of them right after parsing, before run(): a bad one is exit 2 and nothing at all is written.
//   void configure(CLI::App& app) override {
//     add_output_file(app, "--markdown", markdown_path_, "Write the tables as Markdown to FILE");
//     add_output_directory(app, "--png", png_dir_, "Directory for PNG frames");
//   }
//   int run(...) { ...; ensure_output_directory(png_dir_, "--png"); write_png(...); }
// The checks: an existing target must be a regular file (a symbolic link, device, FIFO or
// directory is refused; renaming over one would replace the link or the device node), its
// directory must exist and accept a new file (probed by creating and removing one, so a
// read-only directory or file system is reported as such, also for root), and no two outputs may
// name the same path. An output directory may be missing if its nearest existing ancestor is a
// writable directory; it is created by ensure_output_directory when the command writes into it.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "geometry/pose.h"

namespace shelfplan::cli {

class OutputPlan {
 public:
  enum class Kind { kFile, kDirectory };
  struct Entry {
    std::string option;       // "--json", for messages
    const std::string* path;  // the option's storage; "" = not requested
    Kind kind;
  };

  void add_file(std::string option, const std::string* path);
  void add_directory(std::string option, const std::string* path);
  // Throws InputError(path, 0, 0, option, why) for the first output that cannot be written.
  void validate() const;
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

// The plan of one (sub)command, created on first use.
OutputPlan& output_plan(const CLI::App& app);
CLI::Option* add_output_file(CLI::App& app, const std::string& name, std::string& path,
                             const std::string& description);
CLI::Option* add_output_directory(CLI::App& app, const std::string& name, std::string& path,
                                  const std::string& description);

// Throws InputError when `path` cannot be a new or replaced regular file (see above). Also what
// write_text_file checks just before writing.
void check_output_file(const std::string& path, const std::string& option);
void check_output_directory(const std::string& path, const std::string& option);
// Creates the directory (and missing parents); throws InputError on failure.
void ensure_output_directory(const std::string& path, const std::string& option);

// Writes `j` to `path` through a temporary file in the same directory and a rename, so a failed
// run never leaves a half-written file. Throws InputError (naming `option` when given) when the
// target is not a regular file or the directory does not take the file.
void write_json_file(const std::string& path, const nlohmann::json& j,
                     const std::string& option = "");
// Same for any text (CSV, Markdown, QP files).
void write_text_file(const std::string& path, const std::string& text,
                     const std::string& option = "");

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
