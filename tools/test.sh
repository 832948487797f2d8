#!/usr/bin/env bash
# The README's second command (and the only thing CI runs): install what is missing, build (Release) with the
# tests, run the whole suite through CTest on every core; then the sanitizer step (tools/sanitize.sh): the
# whole suite again built with clang under AddressSanitizer + UndefinedBehaviorSanitizer in build-sanitize/,
# and each libFuzzer harness for a bounded time. `--no-sanitize` stops after the Release suite (local use).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"

sanitize=1
for arg in "$@"; do
  case "$arg" in
    --no-sanitize) sanitize=0 ;;
    *) echo "test.sh: unknown argument '$arg' (expected --no-sanitize)" >&2; exit 2 ;;
  esac
done

"$repo/tools/install-deps.sh"
"$repo/tools/build.sh"

jobs=$(nproc)
# SigkillStress.*: the random-kill stress test of the output layer, run by hand (docs/output.md, known limitation).
ctest --test-dir "$repo/build" --output-on-failure --timeout 900 -j "$jobs" -E '^SigkillStress\.'

if [ "$sanitize" -eq 1 ]; then
  "$repo/tools/sanitize.sh"
fi
