#!/usr/bin/env bash
# The README's second command: install, build, run the whole suite with ctest; then the
# sanitizer build of the unit tests when SHELFPLAN_SANITIZE_TESTS is not 0.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j"${JOBS:-2}" --timeout 600
if [[ "${SHELFPLAN_SANITIZE_TESTS:-1}" != 0 ]]; then
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSHELFPLAN_SANITIZE=ON -DSHELFPLAN_BUILD_BENCH=OFF >&2
  cmake --build "$root/build-asan" -j"${JOBS:-2}" >&2
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$root/build-asan" --output-on-failure -j"${JOBS:-2}" --timeout 900 -LE slow
fi
