// Fuzzes the QPS reader: any byte string must either give a checked QuadraticProgram or raise
// InputError (never crash, hang, or throw anything else). Seed corpus: tests/fuzz/corpus/qps/
// (copies of the reader's test fixtures).
//   build-fuzz/fuzz/qps_reader_fuzz tests/fuzz/corpus/qps -max_total_time=60
#include <cstddef>
#include <cstdint>
#include <string>

#include "geometry/input_error.h"
#include "optim/qps_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const shelfplan::QuadraticProgram qp = shelfplan::read_qps_string(text, "fuzz.qps");
    // The reader promises a checked problem.
    if (!shelfplan::QuadraticProgram::check(qp.data()).empty()) __builtin_trap();
  } catch (const shelfplan::InputError&) {
  }
  return 0;
}
