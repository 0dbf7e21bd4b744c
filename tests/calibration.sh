#!/usr/bin/env bash
# grainlab calibrate end to end (docs/calibration.md):
#  1. a twin experiment: the quick sand's drained triaxial test run with known parameters (E* =
#     60 MPa, μ = 0.35) is the target (its q and ε_v curves, E50 and peak q); the calibration
#     recovers E* and μ within 5 % in at most 40 runs and reports the loading rate, which a
#     quasi-static test does not depend on, as not identifiable;
#  2. a calibration of two searches side by side stopped by SIGTERM in them and started again
#     ends at the answer of one never stopped, and runs no point twice;
#  3. Morris's screening ranks friction first for the peak deviator and the modulus first for
#     E50, the loading rate last for both;
# and each calibration's report.html draws what it claims, in headless Chromium
# (web/test/calibration_page.mjs).
# Usage: calibration.sh GRAINLAB WORK_DIR
set -euo pipefail
grainlab=$1
work=$2
source_dir=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work"
mkdir -p "$work"
cd "$work"
cp "$source_dir/examples/quick/sand.toml" "$source_dir/examples/calibration/sand-small.toml" .

# The target's test: the quick sand at 100 kPa to 8 % (about 10 s a run on one thread).
cat > triaxial.toml <<'EOF'
[specimen]
prepare = "sand.toml"
[test]
type = "triaxial"
confining = "100 kPa"
strain_rate = "50 %/s"
final_strain = "8 %"
record_every = "0.25 %"
[output]
folder = "runs/triaxial"
EOF
sed 's/sand.toml/sand-small.toml/' triaxial.toml > triaxial-small.toml

# A laboratory curve, E50 and peak q from a run: the twin's "laboratory".
make_target() { # RUN_FOLDER CSV → prints "E50_Pa peak_q_Pa"
  python3 - "$1" "$2" <<'EOF'
import csv, json, sys
run, out = sys.argv[1], sys.argv[2]
rows = list(csv.reader(open(run + "/history.csv")))
head = [c.split(" [")[0] for c in rows[0]]
col = {name: head.index(name) for name in ("stage", "axial_strain", "q", "volumetric_strain")}
with open(out, "w") as f:
    f.write("axial_strain [%],q [kPa],volumetric_strain [%]\n")
    for r in rows[1:]:
        e = float(r[col["axial_strain"]])
        if r[col["stage"]] == "shear" and e > 0:
            f.write("%.9g,%.9g,%.9g\n" % (100 * e, float(r[col["q"]]) / 1e3,
                                          100 * float(r[col["volumetric_strain"]])))
s = json.load(open(run + "/summary.json"))
print(repr(s["E50_Pa"]), repr(s["peak_q_Pa"]))
EOF
}

"$grainlab" run triaxial.toml --threads 2 --quiet --no-report --out truth \
  --set 'material.emod=60 MPa' --set material.friction=0.35 > truth.log
read -r e50 peak < <(make_target truth target.csv)

cat > twin.toml <<EOF
[calibration]
scenario = "triaxial.toml"
output = "twin"
runs = 40
noise = "perturbation" # the target is this very specimen: its floor is one packing's chaos
[[parameter]]
key = "material.emod"
range = ["20 MPa", "200 MPa"]
scale = "log"
[[parameter]]
key = "material.friction"
range = [0.1, 0.8]
[[parameter]]
key = "test.strain_rate"
range = ["35 %/s", "60 %/s"]
[[target]]
curve = "target.csv"
[[target]]
result = "E50_Pa"
value = $e50
[[target]]
result = "peak_q_Pa"
value = $peak
EOF
"$grainlab" calibrate twin.toml --workers 2 --quiet > twin.log
python3 - <<'EOF'
import json
s = json.load(open("twin/summary.json"))
p = {q["key"]: q for q in s["parameters"]}
def near(key, truth):
    got = p[key]["best"]
    assert abs(got / truth - 1) < 0.05, "%s: %g, the truth %g (more than 5 %% apart)" % (key, got, truth)
    assert p[key]["identifiable"], "%s reported not identifiable" % key
near("material.emod", 60.0)
near("material.friction", 0.35)
assert not p["test.strain_rate"]["identifiable"], "the quasi-static rate reported identifiable"
assert s["runs_used"] <= 40, s["runs_used"]
print("twin: E* %.4g MPa, mu %.4g in %d runs (misfit %.3g, noise floor %.3g)" % (
    p["material.emod"]["best"], p["material.friction"]["best"], s["runs_used"], s["misfit"],
    s["noise_floor_misfit"]))
EOF
test -f twin/"$(python3 -c 'import json; print(json.load(open("twin/summary.json"))["best_run"])')"/report.html
node "$source_dir/web/test/calibration_page.mjs" twin

# 2. Interrupted and continued: the same answer as a calibration never stopped.
"$grainlab" run triaxial-small.toml --threads 1 --quiet --no-report --out truth-small \
  --set material.friction=0.35 > truth-small.log
make_target truth-small target-small.csv > /dev/null
cat > resume.toml <<'EOF'
[calibration]
scenario = "triaxial-small.toml"
output = "whole"
runs = 16
searches = 2   # side by side from two design points: each keeps its path when continued
noise = "none" # no floor: the searches run on to their budget, and are stopped within it
[[parameter]]
key = "material.friction"
range = [0.2, 0.6]
[[target]]
curve = "target-small.csv"
EOF
"$grainlab" calibrate resume.toml --workers 2 --quiet > whole.log
"$grainlab" calibrate resume.toml --workers 2 --quiet --out stopped > stopped.log &
pid=$!
# Stop it in its searches: once eight runs are in its journal (the design's four and four of the
# searches; its first line is the fingerprint).
for _ in $(seq 900); do
  [ -f stopped/journal.jsonl ] && [ "$(wc -l < stopped/journal.jsonl)" -ge 9 ] && break
  sleep 0.2
done
kill -TERM "$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" -eq 130 ] || { echo "a stopped calibration exited with $rc, not 130"; cat stopped.log; exit 1; }
grep -q "the same command continues" stopped.log
"$grainlab" calibrate resume.toml --workers 2 --quiet --out stopped > continued.log
grep -q "continuing:" continued.log
python3 - <<'EOF'
import json
a, b = json.load(open("whole/summary.json")), json.load(open("stopped/summary.json"))
assert a["searches"] == 2, a["searches"]
for key in ("parameters", "misfit", "targets", "runs_used", "search_stopped"):
    assert a[key] == b[key], "%s: %r uninterrupted, %r interrupted and continued" % (key, a[key], b[key])
lines = [json.loads(l) for l in open("stopped/journal.jsonl")][1:]
points = [(tuple(l["u"]), l["specimen"]) for l in lines]
assert len(points) == len(set(points)), "a point was run twice"
print("resume: friction %.4g both ways, %d runs" % (a["parameters"][0]["best"], len(points)))
EOF

# 3. Which parameter matters for which result.
cat > screen.toml <<'EOF'
[calibration]
scenario = "triaxial-small.toml"
output = "screen"
[sensitivity]
trajectories = 4
[[parameter]]
key = "material.emod"
range = ["30 MPa", "120 MPa"]
scale = "log"
[[parameter]]
key = "material.friction"
range = [0.2, 0.6]
[[parameter]]
key = "test.strain_rate"
range = ["35 %/s", "60 %/s"]
[[target]]
result = "peak_q_Pa"
[[target]]
result = "E50_Pa"
EOF
"$grainlab" calibrate screen.toml --sensitivity --workers 2 --quiet > screen.log
python3 - <<'EOF'
import json
s = json.load(open("screen/sensitivity.json"))
rank = {t["target"]: [p["key"] for p in t["parameters"]] for t in s["targets"]}
assert rank["peak_q_Pa"][0] == "material.friction", rank
assert rank["E50_Pa"][0] == "material.emod", rank
assert rank["peak_q_Pa"][-1] == rank["E50_Pa"][-1] == "test.strain_rate", rank
assert s["runs_used"] == 16, s["runs_used"]
print("sensitivity:", rank)
EOF
node "$source_dir/web/test/calibration_page.mjs" screen
echo "calibration: all checks passed"
