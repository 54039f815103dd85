#!/usr/bin/env bash
# Interrupting `shelfplan bench-solvers` (SIGINT, SIGTERM) must not leave its solver child
# running: the child is killed with the parent (geometry/child_process.h).
#   cli_interrupt.sh SHELFPLAN SOURCE_DIR
set -u
set -m  # job control: background jobs get SIGINT (without it bash starts them with SIGINT ignored)
exe=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# A dense QP the exact rational solver needs minutes for: n variables, n/2 dense rows.
n=200
awk -v n=$n 'BEGIN {
  srand(7); print "name: slow_dense"; printf "P:\n";
  for (i = 0; i < n; ++i) { printf "  - ["; for (j = 0; j < n; ++j) printf "%s%s", (j ? ", " : ""), (i == j ? 2 + i % 3 : 0); print "]" }
  printf "q: ["; for (i = 0; i < n; ++i) printf "%s%.6f", (i ? ", " : ""), rand() - 0.5; print "]"
  printf "A:\n";
  for (k = 0; k < n / 2; ++k) { printf "  - ["; for (j = 0; j < n; ++j) printf "%s%.6f", (j ? ", " : ""), rand() - 0.5; print "]" }
  printf "l: ["; for (k = 0; k < n / 2; ++k) printf "%s-1", (k ? ", " : ""); print "]"
  printf "u: ["; for (k = 0; k < n / 2; ++k) printf "%s1", (k ? ", " : ""); print "]"
}' > "$dir/slow_dense.yaml"

alive() {  # running or sleeping (a zombie is dead)
  local s
  s=$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null) || return 1
  [[ -n $s && $s != Z && $s != X ]]
}

fail=0
for sig in INT TERM; do
  "$exe" bench-solvers "$dir/slow_dense.yaml" --solvers cgal-exact --time-limit 300 --quiet \
    > /dev/null 2>&1 &
  parent=$!
  child=""
  for _ in $(seq 100); do  # up to 10 s for the child to appear
    child=$(cat /proc/$parent/task/*/children 2>/dev/null | tr ' ' '\n' | grep . | head -1)
    [[ -n $child ]] && break
    sleep 0.1
  done
  if [[ -z $child ]]; then
    echo "SIG$sig: bench-solvers started no child process"; kill -9 $parent; fail=1; continue
  fi
  sleep 0.5
  kill -$sig $parent
  wait $parent
  rc=$?
  for _ in $(seq 50); do alive "$child" || break; sleep 0.1; done
  if alive "$child"; then
    echo "SIG$sig: solver child $child still running after the parent died (exit $rc)"
    kill -9 "$child"; fail=1
  else
    echo "SIG$sig: parent exit $rc, child $child gone"
  fi
done
exit $fail
