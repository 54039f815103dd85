#pragma once
// A file's bytes, for the tests that cut, join and alter model files.
#include <fstream>
#include <iterator>
#include <string>

namespace shelfplan::precondition::testing {

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace shelfplan::precondition::testing
