#include "optim/qp_file.h"

#include <filesystem>

#include "geometry/input_error.h"
#include "optim/qps_reader.h"

namespace shelfplan {
namespace {
std::string extension(const std::string& path) {
  return std::filesystem::path(path).extension().string();
}
}  // namespace

bool is_qp_file(const std::string& path) {
  const std::string e = extension(path);
  return e == ".qps" || e == ".QPS" || e == ".yaml" || e == ".yml";
}

QpFile read_qp_file(const std::string& path) {
  const std::string e = extension(path);
  if (e == ".qps" || e == ".QPS") return {read_qps_file(path), std::nullopt};
  if (e == ".yaml" || e == ".yml") return read_qp_yaml_file(path);
  throw InputError(path, 0, 0, "", "unknown QP file kind (expected .qps, .QPS, .yaml or .yml)");
}

}  // namespace shelfplan
