// Fuzzes the YAML QP reader (optim/qp_yaml.h): any byte string must either give a checked
// QuadraticProgram or raise InputError (never crash, hang, or throw anything else). Seed
// corpus: tests/fuzz/corpus/qp_yaml/ (copies of problems/qp/*.yaml and problems/qp/hfvc/).
//   build-fuzz/fuzz/qp_yaml_fuzz tests/fuzz/corpus/qp_yaml -max_total_time=60
#include <cstddef>
#include <cstdint>
#include <string>

#include "geometry/input_error.h"
#include "optim/qp_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const shelfplan::QpFile f = shelfplan::read_qp_yaml_string(text, "fuzz.yaml");
    if (!shelfplan::QuadraticProgram::check(f.qp.data()).empty()) __builtin_trap();
  } catch (const shelfplan::InputError&) {
  }
  return 0;
}
