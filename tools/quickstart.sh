#!/usr/bin/env bash
# The README's first command: install what is missing, build (Release), run the default scenario.
#   ./tools/quickstart.sh            # output: out/default.h5 (replaced on every run)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"

"$repo/tools/install-deps.sh"
"$repo/tools/build.sh"

mkdir -p out
exec "$repo/build/bin/dem" run scenarios/default.yaml --out out/default.h5 --force
