#include "engine/cli/output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>

#include "geometry/input_error.h"
#include "geometry/input_file.h"

namespace shelfplan::cli {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& option, const std::string& why) {
  throw InputError(path, 0, 0, option, why);
}

std::string parent_dir(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// Creates and removes a file in `dir`: the only honest test of "can a new file go here"
// (permissions, ACLs, read-only mounts, root, quotas on inodes all show up).
void probe_directory(const std::string& dir, const std::string& shown, const std::string& option) {
  std::string name = dir + "/.shelfplan-probe-XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    fail(shown, option, "cannot create files in directory '" + dir + "': " + std::strerror(errno));
  ::close(fd);
  ::unlink(name.c_str());
}

mode_t default_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

void check_output_file(const std::string& path, const std::string& option) {
  if (path.empty()) fail(path, option, "empty output path");
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    fail(path, option,
         "exists and is " + describe_file_type(path, false) +
             "; refusing to replace it (name a regular file or a new path)");
  const std::string dir = parent_dir(path);
  struct stat dst {};
  if (::stat(dir.c_str(), &dst) != 0) fail(path, option, "directory '" + dir + "' does not exist");
  if (!S_ISDIR(dst.st_mode)) fail(path, option, "'" + dir + "' is not a directory");
  probe_directory(dir, path, option);
}

void check_output_directory(const std::string& path, const std::string& option) {
  if (path.empty()) fail(path, option, "empty output directory");
  // The directory itself when it exists, else its nearest existing ancestor, must take files.
  fs::path p(path);
  while (true) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode))
        fail(path, option,
             "'" + p.string() + "' exists and is " + describe_file_type(p.string(), true) +
                 ", not a directory");
      probe_directory(p.string(), path, option);
      return;
    }
    // ENOTDIR: a component above is a file; walking up names it.
    if ((errno != ENOENT && errno != ENOTDIR) || p == ".")
      fail(path, option, "'" + p.string() + "': " + std::strerror(errno));
    if (!p.has_parent_path() || p.parent_path() == p) {
      p = ".";
    } else {
      p = p.parent_path();
    }
  }
}

void ensure_output_directory(const std::string& path, const std::string& option) {
  check_output_directory(path, option);
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) fail(path, option, "cannot create directory: " + ec.message());
}

void OutputPlan::add_file(std::string option, const std::string* path) {
  entries_.push_back({std::move(option), path, Kind::kFile});
}

void OutputPlan::add_directory(std::string option, const std::string* path) {
  entries_.push_back({std::move(option), path, Kind::kDirectory});
}

void OutputPlan::validate() const {
  std::map<fs::path, std::string> seen;  // normalised path -> option
  for (const Entry& e : entries_) {
    if (e.path->empty()) continue;
    if (e.kind == Kind::kFile)
      check_output_file(*e.path, e.option);
    else
      check_output_directory(*e.path, e.option);
    std::error_code ec;
    const fs::path key = fs::weakly_canonical(fs::absolute(*e.path), ec);
    const auto [it, inserted] = seen.emplace(ec ? fs::path(*e.path) : key, e.option);
    if (!inserted)
      fail(*e.path, e.option, "the same path as " + it->second + "; give each output its own");
  }
}

OutputPlan& output_plan(const CLI::App& app) {
  static std::map<const CLI::App*, OutputPlan> plans;
  return plans[&app];
}

CLI::Option* add_output_file(CLI::App& app, const std::string& name, std::string& path,
                             const std::string& description) {
  output_plan(app).add_file(name, &path);
  return app.add_option(name, path, description)->type_name("FILE");
}

CLI::Option* add_output_directory(CLI::App& app, const std::string& name, std::string& path,
                                  const std::string& description) {
  output_plan(app).add_directory(name, &path);
  return app.add_option(name, path, description)->type_name("DIR");
}

void write_text_file(const std::string& path, const std::string& text, const std::string& option) {
  check_output_file(path, option);
  // The temporary file sits next to the target (rename is atomic only within one file system)
  // and is created exclusively, so it never follows a planted link.
  std::string tmp = parent_dir(path) + "/." + fs::path(path).filename().string() + ".XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) fail(path, option, std::string("cannot create a file here: ") + std::strerror(errno));
  ::fchmod(fd, default_file_mode());
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(path, option, "write failed: " + why);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, option, "write failed: " + why);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, option, "cannot write file: " + why);
  }
}

void write_json_file(const std::string& path, const nlohmann::json& j, const std::string& option) {
  write_text_file(path, j.dump(2) + "\n", option);
}

void Progress::line(const std::string& text) const {
  if (!quiet_) std::cerr << text << std::endl;
}

void Progress::step(size_t k, size_t n, const std::string& text) const {
  if (quiet_) return;
  const bool tty = ::isatty(2);
  std::cerr << (tty ? "\r\033[K" : "") << "[" << k << "/" << n << "] " << text << (tty ? "" : "\n")
            << std::flush;
}

void Progress::done() const {
  if (!quiet_ && ::isatty(2)) std::cerr << std::endl;
}

nlohmann::json pose_to_json(const Pose& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d p = pose.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

std::string format_pose(const Pose& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Vector3d e = pose.linear().eulerAngles(2, 1, 0) * 180.0 / M_PI;  // yaw, pitch, roll
  char buf[160];
  std::snprintf(buf, sizeof buf, "p=(%.4f, %.4f, %.4f) m  ypr=(%.1f, %.1f, %.1f) deg", p.x(), p.y(),
                p.z(), e[0], e[1], e[2]);
  return buf;
}

}  // namespace shelfplan::cli
