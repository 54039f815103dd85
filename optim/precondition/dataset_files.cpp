#include <algorithm>
#include <filesystem>
#include <regex>

#include "optim/precondition/dataset.h"

namespace shelfplan {

std::vector<std::string> dataset_shard_files(const std::string& directory) {
  static const std::regex kName(R"(shard-\d{5}-of-\d{5}\.h5)");
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(directory, ec))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), kName))
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace shelfplan
