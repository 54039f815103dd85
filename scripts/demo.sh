#!/usr/bin/env bash
# The README's first command: install, build, and solve the default problem.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
exe="$root/build/bin/shelfplan"
if [[ ! -x "$exe" ]]; then
  echo "demo: $exe was not built" >&2
  exit 2
fi
exec "$exe" solve "$root/problems/tasks/demo.yaml" "$@"
