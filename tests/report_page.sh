#!/usr/bin/env bash
# The report end to end: a quick triaxial run at two confining pressures writes its snapshots and
# report.html; `grainlab report` remakes it with a laboratory curve; headless Chromium checks the
# page (web/test/report_page.mjs); then the same for a short test in a sleeve, for a stage
# programme, for a few cycles of a cyclic test, for strain-controlled cycles at two amplitudes and
# for undrained cycles to liquefaction at two stress ratios; a page comparing two runs side by
# side.
#   report_page.sh GRAINLAB WORK_DIR
set -euo pipefail
grainlab=$1 work=$2 source=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work" && cd "$work"
"$grainlab" run "$source/examples/quick/triaxial.toml" --out run --overwrite \
  --set 'test.confining=["100 kPa", "200 kPa"]' --set 'test.final_strain="6 %"' \
  --set 'output.snapshot_every="1 %"'
test -s run/report.html
rm run/report.html
# Remade with a laboratory curve to overlay (its units in the header).
printf 'axial_strain [%%],q [kPa]\n0,0\n0.5,60\n1,90\n2,110\n3,115\n' > lab.csv
"$grainlab" report run --lab lab.csv
node "$source/web/test/report_page.mjs" run
# A short test in a sleeve: its bulging chart and the sleeve in the 3D view.
"$grainlab" run "$source/examples/quick/triaxial-membrane.toml" --out sleeve --overwrite \
  --set 'test.final_strain="1.5 %"' --set 'output.snapshot_every="0.5 %"'
node "$source/web/test/report_page.mjs" sleeve
# The same in a membrane of bonded spheres: its bulging chart.
"$grainlab" run "$source/examples/quick/triaxial-particle-membrane.toml" --out spheres \
  --overwrite --set 'test.final_strain="1.5 %"' --set 'output.snapshot_every="0.5 %"'
node "$source/web/test/report_page.mjs" spheres
# A stage programme: its table of stage results, its e–log p′ and every-stage curves.
"$grainlab" run "$source/examples/quick/triaxial-stages.toml" --out stages --overwrite \
  --set 'output.snapshot_every="2 %"'
node "$source/web/test/report_page.mjs" stages
# Three short cycles with a snapshot at the end of the second (chosen) and of the last: the
# per-cycle charts; the snapshots are at cycles 0 (the reference), 2 and 3.
"$grainlab" run "$source/examples/quick/cyclic.toml" --out cyclic --overwrite \
  --set test.cycles=3 --set test.steps_per_cycle=2000 --set 'output.snapshot_cycles=[2]'
shots=$(grep -o 'timestep="[0-9.]*"' cyclic/snapshots/particles.pvd | tr '\n' ' ')
[ "$shots" = 'timestep="0" timestep="2" timestep="3" ' ] || { echo "snapshots at: $shots"; exit 1; }
node "$source/web/test/report_page.mjs" cyclic
# Strain-controlled cycles at two amplitudes: the secant modulus and the modulus reduction curve.
"$grainlab" run "$source/examples/quick/cyclic-strain.toml" --out strain --overwrite \
  --set 'test.strain_amplitude=["0.01 %", "0.1 %"]' --set test.cycles=2 \
  --set test.steps_per_cycle=2000 --set output.snapshot_every=1
node "$source/web/test/report_page.mjs" strain
# Undrained cycles to liquefaction at two stress ratios: the effective stress paths with their
# lines of their steepest stress ratios, and the CSR–N points with the curve fitted through them.
"$grainlab" run "$source/examples/quick/cyclic-undrained.toml" --out undrained --overwrite \
  --set output.snapshot_every=1 --set test.critical_state_friction=21.5
# Each liquefies inside a cycle: its last snapshot is its end state, labelled with that cycle.
python3 - undrained <<'EOF'
import json, pathlib, re, sys
ended = 0
for summary in sorted(pathlib.Path(sys.argv[1]).glob("*/summary.json")):
    s = json.load(open(summary))
    pvd = (summary.parent / "snapshots" / "particles.pvd").read_text()
    last = float(re.findall(r'timestep="([^"]+)"', pvd)[-1])
    # summary.json holds 9 significant digits
    assert s["ended_by"] and abs(last - s["ended_in_cycle"]) < 1e-8 * last and last % 1 != 0, (summary, last)
    ended += 1
assert ended == 2, ended
EOF
node "$source/web/test/report_page.mjs" undrained
# Two runs side by side (three tests: the two confining pressures and the sleeve's), and the
# refusal of a comparison across test types.
"$grainlab" report run sleeve --out compare.html
node "$source/web/test/comparison_page.mjs" compare.html run sleeve
if "$grainlab" report run cyclic --out mixed.html 2> mixed.log ||
  ! grep -q "cyclic: cyclic_triaxial tests, where run holds triaxial tests" mixed.log; then
  echo "a comparison of a triaxial and a cyclic run was not refused:"; cat mixed.log; exit 1
fi
