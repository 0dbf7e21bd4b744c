#!/usr/bin/env bash
# kill -9 (SIGKILL, as a power cut or the out-of-memory killer) at every atomic rename of a run,
# at the first write into each of its temporaries, at the rename of a prepared specimen and at a
# checkpoint's write and rename (tests/fault_shim.cpp injects them). After each:
#  - every finished file there is whole: byte for byte the uninterrupted run's, or for a .pvd
#    collection or history.csv (rewritten while the run goes on) an earlier whole version;
#  - a rerun, or `grainlab resume` where a checkpoint exists, gives the uninterrupted run's
#    history, summary and snapshots byte for byte and leaves no temporary behind;
#  - a checkpoint killed while written, or whose disk is full, leaves the one before it, from
#    which the run resumes (nothing lost beyond one checkpoint interval).
#   fault_injection.sh GRAINLAB FAULT_SHIM WORK_DIR
set -euo pipefail
grainlab=$(realpath "$1") shim=$(realpath "$2") work=$3
source=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export ASAN_OPTIONS=verify_asan_link_order=0 # a sanitized build: the shim loads first

# Runs grainlab with the fault GRAINLAB_FAULT=$1 (the events logged to faults.log); true if it
# was killed.
faulty() {
  local fault=$1
  shift
  rm -f faults.log
  set +e
  GRAINLAB_FAULT=$fault GRAINLAB_FAULT_LOG=$PWD/faults.log LD_PRELOAD=$shim "$grainlab" "$@" \
    > faulty.out 2>&1
  local rc=$?
  set -e
  [ $rc -eq 137 ]
}
temporaries() { find "$@" -name '*.tmp-*' -o -name '*.writing-*' -o -name '*.old-*'; }

# A specimen killed as its folder is renamed into place: absent, and the next prepare cleans up.
faulty rename:quick-sand prepare "$source/examples/quick/sand.toml" ||
  { echo "prepare was not killed at its folder's rename"; cat faulty.out; exit 1; }
[ ! -e specimens/quick-sand ] || { echo "a specimen killed before its rename exists"; exit 1; }
[ -n "$(temporaries specimens)" ] || { echo "no temporary of the killed prepare"; exit 1; }
"$grainlab" prepare "$source/examples/quick/sand.toml" > prepare.out
[ -z "$(temporaries specimens)" ] || { echo "stale: $(temporaries specimens)"; exit 1; }

run=("$source/examples/quick/triaxial.toml" --no-report --threads 1
     --set 'test.final_strain="0.5 %"' --set 'output.snapshot_every="0.5 %"')
GRAINLAB_FAULT_LOG=$PWD/reference.log LD_PRELOAD=$shim "$grainlab" run "${run[@]}" --out reference \
  > reference.out
renames=$(grep -c '^rename' reference.log)
files=$(cd reference && find . -type f ! -name log.txt | sort)

# The run folder `out` holds only whole files.
check_whole() {
  local out=$1 what=$2
  for f in $(cd "$out" && find . -type f ! -name log.txt ! -name '*.tmp-*' ! -path './checkpoint/*'); do
    if [[ $f == *.pvd ]]; then
      python3 -c "import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])" "$out/$f" ||
        { echo "$what: $f is not whole"; exit 1; }
    elif ! cmp -s "$out/$f" "reference/$f"; then
      [ "$f" = ./scenario.toml ] && continue # it names its run folder
      # history.csv is rewritten every 10 s while the run goes on: a slow run (a sanitized
      # build) may leave such an earlier whole version, its rows the first of the final one.
      if [ "$f" = ./history.csv ] && [ "$(tail -c 1 "$out/$f" | od -An -c | tr -d ' ')" = '\n' ] &&
        head -c "$(stat -c %s "$out/$f")" "reference/$f" | cmp -s - "$out/$f"; then
        continue
      fi
      echo "$what: $f differs from the uninterrupted run's"; exit 1
    fi
  done
}
# ... and, completed (rerun or resume), equals the reference.
check_and_complete() {
  local out=$1 what=$2
  check_whole "$out" "$what"
  if [ -f "$out/checkpoint/state.bin" ]; then
    "$grainlab" resume "$out" --threads 1 --no-report > complete.out
  else
    "$grainlab" run "${run[@]}" --out "$out" --overwrite > complete.out
  fi
  [ -z "$(temporaries "$out")" ] || { echo "$what: stale: $(temporaries "$out")"; exit 1; }
  diff <(echo "$files") <(cd "$out" && find . -type f ! -name log.txt | sort) > /dev/null ||
    { echo "$what: the completed run has other files"; exit 1; }
  for f in $files; do
    [ "$f" = ./scenario.toml ] || cmp "$out/$f" "reference/$f"
  done
}

# At each kind of rename (the second snapshot's files are renamed as the first's were)...
kinds=0
for k in $(seq "$renames"); do
  file=$(grep "^rename $k " reference.log | cut -d' ' -f3-)
  kind=$(basename "$file" | tr -d 0-9)
  grep -qx "$kind" kinds.txt 2>/dev/null && continue
  echo "$kind" >> kinds.txt && kinds=$((kinds + 1))
  faulty "rename:$k" run "${run[@]}" --out killed --overwrite ||
    { echo "not killed at rename $k"; exit 1; }
  check_and_complete killed "killed at rename $k ($file)"
done
# ... and at the first write into each file's temporary (the next --overwrite replaces the
# folder, the last is completed).
for f in $files; do
  name=$(basename "$f")
  faulty "write:$name.tmp-" run "${run[@]}" --out killed --overwrite ||
    { echo "not killed while writing $name"; exit 1; }
  check_whole killed "killed while writing $name"
done
check_and_complete killed "killed while writing the last file"

# Checkpoints: interrupted cleanly once (checkpoint 1), resumed, then killed while the second
# checkpoint is written, killed as it is renamed, or stopped by a full disk: the first stays and
# the run resumes from it. The run is long enough to print a progress line (every 2 s) while it
# shears, the sign that it is interrupted mid-way.
long=("$source/examples/quick/triaxial.toml" --no-report --threads 1
      --set 'test.final_strain="8 %"' --set 'output.snapshot_every=0')
"$grainlab" run "${long[@]}" --out long-reference > long-reference.out
interrupt() { # runs grainlab "$@" in the background and sends SIGTERM once it shears
  local log=$1
  shift
  "$@" > "$log" 2>&1 &
  local pid=$!
  for _ in $(seq 400); do
    grep -q "shear:\|restored at step" "$log" 2>/dev/null && break
    sleep 0.05
  done
  sleep 0.3
  kill -TERM "$pid" 2>/dev/null || true
  wait "$pid" || true
}
for fault in write:state.bin.tmp- rename:state.bin full:state.bin.tmp-; do
  rm -rf long
  interrupt first.out "$grainlab" run "${long[@]}" --out long
  grep -q "continue with: grainlab resume" first.out || { echo "the run ended first"; exit 1; }
  cp long/checkpoint/state.bin first-checkpoint.bin
  interrupt second.out env GRAINLAB_FAULT=$fault LD_PRELOAD=$shim "$grainlab" resume long \
    --threads 1 --no-report
  grep -q "continue with" second.out && { echo "$fault: the checkpoint was written"; exit 1; }
  if [[ $fault == full:* ]]; then
    grep -q "state.bin: could not write: No space left on device" second.out ||
      { echo "a full disk was not reported:"; tail -3 second.out; exit 1; }
  fi
  cmp long/checkpoint/state.bin first-checkpoint.bin
  "$grainlab" resume long --threads 1 --no-report > third.out
  [ -z "$(temporaries long)" ] || { echo "$fault: stale: $(temporaries long)"; exit 1; }
  for f in history.csv summary.json; do cmp "long/$f" "long-reference/$f"; done
done
echo "fault_injection: killed at $kinds kinds of rename, $(echo "$files" | wc -l) writes, a specimen's" \
  "rename, 2 checkpoints and a full disk; every file whole, every run completed to the same bytes"
