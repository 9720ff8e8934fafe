#!/usr/bin/env bash
# The corpus stage: every mesh of ../shared/meshes through the `smap`
# command, one table of the results, exit status 1 if any row FAILs.
#
#   tests/corpus/run.sh BUILD_DIR      (BUILD_DIR/smap is the command under test)
#
# Per mesh: `info --json` (its figures against the corpus README; an invalid file must exit 1
# with a one-line message naming the element, and so must a map of it); the genus-0 map its
# topology allows (param disk for one boundary loop, annulus for two, sphere for closed genus
# 0); `uniformize` and `loops --kind handle-tunnel` for closed genus >= 1; `decompose` into
# pants for closed genus >= 1 (a torus punched at vertex 0) and genus 0 with three boundaries or
# more, each pants measured on the written mesh, and the pants map of each closed genus >= 1 mesh
# onto itself (an isometry: max D' 1); `map` onto itself
# (which must be the identity) and onto the next corpus mesh of its genus for the closed
# surfaces of genus 0 and 1 that the command maps; one `transfer` per genus; `volmap` of closed
# meshes with an affine boundary map, checked at interior points (or tests/volume/
# corpus_volmap.sh when that exists). Every valid mesh must give a certified result (no flips,
# bijective, converged), as tests/corpus/corpus.py judges from the reports.
#
# Exit status: 0 all rows ok, 1 a row FAILed, 2 usage, 100 skipped (no ../shared/meshes).
# CORPUS_JOBS (2) commands run at once; CORPUS_TIMEOUT (600) seconds per command;
# CORPUS_VOLMAP_MAX_VERTICES (6000): larger closed meshes skip volmap (see corpus.py);
# CORPUS_KEEP=1 keeps the work folder (printed) with every command's output and report.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SMAP_ROOT="${SMAP_ROOT:-$(cd "$here/../.." && pwd)}"
python="$(command -v /usr/bin/python3 || command -v python3)"

# --- one job: run_job WORK SMAP SEQ MESH OPERATION [OTHER] -----------------------------------
# Writes WORK/jobs/SEQ/{label,stdout,stderr,rc,seconds} and the command's report and outputs.
run_job() {
  local work="$1" smap="$2" seq="$3" mesh="$4" operation="$5" other="${6:-}"
  local dir="$work/jobs/$seq" meshes="$CORPUS_MESHES"
  local in="$meshes/$mesh"
  mkdir -p "$dir"
  echo "$operation" >"$dir/label"
  local command=()
  case "$operation" in
    info) command=("$smap" info "$in" --json) ;;
    param-*) command=("$smap" param "${operation#param-}" "$in" -o "$dir/out.obj" --report "$dir/report.json") ;;
    uniformize) command=("$smap" uniformize "$in" -o "$dir/layout.obj" --report "$dir/report.json") ;;
    loops)
      "$smap" convert "$in" "$dir/mesh.off" >/dev/null 2>&1 || true  # positions, for the linking numbers
      command=("$smap" loops "$in" --kind handle-tunnel -o "$dir/report.json") ;;
    decompose)
      local markers=()
      [[ -n "$other" ]] && markers=(--markers "$other") && echo "decompose, markers $other" >"$dir/label"
      command=("$smap" decompose "$in" "${markers[@]}" -o "$dir/report.json" --mesh "$dir/pants.obj") ;;
    pants-self)
      local landmarks=()
      if [[ -n "$other" ]]; then
        printf '[[%s, %s]]' "$other" "$other" >"$dir/landmarks.json"
        landmarks=(--landmarks "$dir/landmarks.json")
      fi
      echo "map onto itself by pants" >"$dir/label"
      command=("$smap" map "$in" "$in" --method pants "${landmarks[@]}" -o "$dir/map.json" --report "$dir/report.json") ;;
    map-self)
      "$smap" convert "$in" "$dir/mesh.off" >/dev/null 2>&1 || true  # faces, for the identity check
      command=("$smap" map "$in" "$in" -o "$dir/map.json" --report "$dir/report.json") ;;
    map-other)
      echo "map onto $other" >"$dir/label"
      command=("$smap" map "$in" "$meshes/$other" -o "$dir/map.json" --report "$dir/report.json") ;;
    transfer)
      local source="$meshes/$other"
      echo "transfer from $other" >"$dir/label"
      if [[ "$other" == layout:* ]]; then
        # No mesh of this genus has texture coordinates: its uniformization layout has.
        source="$dir/layout-source.obj"
        "$smap" uniformize "$meshes/${other#layout:}" -o "$source" >/dev/null 2>&1 || true
        echo "transfer from its layout" >"$dir/label"
      fi
      command=("$smap" transfer "$source" "$in" -o "$dir/out.glb" --report "$dir/report.json") ;;
    volmap)
      echo "volmap affine" >"$dir/label"
      if [[ "$other" == skip ]]; then touch "$dir/skipped"; return 0; fi
      # The target is the affine image of the source; the check reads expected.json.
      if "$smap" convert "$in" "$dir/source.off" >/dev/null 2>&1; then
        "$python" "$here/corpus.py" volmap-input "$dir/source.off" "$dir/target.off" "$dir/points.xyz" \
          "$dir/expected.json" || true
      fi
      command=("$smap" volmap "$dir/source.off" "$dir/target.off" --eval "$dir/points.xyz" -o "$dir/mapped.xyz"
               --report "$dir/report.json") ;;
    invalid-param)
      echo "param sphere" >"$dir/label"
      command=("$smap" param sphere "$in" -o "$dir/out.obj") ;;
    *) echo "corpus: unknown operation $operation" >&2; return 2 ;;
  esac
  local start rc=0
  start="$(date +%s.%N)"
  timeout "${CORPUS_TIMEOUT:-600}" "${command[@]}" >"$dir/stdout" 2>"$dir/stderr" </dev/null || rc=$?
  awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f\n", b - a }' >"$dir/seconds"
  echo "$rc" >"$dir/rc"
}

if [[ "${1:-}" == --job ]]; then
  shift
  run_job "$@"
  exit $?
fi

# --- the stage ---------------------------------------------------------------------------------
if (($# != 1)); then
  echo "usage: tests/corpus/run.sh BUILD_DIR" >&2
  exit 2
fi
build="$(cd "$1" && pwd)"
smap="$build/smap"
meshes="$SMAP_ROOT/../shared/meshes"
if [[ ! -d "$meshes" ]]; then
  echo "corpus: ../shared/meshes not found, skipped"
  exit 100
fi
if [[ ! -x "$smap" ]]; then
  echo "corpus: no $smap (build the smap target first)" >&2
  exit 1
fi
meshes="$(cd "$meshes" && pwd)"

work="$(mktemp -d "${TMPDIR:-/tmp}/smap-corpus.XXXXXX")"
if [[ "${CORPUS_KEEP:-0}" == 1 ]]; then
  echo "corpus: work folder $work"
else
  trap 'rm -rf "$work"' EXIT
fi
jobs="${CORPUS_JOBS:-2}"
volmap_script="$SMAP_ROOT/tests/volume/corpus_volmap.sh"

# run_corpus MESH_DIR WORK [PLAN_OPTION...]: every mesh of MESH_DIR (with its README table)
# through the commands, and the table; its exit status is the table's.
run_corpus() {
  local mesh_dir="$1" folder="$2"
  shift 2
  mkdir -p "$folder/jobs"
  export CORPUS_MESHES="$mesh_dir"  # for the jobs
  # Runs the job lines of stdin ("SEQ MESH OPERATION [OTHER]"), $jobs at a time.
  run_jobs() {
    xargs -P "$jobs" -L 1 bash "$here/run.sh" --job "$folder" "$smap" || { echo "corpus: a job could not run" >&2; return 1; }
  }
  # Info first: the plan (which maps each mesh's topology allows) is made from its answers.
  "$python" "$here/corpus.py" info-jobs "$mesh_dir" >"$folder/info.txt"
  run_jobs <"$folder/info.txt"
  "$python" "$here/corpus.py" plan "$mesh_dir" "$folder" "$@" >"$folder/plan.txt"
  local count
  count="$(wc -l <"$folder/info.txt")"
  echo "corpus: $count meshes in $mesh_dir, $((count + $(wc -l <"$folder/plan.txt"))) commands, $jobs at a time"
  run_jobs <"$folder/plan.txt"
  "$python" "$here/corpus.py" table "$mesh_dir" "$folder"
}

start="$(date +%s)"
status=0
plan_options=()
[[ -f "$volmap_script" ]] && plan_options=(--no-volmap)
run_corpus "$meshes" "$work/real" "${plan_options[@]}" || status=$?
if [[ -f "$volmap_script" ]]; then
  echo
  echo "corpus: volumetric maps by $volmap_script"
  bash "$volmap_script" "$smap" "$meshes" || status=1
fi
# Generated surfaces of genus >= 1 with the features that break uniformization and
# loops on real meshes (needles, fans of slivers, uneven resolution, thin handles), judged the
# same way.
echo
"$python" "$here/hard_cases.py" "$work/generated" "$smap"
run_corpus "$work/generated" "$work/generated-work" --no-volmap || status=1
echo "corpus: $(($(date +%s) - start)) s"
exit "$status"
