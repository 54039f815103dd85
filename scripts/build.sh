#!/usr/bin/env bash
# Configures and builds shelfplan into build/ (Release). Extra arguments go to cmake configure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "$@" >&2
cmake --build "$root/build" -j"${JOBS:-2}" >&2
