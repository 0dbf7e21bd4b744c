#!/usr/bin/env bash
# Golden outputs: short runs of the example tests (triaxial drained, undrained and bonded on the
# quick sand, the quick direct shear, the quick clump triaxial), the engine benchmark on both
# shared packings and a benchmark packing made from nothing must reproduce, byte for byte, the
# SHA-256 of history.csv and summary.json, of the packing, and the benchmark's state_hash
# recorded in tests/golden_outputs.txt. A change that alters a result
# on purpose records the new values (--record) and says in its message which changed and why.
#   golden_outputs.sh GRAINLAB GRAINLAB_BENCH WORK_DIR [--record]
set -euo pipefail
grainlab=$(realpath "$1") bench=$(realpath "$2") work=$3 record=${4:-}
source=$(cd "$(dirname "$0")/.." && pwd)
golden="$source/tests/golden_outputs.txt"
rm -rf "$work" && mkdir -p "$work" && cd "$work" # specimens too: their preparation counts
got=$(mktemp)
trap 'rm -f "$got"' EXIT

# name, scenario, --set overrides (short: each run stops early, the bytes still say it all)
run() {
  local name=$1 scenario=$2
  shift 2
  "$grainlab" run "$source/examples/$scenario" --overwrite --no-report --threads 2 \
    --out "runs/$name" "$@" > "$name.log"
  for f in history.csv summary.json; do
    echo "$name/$f $(sha256sum < "runs/$name/$f" | cut -d' ' -f1)" >> "$got"
  done
}
run triaxial-drained quick/triaxial.toml --set 'test.final_strain="2 %"'
run triaxial-undrained quick/triaxial.toml --set 'test.final_strain="2 %"' \
  --set test.drainage=undrained
run triaxial-bonded quick/triaxial.toml --set 'test.final_strain="1 %"' \
  --set material.model=linearcbond --set 'material.bond.tensile="150 kPa"' \
  --set 'material.bond.shear="150 kPa"'
run direct-shear slip-zone/shear-quick.toml --set 'test.normal_stress="100 kPa"' \
  --set 'test.max_displacement="0.3 mm"' --set 'test.record_every="0.05 mm"'
run triaxial-clumps sand-gravel/triaxial-quick.toml --set 'test.final_strain="1 %"'

# The engine alone, as docs/performance.md runs it, on the original benchmark packings where
# GRAINLAB_PACKINGS names the folder that holds them (they are not part of the repository).
for packing in dense20k dense80k; do
  file="${GRAINLAB_PACKINGS:-/nonexistent}/$packing.xyzr.gz"
  if [ ! -f "$file" ]; then
    echo "golden_outputs: $file is missing: its state_hash is not checked"
    grep "^bench/$packing " "$golden" >> "$got" || true
    continue
  fi
  hash=$("$bench" --packing "$file" --steps 3000 --threads 1 2> /dev/null |
    sed -n 's/.*"state_hash": "\([0-9a-f]*\)".*/\1/p')
  echo "bench/$packing $hash" >> "$got"
done

# The benchmark's packing made from nothing (grainlab-bench --make-packing, 2,000 spheres): the
# same spheres on any machine and thread count, and the engine's state on it after 3000 steps.
"$bench" --make-packing made2k.xyzr.gz --particles 2000 --seed 1 --threads 2 > /dev/null 2>&1
echo "bench/made2k.xyzr $(zcat made2k.xyzr.gz | sha256sum | cut -d' ' -f1)" >> "$got"
hash=$("$bench" --packing made2k.xyzr.gz --steps 3000 --threads 1 2> /dev/null |
  sed -n 's/.*"state_hash": "\([0-9a-f]*\)".*/\1/p')
echo "bench/made2k $hash" >> "$got"

if [ "$record" = "--record" ]; then
  { sed -n '/^#/p' "$golden"; cat "$got"; } > "$golden.new" && mv "$golden.new" "$golden"
  echo "golden_outputs: recorded $(wc -l < "$got") values in $golden"
  exit 0
fi
if ! diff <(grep -v '^#' "$golden") "$got"; then
  echo "golden_outputs: outputs differ from $golden (lines above: < recorded, > now)"
  exit 1
fi
echo "golden_outputs: $(wc -l < "$got") outputs identical to the recorded ones"
