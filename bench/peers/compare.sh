#!/usr/bin/env bash
# Runs the dense-packing benchmark in grainlab, LIGGGHTS and LAMMPS, interleaved, and prints one
# line per run: code, threads (OpenMP) or ranks (MPI), repeat, particle-steps per second of the
# timed block (3000 steps after 500 warm-up steps), peak memory.
# usage: bench/peers/compare.sh PACKING.xyzr.gz [REPEATS] [CORES]   (needs: apt-get install liggghts
# lammps); CORES lists the thread and rank counts, "1 2" unless given (say "1" for one core only).
set -euo pipefail
packing=$1
repeats=${2:-3}
cores=${3:-1 2}
here=$(cd "$(dirname "$0")" && pwd)
bench=$here/../../build/release/grainlab-bench
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$here/xyzr_to_data.py" "$packing" "$work/packing.data"
n=$(awk '/ atoms$/ {print $1; exit}' "$work/packing.data")
steps=3000
mpi=(mpirun --allow-run-as-root --oversubscribe -np)
peak() { awk '/Maximum resident/ {print $6 * 1024}' "$1"; }

for rep in $(seq "$repeats"); do
  for p in $cores; do
    /usr/bin/time -v "$bench" --packing "$packing" --steps $steps --threads $p > "$work/g.out" 2> "$work/g.err"
    echo "grainlab $p $rep $(grep -o '"particle_steps_per_s": [^,]*' "$work/g.out" | cut -d' ' -f2) $(peak "$work/g.err")"
    (cd "$work" && /usr/bin/time -v "${mpi[@]}" $p liggghts -in "$here/in.liggghts" -var data packing.data -var steps $steps > l.out 2> l.err)
    t=$(grep "Loop time" "$work/l.out" | tail -1 | awk '{print $4}')
    echo "liggghts $p $rep $(python3 -c "print($n*$steps/$t)") $(peak "$work/l.err")"
    (cd "$work" && /usr/bin/time -v "${mpi[@]}" $p lmp -in "$here/in.lammps" -var data packing.data -var steps $steps > m.out 2> m.err)
    t=$(grep "Loop time" "$work/m.out" | tail -1 | awk '{print $4}')
    echo "lammps $p $rep $(python3 -c "print($n*$steps/$t)") $(peak "$work/m.err")"
  done
done
