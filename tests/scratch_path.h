// A file name in the test temporary directory that belongs to this test process alone.
//
// ctest -j runs every discovered test in its own process at the same time, so two tests that
// write the same fixed name (say TempDir()/bad.spm) overwrite each other's file between the
// write and the read: CI once saw a flipped-byte model file load as "bad magic" because a
// truncation test had just replaced it.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

namespace shelfplan {

inline std::string scratch_path(const std::string& name) {
  return ::testing::TempDir() + "/shelfplan_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace shelfplan
