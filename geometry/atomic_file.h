#pragma once
// A file written under a temporary name next to its target and renamed onto it on commit(), so
// a reader never sees a half-written file and a failed write leaves nothing (the temporary is
// removed). The temporary is created exclusively (mkstemp), so it never follows a planted link;
// the rename replaces a link at the target, it does not write through it.
#include <cstdio>
#include <string>

namespace shelfplan {

class AtomicFile {
 public:
  // Opens the temporary; ok() is false (and error() says why) when it cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  bool ok() const { return file_ != nullptr; }
  FILE* get() const { return file_; }
  const std::string& error() const { return error_; }
  // Flushes, closes and renames onto the target. False (error() set, temporary removed) when
  // any step fails.
  bool commit();

 private:
  std::string path_, tmp_, error_;
  FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace shelfplan
