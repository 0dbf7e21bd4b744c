#!/usr/bin/env bash
# The command line refuses what it cannot do before any work: a thread count beyond reason, an
# empty run folder, a file given to the wrong subcommand, and (dry run) an STL grain shape that
# is not a closed surface; --version and run --help answer; run --dry-run checks examples;
# prepare --set is applied and checked; --quiet leaves the progress to log.txt; on a terminal
# the progress is one updating line.
#   cli_errors.sh GRAINLAB WORK_DIR
set -uo pipefail
grainlab=$1 work=$2 source=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1 # a rerun starts afresh
failed=0
# expect_error "what" "text the error must contain" command...
expect_error() {
  local what=$1 text=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -eq 0 ] || ! grep -qF -- "$text" <<< "$out"; then
    echo "FAIL: $what (exit $rc), expected \"$text\" in:"
    echo "$out" | tail -5
    failed=1
  fi
}
quick="$source/examples/quick/triaxial.toml"
expect_error "--threads 100000" "--threads: Value 100000 not in range 1 to 1024" \
  "$grainlab" run "$quick" --threads 100000
expect_error "--out ''" "--out: an empty path" "$grainlab" run "$quick" --out ''
expect_error "prepare --threads 0" "--threads: Value 0 not in range 1 to 1024" \
  "$grainlab" prepare "$source/examples/quick/sand.toml" --threads 0

# The wrong subcommand for a file says which one it is for; --version and run --help say what
# grainlab is and which tests it runs.
expect_error "run of a specimen scenario" "a specimen scenario ([container], [gradation]), not a run scenario: make the specimen with grainlab prepare" \
  "$grainlab" run "$source/examples/quick/sand.toml"
expect_error "prepare of a run scenario" "a run scenario ([test]), not a specimen scenario: run it with grainlab run" \
  "$grainlab" prepare "$quick"
"$grainlab" --version | grep -qx "grainlab [0-9]*\.[0-9]*\.[0-9]*" ||
  { echo "FAIL: --version"; failed=1; }
"$grainlab" run --help | grep -q "triaxial, direct_shear, cyclic_triaxial" ||
  { echo "FAIL: run --help does not name every test type"; failed=1; }

# A dry run reads the grain shapes it names: an STL with no triangles is refused, naming it.
sed -e 's|"\.\./stones/rounded\.stl"|"empty.stl"|' -e 's|"\.\./stones/|"'"$source"'/examples/stones/|' \
  "$source/examples/slip-zone/soil-quick.toml" > soil.toml
printf 'solid empty\nendsolid empty\n' > empty.stl
expect_error "prepare --dry-run with an empty STL" "empty.stl" \
  "$grainlab" prepare soil.toml --dry-run
if ! "$grainlab" prepare "$source/examples/slip-zone/soil-quick.toml" --dry-run > dry.log 2>&1; then
  echo "FAIL: the example's dry run"; tail -5 dry.log; failed=1
fi
grep -q "template 'rounded': [0-9]* triangles, closed" dry.log ||
  { echo "FAIL: the dry run did not check the templates"; failed=1; }
# run --dry-run checks a run scenario and its specimen's preparation and runs nothing (every
# example is read by tests/examples_test.cpp): the quick and the embankment-fill examples pass,
# the cyclic strain example lists its three amplitudes' tests, and no specimen file or run
# folder is written.
for f in "$source"/examples/quick/*.toml "$source"/examples/embankment-fill/*.toml; do
  grep -q '^\[test\]' "$f" || continue
  if ! "$grainlab" run "$f" --dry-run > run-dry.log 2>&1 || ! grep -q "nothing is run" run-dry.log; then
    echo "FAIL: run --dry-run of $f"; tail -5 run-dry.log; failed=1
  fi
done
"$grainlab" run "$source/examples/quick/cyclic-strain.toml" --dry-run | grep -q "test 3 of 3: cyclic" ||
  { echo "FAIL: the dry run did not list the tests"; failed=1; }
[ ! -e runs ] && [ -z "$(find specimens -type f 2>/dev/null)" ] ||
  { echo "FAIL: a dry run wrote files"; failed=1; }
# A stress given as a bare number is in Pa: 100 Pa is warned of, before any work.
"$grainlab" run "$quick" --dry-run --set test.confining=100 |
  grep -q "warning: test.confining = 100 Pa is below 1 kPa" ||
  { echo "FAIL: a confining pressure of 100 Pa was not warned of"; failed=1; }
expect_error "run --dry-run with a bad key" "test.confining" \
  "$grainlab" run "$quick" --dry-run --set 'test.confining="-5 kPa"'
# prepare --set overrides a key of the preparation scenario, and its value is checked.
expect_error "prepare --set out of range" "preparation.porosity = 0.2" \
  "$grainlab" prepare "$source/examples/quick/sand.toml" --dry-run --set preparation.porosity=0.2
"$grainlab" prepare "$source/examples/quick/sand.toml" --dry-run --set preparation.porosity=0.43 \
  | grep -q "porosity: target 0.430" || { echo "FAIL: prepare --set was not applied"; failed=1; }
# --quiet: the terminal gets the result and where the files are, log.txt the progress too.
"$grainlab" run "$quick" --quiet --out quiet --set 'test.final_strain="0.2 %"' \
  --set 'test.record_every="0.05 %"' --set 'output.snapshot_every="0.1 %"' > quiet.log 2>&1 ||
  { echo "FAIL: the quiet run"; failed=1; }
grep -q "  result: " quiet.log && grep -q "^results in quiet/" quiet.log &&
  ! grep -q "^  \[ *[0-9]* s\]" quiet.log && grep -q "^  \[ *[0-9]* s\]" quiet/log.txt ||
  { echo "FAIL: --quiet printed progress or left out the result:"; cat quiet.log; failed=1; }
# On a terminal (a pseudo-terminal of 60 columns here) each progress line replaces the last:
# carriage return and erase-line before it, no line wider than the terminal (σ and ε are one
# column each), the line after it on a line of its own; log.txt keeps every progress line whole.
script -qec "stty cols 60; '$grainlab' run '$quick' --out tty --no-report --set 'test.final_strain=\"5 %\"'" \
  typescript > /dev/null 2>&1 || { echo "FAIL: the run on a terminal"; failed=1; }
python3 - typescript tty/log.txt <<'CHECK' || failed=1
import re, sys
screen = open(sys.argv[1], encoding="utf-8", newline="").read()
log = open(sys.argv[2], encoding="utf-8").read()
updates = re.findall(r"\r\x1b\[K([^\r\n]*)", screen)
if not updates or not re.search(r"^  \[ *\d+ s\] shear: .*left$", log, re.M):
    sys.exit(f"FAIL: no updating progress line on the terminal ({len(updates)}) or none in log.txt")
if max(len(u) for u in updates) > 59:
    sys.exit(f"FAIL: a progress line wider than the terminal: {max(updates, key=len)!r}")
if not re.search(r"\r\x1b\[K[^\r\n]*\r\n  \d+ snapshots in ", screen):
    sys.exit("FAIL: the line after the last progress line is not on a line of its own")
CHECK
[ "$failed" -eq 0 ] && echo "cli_errors: every refusal named its cause"
exit "$failed"
