#!/usr/bin/env bash
# The README's first command: install, build, and solve the default problem.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
"$root/build/engine/shelfplan" solve "$root/problems/tasks/demo.yaml" "$@"
