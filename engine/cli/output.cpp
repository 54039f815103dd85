#include "engine/cli/output.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "geometry/input_error.h"

namespace shelfplan::cli {

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path, 0, 0, "", "cannot write file (does the directory exist?)");
    out << text;
    if (!out.good()) {
      std::filesystem::remove(tmp);
      throw InputError(path, 0, 0, "", "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw InputError(path, 0, 0, "", "cannot write file: " + ec.message());
  }
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
  write_text_file(path, j.dump(2) + "\n");
}

void Progress::line(const std::string& text) const {
  if (!quiet_) std::cerr << text << std::endl;
}

void Progress::step(size_t k, size_t n, const std::string& text) const {
  if (quiet_) return;
  const bool tty = ::isatty(2);
  std::cerr << (tty ? "\r\033[K" : "") << "[" << k << "/" << n << "] " << text
            << (tty ? "" : "\n") << std::flush;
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
