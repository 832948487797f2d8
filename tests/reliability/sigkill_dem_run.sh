#!/usr/bin/env bash
# Random SIGKILLs of a real `dem run` (docs/reliability.md, "Run-file crash safety"), by hand, outside CI:
#   tests/reliability/sigkill_dem_run.sh BUILD_DIR [KILLS=20] [SEED=1]
# Each trial starts `dem run scenarios/default.yaml` writing a frame every 1e-4 s of simulated time (a flush
# every ~1.4 steps: the run spends a large share of its time inside H5Fflush, where a kill can land), kills it
# with SIGKILL after a random 0.3-2.3 s, then checks the file with the whole-file `h5dump` (every dataset, every
# attribute) and with `h5dump` of the committed counts. Prints one line per trial and the totals; the files
# that h5dump refused are kept in the scratch folder with h5dump's message.
set -u
build=${1:?usage: sigkill_dem_run.sh BUILD_DIR [KILLS] [SEED]}
kills=${2:-20}
RANDOM=${3:-1}
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dem="$build/bin/dem"
scratch=$(mktemp -d /tmp/cosim_sigkill_XXXXXX)
ok=0; bad=0; none=0
for ((trial = 0; trial < kills; ++trial)); do
  file="$scratch/run$trial.h5"
  "$dem" run "$source_dir/scenarios/default.yaml" --set time.end=60 --set output.interval=1.0e-4 \
    --set output.xdmf=false --out "$file" --log-level error > /dev/null 2>&1 &
  pid=$!
  delay_ms=$((300 + RANDOM % 2000))
  sleep "$(printf '0.%03d' $((delay_ms % 1000)))"; sleep $((delay_ms / 1000))
  kill -KILL "$pid"; wait "$pid" 2> /dev/null
  if [ ! -e "$file" ]; then
    none=$((none + 1)); echo "trial $trial: killed after ${delay_ms} ms, before the output file existed"; continue
  fi
  if h5dump "$file" > "$file.dump" 2>&1; then
    ok=$((ok + 1)); verdict=read
    frames=$(h5dump -a /frames/count "$file" 2> /dev/null | grep -o '(0): [0-9]*' | grep -o '[0-9]*$')
    rm -f "$file" "$file.dump"
  else
    bad=$((bad + 1)); verdict="REFUSED: $(grep -m1 -i 'error\|unable' "$file.dump"); $(/usr/bin/stat -c %s "$file") bytes"
    frames=?
  fi
  echo "trial $trial: killed after ${delay_ms} ms, /frames@count = ${frames}, h5dump: $verdict"
done
echo "h5dump read $ok of $((kills - none)) files ($bad refused; $none runs killed before their file existed); scratch: $scratch"
