#include "geometry/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace shelfplan {

namespace {

mode_t default_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path p(path_);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  tmp_ = dir + "/." + p.filename().string() + ".XXXXXX";
  const int fd = ::mkstemp(tmp_.data());
  if (fd < 0) {
    error_ = "cannot create a file in '" + dir + "': " + std::strerror(errno);
    tmp_.clear();
    return;
  }
  ::fchmod(fd, default_file_mode());  // mkstemp makes 0600; the target gets the usual mode
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    error_ = std::string("cannot open a temporary file: ") + std::strerror(errno);
    ::close(fd);
    ::unlink(tmp_.c_str());
    tmp_.clear();
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

bool AtomicFile::commit() {
  if (!file_) return false;
  const bool written = std::fflush(file_) == 0 && !std::ferror(file_);
  const int saved = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed) {
    error_ = "cannot write " + path_ + ": " + std::strerror(written ? errno : saved);
    return false;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    error_ = "cannot write " + path_ + ": " + std::strerror(errno);
    return false;
  }
  committed_ = true;
  return true;
}

}  // namespace shelfplan
