#!/usr/bin/env bash
# The direct shear test end to end: a small box specimen (about 560 spheres), sheared at two
# normal stresses; its files, its combined summary with the Mohr–Coulomb lines, its
# report.html in headless Chromium (web/test/report_page.mjs), and Ctrl-C during the first of
# the two tests, then `grainlab resume` on two threads: every file equal, byte for byte.
#   report_shear_page.sh GRAINLAB WORK_DIR
set -euo pipefail
grainlab=$1 work=$2 source=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cat > prep.toml <<'TOML'
[specimen]
seed = 2
output = "specimen"
[container]
shape = "box"
size = ["30 mm", "30 mm", "30 mm"]
[gradation]
ranges = [["4.5 mm", "3 mm", 100]]
[material]
emod = "100 MPa"
friction = 0.5
[material.wall]
emod = "100 MPa"
friction = 0.0
[preparation]
method = "servo"
stress = "50 kPa"
porosity = 0.40
friction = 0.3
TOML
cat > shear.toml <<'TOML'
[specimen]
prepare = "prep.toml"
[test]
type = "direct_shear"
normal_stress = ["50 kPa", "100 kPa"]
speed = "30 mm/s"
max_displacement = "1.5 mm"
record_every = "0.1 mm"
gap = "0.5 mm"
baffle = "6 mm"
[test.consolidation]
unbalanced_force_ratio = 5e-3
[output]
folder = "run"
TOML
"$grainlab" run shear.toml --threads 1
for p in 50kPa 100kPa; do
  test -s run/$p/history.csv && test -s run/$p/summary.json
  ls run/$p/snapshots/particles_000{0,1,2}.vtu > /dev/null # consolidated, half-way, the end
done
grep -q '"mohr_coulomb_residual"' run/summary.json
node "$source/web/test/report_page.mjs" run

"$grainlab" run shear.toml --threads 1 --out parted --no-report > parted.log &
pid=$!
for _ in $(seq 1000); do # half-way through the first normal stress
  [ -f parted/50kPa/snapshots/particles_0001.vtu ] && break
  sleep 0.01
done
kill -INT "$pid"
wait "$pid" && { echo "the run finished before the interrupt: nothing tested"; exit 1; } || true
grep -q "continue with: grainlab resume" parted.log
"$grainlab" resume parted --threads 2 --no-report > resumed.log
diff <(cd run && find . -type f ! -name log.txt ! -name "report*" | sort) \
     <(cd parted && find . -type f ! -name log.txt | sort)
for f in $(cd run && find . -type f ! -name log.txt ! -name scenario.toml ! -name "report*"); do
  cmp "run/$f" "parted/$f"
done
echo "report_shear_page: resumed after an interrupt in the first test, every file identical"
