#!/usr/bin/env bash
# Opt-in fuzzing of the file readers (libFuzzer + ASan + UBSan, clang): builds build-fuzz/ and
# runs every target for SHELFPLAN_FUZZ_SECONDS (default 60) from its seed corpus in
# tests/fuzz/corpus/. New inputs libFuzzer finds go to build-fuzz/corpus/<target>/ (the seed
# corpus in the repository is not modified). A crash, leak, sanitizer report or timeout stops
# with a non-zero exit and leaves the reproducer (crash-*, timeout-*) in build-fuzz/artifacts/.
#   bash scripts/fuzz.sh                    # all targets, 60 s each
#   SHELFPLAN_FUZZ_SECONDS=600 bash scripts/fuzz.sh hfvc_problem_fuzz
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${SHELFPLAN_FUZZ_SECONDS:-60}
jobs=${SHELFPLAN_FUZZ_BUILD_JOBS:-2}
declare -A corpus=([task_loader_fuzz]=task [qps_reader_fuzz]=qps [hfvc_problem_fuzz]=hfvc
                   [qp_yaml_fuzz]=qp_yaml)
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(task_loader_fuzz qps_reader_fuzz hfvc_problem_fuzz qp_yaml_fuzz)

CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSHELFPLAN_FUZZ=ON > /dev/null
cmake --build build-fuzz -j"$jobs" --target "${targets[@]}"
mkdir -p build-fuzz/artifacts
status=0
for t in "${targets[@]}"; do
  seeds=tests/fuzz/corpus/${corpus[$t]}
  work=build-fuzz/corpus/$t
  mkdir -p "$work"
  echo "== $t: ${seconds} s from $seeds"
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: a memory blow-up is a bug.
  if ! build-fuzz/fuzz/"$t" "$work" "$seeds" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -artifact_prefix=build-fuzz/artifacts/"$t"- -print_final_stats=1 \
      2> build-fuzz/"$t".log; then
    echo "$t FAILED (log: build-fuzz/$t.log, reproducers in build-fuzz/artifacts/)"
    tail -30 build-fuzz/"$t".log
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+ +DONE" \
    build-fuzz/"$t".log || true
done
exit $status
