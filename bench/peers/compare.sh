#!/usr/bin/env bash
# Runs the dense-packing benchmark in grainlab, LIGGGHTS and LAMMPS, interleaved, and prints one
# line per run: code, threads (OpenMP) or ranks (MPI), repeat, particle-steps per second of the
# timed block (3000 steps after 500 warm-up steps), peak memory.
# usage: bench/peers/compare.sh PACKING.xyzr.gz [REPEATS] [CORES]   (needs: apt-get install liggghts
# lammps); CORES lists the thread and rank counts, "1 2" unless given (say "1" for one core only);
# PEERS="liggghts" leaves LAMMPS out.
set -euo pipefail
packing=$1
repeats=${2:-3}
cores=${3:-1 2}
peers=${PEERS:-liggghts lammps}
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
    for peer in $peers; do
      case $peer in
        liggghts) code=(liggghts -in "$here/in.liggghts") ;;
        lammps) code=(lmp -in "$here/in.lammps") ;;
        *) echo "unknown peer $peer (liggghts, lammps)" >&2; exit 2 ;;
      esac
      (cd "$work" && /usr/bin/time -v "${mpi[@]}" $p "${code[@]}" -var data packing.data -var steps $steps > p.out 2> p.err)
      t=$(grep "Loop time" "$work/p.out" | tail -1 | awk '{print $4}')
      echo "$peer $p $rep $(python3 -c "print($n*$steps/$t)") $(peak "$work/p.err")"
    done
  done
done
