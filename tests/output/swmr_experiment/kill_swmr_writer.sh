#!/usr/bin/env bash
# The SWMR experiment of docs/output.md ("Why not SWMR"), run by hand (not part of the suite):
#   tests/output/swmr_experiment/kill_swmr_writer.sh SWMR KILLS      (SWMR = 1: H5Fstart_swmr_write + H5Dflush;
#                                                                    0: the same file, H5Fflush after each row)
# Builds swmr_writer.c, starts it KILLS times, SIGKILLs it at a random moment after its third row, then checks
# the file with plain h5dump, again after `h5clear -s --increment` (SWMR only), and whether every row the writer
# had reported flushed reads back with h5py (/usr/bin/python3) with its values.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
swmr=$1; kills=$2
work=$(mktemp -d)
gcc -O2 "$here/swmr_writer.c" -I/usr/include/hdf5/serial -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -o "$work/writer"
plain_ok=0; dump_ok=0; rows_ok=0
for k in $(seq 1 "$kills"); do
  f=$work/k.h5; rm -f "$f"
  "$work/writer" "$f" "$swmr" > "$work/out.txt" 2> /dev/null & pid=$!
  until [ "$(wc -l < "$work/out.txt")" -ge 3 ]; do sleep 0.01; done
  sleep 0.$(( (RANDOM % 40) + 5 ))
  kill -9 "$pid"; wait "$pid" 2> /dev/null || true
  last=$(tail -n 2 "$work/out.txt" | head -1)  # the last row printed whole (the very last line may be cut)
  if h5dump "$f" > /dev/null 2>&1; then plain_ok=$((plain_ok + 1)); fi
  if [ "$swmr" = 1 ]; then h5clear -s "$f" > /dev/null 2>&1 && h5clear --increment "$f" > /dev/null 2>&1 || true; fi
  if h5dump "$f" > /dev/null 2>&1; then dump_ok=$((dump_ok + 1)); fi
  rows=$(/usr/bin/python3 -c "
import h5py
f = h5py.File('$f', 'r'); n = $last + 1
try:
    t = f['/frames/time'][:n]; p = f['/frames/position'][:n]
    ok = all(t[i] == i for i in range(n)) and all(p[i, 0, 1] == -i for i in range(n))
    print('ok' if ok else 'wrong')
except Exception as e:
    print('unreadable:', e)" 2>&1 | tail -1)
  echo "kill $k: last reported row $last: $rows"
  [ "$rows" = ok ] && rows_ok=$((rows_ok + 1))
done
echo "swmr=$swmr kills=$kills h5dump_ok=$plain_ok h5dump_ok_after_h5clear=$dump_ok reported_rows_readable=$rows_ok"
rm -rf "$work"
