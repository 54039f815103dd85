// Fuzzes the task-problem loader: any byte string must either load or raise InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/task_problem.h"
#include "geometry/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    shelfplan::parse_task_problem(text, "fuzz.yaml", {{"ipopt", "auto"}});
  } catch (const shelfplan::InputError&) {
  }
  return 0;
}
