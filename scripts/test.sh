#!/usr/bin/env bash
# The README's second command: install, build, run the whole suite with ctest.
# SHELFPLAN_SANITIZE_TESTS=1 also builds the unit tests with ASan + UBSan (build-asan/) and runs
# the geometry, optim, sim and engine suites there. It is off by default: its build took ~43
# minutes on the 2-core machine (README), beyond CI's ~20-minute budget.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j"${JOBS:-2}" --timeout 600
if [[ "${SHELFPLAN_SANITIZE_TESTS:-0}" != 0 ]]; then
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSHELFPLAN_SANITIZE=ON -DSHELFPLAN_BUILD_BENCH=OFF >&2
  cmake --build "$root/build-asan" -j"${JOBS:-2}" --target geometry_tests optim_tests sim_tests engine_tests >&2
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$root/build-asan" --output-on-failure -j"${JOBS:-2}" --timeout 900 \
    -L 'geometry|optim|sim|engine'
fi
