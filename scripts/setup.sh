#!/usr/bin/env bash
# Installs every Debian 12 package Nami needs, then configures and builds a
# Release build in ./build. Idempotent: re-running only rebuilds what changed.
#   scripts/setup.sh            install + configure + build
#   NAMI_SKIP_APT=1 scripts/setup.sh   skip the package step
#   NAMI_BUILD_TYPE=Debug NAMI_CMAKE_ARGS="-DFOO=ON" scripts/setup.sh
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

packages=(
  build-essential cmake git pkg-config ca-certificates
  openmpi-bin libopenmpi-dev
  trilinos-all-dev libptscotch-dev libscotch-dev
  libmetis-dev
  libhdf5-openmpi-dev
  libboost-dev libboost-program-options-dev libboost-filesystem-dev
  python3 python3-numpy python3-matplotlib python3-h5py
  libgdal-dev nlohmann-json3-dev zlib1g-dev
  clang-format
)

if [ "${NAMI_SKIP_APT:-0}" != 1 ]; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    sudo_cmd=""
    [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $sudo_cmd apt-get update -q
    $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
fi

build_type=${NAMI_BUILD_TYPE:-Release}
cmake_args=(${NAMI_CMAKE_ARGS:-})
# CI builds Nami's own code with warnings as errors.
[ "${CI:-}" = true ] && cmake_args+=(-DNAMI_WARNINGS_AS_ERRORS=ON)
jobs=${NAMI_JOBS:-$(nproc)}
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" "${cmake_args[@]}"
cmake --build build -j "$jobs"
