#!/usr/bin/env bash
# The peer triaxial test in grainlab and YADE, one after the other on the same machine: prepares
# the cube once (grainlab prepare specimen.toml), then runs triaxial.toml and yade_triaxial.py on
# its spheres, and prints for each code the steps and wall time of the consolidation and the
# shear, the whole process's time and peak memory, and peak q; then grainlab's speed-up.
# usage: bench/peers/triaxial-cube/compare.sh [THREADS]   (needs: apt-get install yade)
set -euo pipefail
threads=${1:-2}
here=$(cd "$(dirname "$0")" && pwd)
grainlab=$here/../../../build/release/grainlab
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$here/specimen.toml" "$here/triaxial.toml" .
"$grainlab" prepare specimen.toml --threads "$threads" > prepare.log
/usr/bin/time -f "%e %M" -o g.time "$grainlab" run triaxial.toml --threads "$threads" --quiet \
  --out g > /dev/null
/usr/bin/time -f "%e %M" -o y.time yade -n -x -j "$threads" "$here/yade_triaxial.py" \
  specimens/peer-cube/particles.csv > y.log 2>&1
python3 - <<'PY'
import csv, json
rows = list(csv.DictReader(open("g/history.csv")))
step = lambda r: int(r["step"])
consolidation = max(step(r) for r in rows if r["stage"] == "consolidation")
g = {"code": "grainlab", "particles": None, "consolidation_steps": consolidation,
     "shear_steps": step(rows[-1]) - consolidation,
     "peak_q_Pa": json.load(open("g/summary.json"))["peak_q_Pa"]}
y = json.loads([l for l in open("y.log") if l.startswith('{"code": "yade"')][-1])
for code, run in (("g", g), ("y", y)):
    wall, kb = open(code + ".time").read().split()
    run["process_s"], run["peak_MiB"] = float(wall), int(kb) / 1024
print("code      consolidation steps  shear steps  process [s]  peak memory [MiB]  peak q [kPa]")
for r in (g, y):
    print("%-9s %19d %12d %12.1f %18.0f %13.1f" % (r["code"], r["consolidation_steps"],
          r["shear_steps"], r["process_s"], r["peak_MiB"], r["peak_q_Pa"] / 1e3))
print("grainlab is %.1f times faster end to end; peak q differs by %.1f %%" % (
    y["process_s"] / g["process_s"], 100 * (g["peak_q_Pa"] / y["peak_q_Pa"] - 1)))
PY
