#!/usr/bin/env bash
# The mutation check: plausible bugs compiled into copies of the test programs
# (SMAP_MUTANT=k in one library source, CMake option SMAP_BUILD_MUTANTS), each of which the
# suite must catch. A mutant that passes its tests "survives", and the check fails.
#
#   scripts/mutants.sh BUILD_DIR    (configured with -DSMAP_BUILD_MUTANTS=ON; builds the mutants)
#
#   1  annulus map: a spiral twist (angle + 0.05 log |z|), which keeps every radius
#   2  torus map: the lattice map scaled by 1% along one period
#   3  uniformization: cosh for sinh in the hyperbolic half-angle formula
#   4  sphere point location: two barycentric coordinates transposed
#   5  MFS collocation: the boundary value's third corner term dropped
set -uo pipefail
build="${1:?usage: scripts/mutants.sh BUILD_DIR}"
mutants=(1 2 3 4 5)
targets=()
for k in "${mutants[@]}"; do targets+=("smap_mutant_$k"); done
cmake --build "$build" --parallel "${SMAP_JOBS:-2}" --target "${targets[@]}" >/dev/null || {
  echo "mutants: build failed" >&2
  exit 1
}
survivors=0
for k in "${mutants[@]}"; do
  start="$(date +%s.%N)"
  if "$build/smap_mutant_$k" >"$build/mutant_$k.log" 2>&1; then
    verdict="SURVIVED"
    survivors=$((survivors + 1))
  else
    verdict="killed ($(grep -c 'ERROR' "$build/mutant_$k.log") failed checks)"
  fi
  awk -v a="$start" -v b="$(date +%s.%N)" -v k="$k" -v v="$verdict" 'BEGIN { printf "mutant %s: %s, %.1f s\n", k, v, b - a }'
done
if ((survivors > 0)); then
  echo "mutants: $survivors of ${#mutants[@]} survived: the tests do not catch those bugs" >&2
  exit 1
fi
echo "mutants: all ${#mutants[@]} killed"
