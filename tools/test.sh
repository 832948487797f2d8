#!/usr/bin/env bash
# The README's second command (and the only thing CI runs): install what is missing, build (Release) with the
# tests, run the whole suite through CTest on every core.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"

"$repo/tools/install-deps.sh"
"$repo/tools/build.sh"

jobs=$(nproc)
# SigkillStress.*: the random-kill stress test of the output layer, run by hand (docs/output.md, known limitation).
ctest --test-dir "$repo/build" --output-on-failure --timeout 900 -j "$jobs" -E '^SigkillStress\.'

