#!/usr/bin/env bash
# A run on several threads spins only briefly at its barriers, then sleeps (docs/performance.md,
# "Shared cores"): grainlab-bench on 2 threads restarts itself with GOMP_SPINCOUNT=300, keeps the
# waits a user set, leaves a 1-thread run alone, and every way ends in the same state.
#   barrier_waits.sh GRAINLAB_BENCH WORK_DIR
set -euo pipefail
bench=$(realpath "$1") work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
{ # a 3 x 3 x 3 lattice of touching spheres, falling onto the floor of their box
  echo "# x y z r (m); box 0 0.03 0 0.03 0 0.03; N 27"
  for i in 0 1 2; do for j in 0 1 2; do for k in 0 1 2; do
    echo "0.00$((3 * i + 2))5 0.00$((3 * j + 2))5 0.00$((3 * k + 2))5 0.0015"
  done; done; done
} > lattice.xyzr
bench_run() { # THREADS [VARIABLE=VALUE...] → the benchmark's JSON line
  local threads=$1
  shift
  env -u OMP_NUM_THREADS -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "$@" "$bench" --packing lattice.xyzr \
    --steps 200 --warmup 0 --threads "$threads" 2> /dev/null
}
field() { sed -n "s/.*\"$1\": \"\([^\"]*\)\".*/\1/p"; }
two=$(bench_run 2)
one=$(bench_run 1)
chosen=$(bench_run 2 OMP_WAIT_POLICY=active)
spin=$(bench_run 2 GOMP_SPINCOUNT=1000)
expect() { # RUN WAITS WHAT
  [ "$(field barrier_waits <<< "$1")" = "$2" ] || { echo "$3: not $2 in $1"; exit 1; }
}
expect "$two" GOMP_SPINCOUNT=300 "2 threads"
expect "$one" default "1 thread"
expect "$chosen" OMP_WAIT_POLICY=active "the user's policy"
expect "$spin" GOMP_SPINCOUNT=1000 "the user's spin count"
hashes=$(for run in "$two" "$one" "$chosen" "$spin"; do field state_hash <<< "$run"; done | sort -u)
[ "$(wc -l <<< "$hashes")" -eq 1 ] || { echo "states differ: $hashes"; exit 1; }
echo "barrier_waits: 2 threads spin 300, 1 thread the default, the user's choice kept; one state"
