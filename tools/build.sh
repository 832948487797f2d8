#!/usr/bin/env bash
# Configure (Release) and build everything into build/, with ccache when present. Extra arguments go to CMake's
# configure step, e.g. tools/build.sh -DCOSIM_SANITIZE=ON.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export CCACHE_BASEDIR="$repo"
cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$repo/build" -j "$(nproc)"
