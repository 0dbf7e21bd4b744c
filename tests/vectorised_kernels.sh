#!/usr/bin/env bash
# The batch loops of the force pass must compile to packed (SIMD) arithmetic: a change to a
# contact law that leaves a branch GCC cannot turn into a select (a division under a condition,
# say) makes the loop scalar again without changing a result, only the speed
# (docs/performance.md). Counts the packed double operations in the plain linear kernels (the
# constants shared by the batch) with and without energy tracking, and in the general one; a
# scalar loop has a handful, a vectorised one hundreds.
#   vectorised_kernels.sh GRAINLAB_BENCH
set -euo pipefail
binary=$1
fail=0
for kernel in 'evaluate_batch<false, false, false, false, true>' \
  'evaluate_batch<true, false, false, false, true>' 'evaluate_batch<false, false, false, false, false>'; do
  packed=$(objdump -d --no-show-raw-insn -C "$binary" |
    awk -v k="$kernel" 'index($0, k) && /^[0-9a-f]+ </ {f = 1; next} /^[0-9a-f]+ </ {f = 0} f' |
    grep -cE '\bv?(mul|add|sub|div|sqrt)pd\b' || true)
  echo "$kernel: $packed packed double operations"
  if [ "$packed" -lt 100 ]; then
    echo "  not vectorised (fewer than 100): see the compiler's -fopt-info-vec-missed for the loop"
    fail=1
  fi
done
exit $fail
