#!/usr/bin/env bash
# Volumetric maps on the real-mesh corpus: for every closed valid mesh of
# ../shared/meshes, `smap volmap MESH --check` with default settings builds the MFS domain and
# checks that an affine boundary map comes back at interior points to 1e-5 of the model size and
# a harmonic polynomial map to 1e-3 of its displacement. Prints one line per mesh and exits
# non-zero if any mesh fails (or errors).
#
#   tests/volume/corpus_volmap.sh SMAP [MESH_DIR]
set -u
smap=${1:?usage: corpus_volmap.sh SMAP [MESH_DIR]}
here=$(cd "$(dirname "$0")" && pwd)
meshes=${2:-$here/../../../shared/meshes}
if [ ! -d "$meshes" ]; then
    echo "corpus_volmap: $meshes is absent; skipped"
    exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf '%-22s %8s %7s %9s %12s %12s %12s  %s\n' mesh vertices seconds eff.rank held-out affine polynomial verdict
failures=0
count=0
for file in "$meshes"/*.obj "$meshes"/*.off "$meshes"/*.ply; do
    [ -f "$file" ] || continue
    name=$(basename "$file")
    info=$("$smap" info "$file" --json 2>/dev/null) || continue
    # Closed valid meshes only: the others are in the corpus for the loaders' error messages.
    echo "$info" | grep -q '"valid": true' || continue
    echo "$info" | grep -q '"boundary_loops": 0,' || continue
    vertices=$(echo "$info" | sed -n 's/^  "vertices": \([0-9]*\),/\1/p')
    count=$((count + 1))
    start=$(date +%s.%N)
    "$smap" volmap "$file" --check --report "$work/report.json" >"$work/out.txt" 2>"$work/err.txt"
    status=$?
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    if [ ! -s "$work/report.json" ] || [ $status -gt 1 ]; then
        printf '%-22s %8s %7.2f %9s %12s %12s %12s  ERROR %s\n' "$name" "$vertices" "$seconds" - - - - \
            "$(tr '\n' ' ' <"$work/err.txt")"
        failures=$((failures + 1))
        rm -f "$work/report.json"
        continue
    fi
    field() { tr -d ' \n' <"$work/report.json" | sed -n "s/.*\"$1\":{[^}]*\"$2\":\([^,}]*\).*/\1/p"; }
    rank=$(tr -d ' \n' <"$work/report.json" | sed -n 's/.*"effective_rank":\([^,}]*\).*/\1/p')
    held=$(field affine held_out_max)
    affine=$(field affine interior_max)
    poly=$(field harmonic_polynomial interior_max)
    verdict=pass
    if [ $status -ne 0 ]; then verdict=FAIL; failures=$((failures + 1)); fi
    printf '%-22s %8s %7.2f %9.0f %12.3e %12.3e %12.3e  %s\n' "$name" "$vertices" "$seconds" "$rank" "$held" \
        "$affine" "$poly" "$verdict"
    rm -f "$work/report.json"
done
echo "corpus_volmap: $count closed meshes, $failures failed"
[ $failures -eq 0 ]
