#!/usr/bin/env bash
# Side-by-side DFG 2D-1 timing: ours (`fluid bench dfg-2d1 --level L --json`) and the FreeFEM peer
# (../shared/peers/freefem/run-dfg2d1.sh at the same DOFs), alternating on the same machine in one run.
# Usage: bench/fluid/compare_freefem.sh BUILD_DIR [LEVEL ...]   (default levels 1 2 3 ≈ 22k, 65k, 250k DOFs)
# Prints one "OURS_JSON" and one "PEER_JSON" line per level, plus peak RSS (KiB) of each process.
set -eu
build=${1:?usage: compare_freefem.sh BUILD_DIR [LEVEL ...]}
shift
levels=${*:-1 2 3}
here=$(cd "$(dirname "$0")" && pwd)
peer=${COSIM_FREEFEM_PEER:-$here/../../../shared/peers/freefem/run-dfg2d1.sh}
[ -x "$peer" ] || { echo "peer script not found: $peer (set COSIM_FREEFEM_PEER)" >&2; exit 2; }
for level in $levels; do
  log=$(mktemp)
  /usr/bin/time -v "$build/bin/fluid" bench dfg-2d1 --level "$level" --json >"$log.out" 2>"$log"
  echo "OURS_JSON $(cat "$log.out") peak_rss_kib=$(awk '/Maximum resident/ {print $6}' "$log")"
  dofs=$(python3 -c "import json,sys; print(json.load(open('$log.out'))['dofs'])")
  /usr/bin/time -v "$peer" "$dofs" >"$log.out" 2>"$log"
  echo "$(grep PEER_JSON "$log.out") peak_rss_kib=$(awk '/Maximum resident/ {print $6}' "$log")"
  rm -f "$log" "$log.out"
done
