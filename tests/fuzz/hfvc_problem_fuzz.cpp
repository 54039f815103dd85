// Fuzzes the HFVC problem reader (optim/hfvc/hfvc_problem.h): any byte string must either give a
// problem file or raise InputError (never crash, hang, or throw anything else). Only the reader
// is linked, with a fixed list of solver names instead of the registry. Seed corpus:
// tests/fuzz/corpus/hfvc/ (copies of problems/hfvc/*.yaml).
//   build-fuzz/fuzz/hfvc_problem_fuzz tests/fuzz/corpus/hfvc -max_total_time=60
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "geometry/input_error.h"
#include "optim/hfvc/hfvc_problem.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const shelfplan::HfvcProblemFile f =
        shelfplan::parse_hfvc_problem(text, "fuzz.yaml", {"ipopt", "shelfplan-gi"});
    // The reader promises finite, positive physical quantities.
    const shelfplan::HfvcProblem& p = f.problem;
    if (!(p.mass > 0) || !std::isfinite(p.mass) || !(p.primitive.size.minCoeff() > 0) ||
        !p.current.matrix().allFinite() || !p.subgoal.matrix().allFinite())
      __builtin_trap();
  } catch (const shelfplan::InputError&) {
  }
  return 0;
}
