#!/usr/bin/env bash
# Installs the Debian 12 packages shelfplan builds against. Idempotent: installs only what is
# missing. Runs apt-get directly as root, through sudo otherwise.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  coinor-libipopt-dev coinor-libclp-dev libceres-dev libeigen3-dev
  libcgal-dev libgmp-dev libmpfr-dev libembree-dev libfcl-dev
  libbullet-dev libbullet-extras-dev liburdfdom-dev
  libnlopt-cxx-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  libhdf5-dev gnuplot-nox libtorch-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
