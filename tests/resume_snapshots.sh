#!/usr/bin/env bash
# Ctrl-C in the middle of shearing, then `grainlab resume` on another thread count: the history,
# the summary and every snapshot file equal those of an uninterrupted run, byte for byte.
#   resume_snapshots.sh GRAINLAB WORK_DIR
set -euo pipefail
grainlab=$1 work=$2 source=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work" && cd "$work" && rm -rf whole parted
scenario=("$source/examples/quick/triaxial.toml" --overwrite --no-report
          --set 'test.final_strain="4 %"' --set 'output.snapshot_every="0.5 %"')
"$grainlab" run "${scenario[@]}" --out whole --threads 2 > whole.log

"$grainlab" run "${scenario[@]}" --out parted --threads 2 > parted.log &
pid=$! # grainlab itself, so that it receives the signal
# Interrupt once shearing is under way and a few snapshots exist.
for _ in $(seq 600); do
  [ -f parted/snapshots/particles_0002.vtu ] && break
  sleep 0.05
done
kill -INT "$pid"
wait "$pid" && { echo "the run finished before the interrupt: nothing tested"; exit 1; } || true
grep -q "continue with: grainlab resume" parted.log
"$grainlab" resume parted --threads 1 --no-report > resumed.log

diff <(cd whole && find . -type f ! -name log.txt | sort) \
     <(cd parted && find . -type f ! -name log.txt | sort)
for f in $(cd whole && find . -type f ! -name log.txt ! -name scenario.toml); do
  cmp "whole/$f" "parted/$f"
done
echo "resume_snapshots: $(ls whole/snapshots | wc -l) snapshot files identical after an interrupt"
