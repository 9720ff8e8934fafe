#!/usr/bin/env bash
# smap's test command (the README's, and CI's through .ci/run). On a fresh Debian 12 machine it
# installs what is missing (scripts/setup.sh), then runs every stage below, each timed:
#
#   format       scripts/format.sh: the C/C++ lines changed since .clang-format-base follow
#                .clang-format (clang-format-14)
#   native       Release build: static + shared library, CLI, doctest suite, benchmarks
#   native-test  the doctest suite through ctest; every .glb it writes (to $SMAP_TEST_SCRATCH)
#                plus GLBs written by `smap generate` pass the Khronos glTF validator
#   corpus       every mesh of ../shared/meshes through build-release's `smap` (tests/corpus/run.sh:
#                info, the genus-0 maps, uniformize, loops, map, transfer, volmap): one table, and a
#                failure on any row that is not certified; skipped where ../shared is absent
#   mutants      scripts/mutants.sh: five plausible bugs compiled into copies of the test programs
#                (build-release, SMAP_BUILD_MUTANTS); the stage fails if the suite misses one
#   asan         RelWithDebInfo build (clang) with AddressSanitizer + UndefinedBehaviorSanitizer, and ctest
#   wasm         Emscripten build: smap_core.mjs/.wasm + smap.mjs, and the doctest suite as wasm
#   wasm-test    the doctest suite under Node (ctest), then the node:test suite of smap.mjs, then
#                the TypeScript check of its declarations smap.d.mts (tsc -p tests/ts)
#   wasm-mt      the threaded Emscripten build (SMAP_WASM_THREADS): smap_core_mt.mjs, and the
#                volume tests, whose kernels then run on worker threads, under Node
#   python       pytest on tests/python: the Python package (python/smap) over build-release's
#                libsmap.so against known answers, its Dask batch jobs (python3 -m smap.batch), and
#                the C ABI through plain ctypes with the shared library's exported symbols
#   install      cmake --install, then find_package(smap), pkg-config and add_subdirectory consumers,
#                and the Python package imported from the prefix
#   fuzz         scripts/fuzz.sh 20 (libFuzzer targets of the loaders), when present
#   web          tests/web/*.mjs (headless-browser tests), when present; the threaded module's
#                test is skipped when there is no wasm-mt build
#
# Every stage runs even if an earlier one failed (a stage whose build failed fails quickly), so
# one run reports everything; the exit status is non-zero if any stage failed. Build folders
# are build-release, build-asan, build-wasm and build-wasm-mt (reused, so a second run is
# incremental).
#
#   scripts/test.sh [STAGE...]     run only the named stages (builds they need are not implied)
set -euo pipefail

setup_start="$(date +%s.%N)"
source "$(dirname "$0")/setup.sh"
setup_seconds="$(awk -v a="$setup_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')"
cd "$SMAP_ROOT"

release="$SMAP_ROOT/build-release"
asan="$SMAP_ROOT/build-asan"
wasm="$SMAP_ROOT/build-wasm"
wasm_mt="$SMAP_ROOT/build-wasm-mt"
python="$(command -v /usr/bin/python3 || command -v python3)"
# The suite is registered as two ctest shards (CMakeLists.txt), so both cores run tests.
ctest_args=(--output-on-failure --timeout 1200 --parallel "$SMAP_JOBS")

# --- stages --------------------------------------------------------------------------------------

stage_native() {
  smap_configure_native "$release" -DCMAKE_BUILD_TYPE=Release -DSMAP_BUILD_TESTS=ON -DSMAP_BUILD_CLI=ON \
    -DSMAP_BUILD_BENCH=ON -DSMAP_SANITIZE=OFF -DSMAP_BUILD_MUTANTS=ON
  smap_build "$release"
}

stage_native_test() {
  local scratch
  scratch="$(mktemp -d /tmp/smap-test-scratch.XXXXXX)"
  export SMAP_TEST_SCRATCH="$scratch"
  local rc=0
  ctest --test-dir "$release" "${ctest_args[@]}" || rc=$?
  # Validated even when a test failed: the GLBs that were written still have to be valid. The
  # CLI writes two as well, so the validator always has the writer's output to check.
  "$release/smap" generate genus "$scratch/cli-genus2.glb" --genus 2 >/dev/null || rc=$?
  "$release/smap" generate uv_sphere "$scratch/cli-uv-sphere.glb" --resolution 16 >/dev/null || rc=$?
  local glbs=("$scratch"/*.glb)
  if [[ -e "${glbs[0]}" ]]; then
    echo "validating ${#glbs[@]} GLB files written by the tests and the CLI"
    node tests/gltf_validate.mjs "${glbs[@]}" || rc=$?
  else
    echo "no GLB files to validate"; rc=1
  fi
  rm -rf "$scratch"
  return "$rc"
}

stage_corpus() {
  tests/corpus/run.sh "$release"
}

stage_asan() {
  # Clang, whose ignore list (cmake/sanitizer-ignorelist.txt) leaves Eigen's kernels
  # uninstrumented: against GCC's build of the same suite, 500 s of CPU to build instead of 1270
  # and 190 s to test instead of 630 s, on two cores. The release build stays GCC's, so both
  # compilers build the whole library. RelWithDebInfo at -O1 -g1: with both sanitizers, -O2 -g
  # costs four times the compile time, and line tables are all a report needs.
  smap_configure_native "$asan" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSMAP_SANITIZE=ON -DSMAP_BUILD_TESTS=ON \
    -DSMAP_BUILD_CLI=OFF -DSMAP_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
  smap_build "$asan"
  local scratch
  scratch="$(mktemp -d /tmp/smap-test-scratch.XXXXXX)"
  SMAP_TEST_SCRATCH="$scratch" \
  # No detect_stack_use_after_return: its fake stacks doubled the suite's time under ASan (a
  # surface-map test: 14 s -> 27 s), and -Wreturn-stack-address catches the common case.
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir "$asan" "${ctest_args[@]}"
  rm -rf "$scratch"
}

stage_wasm() {
  smap_configure_wasm "$wasm" -DCMAKE_BUILD_TYPE=Release -DSMAP_BUILD_CLI=OFF -DSMAP_BUILD_BENCH=OFF -DSMAP_BUILD_TESTS=ON
  smap_build "$wasm"
}

stage_wasm_test() {
  local rc=0
  ctest --test-dir "$wasm" "${ctest_args[@]}" || rc=$?
  SMAP_WASM_DIR="$wasm" SMAP_CLI="$release/smap" node --test tests/js/ || rc=$?
  node node_modules/typescript/bin/tsc -p tests/ts || rc=$?
  return "$rc"
}

stage_wasm_mt() {
  # Only the module and the volume tests: the rest of the library has no threads, and the full
  # suite already ran as wasm without them.
  smap_configure_wasm "$wasm_mt" -DCMAKE_BUILD_TYPE=Release -DSMAP_WASM_THREADS=ON -DSMAP_BUILD_CLI=OFF \
    -DSMAP_BUILD_BENCH=OFF -DSMAP_BUILD_TESTS=ON
  smap_build "$wasm_mt" --target smap_wasm smap_volume_tests
  ctest --test-dir "$wasm_mt" "${ctest_args[@]}" -R '^smap_volume_tests_wasm_mt$'
}

stage_python() {
  # -p no:cacheprovider: nothing written into the checkout.
  SMAP_LIBRARY="$release/libsmap.so" PYTHONDONTWRITEBYTECODE=1 "$python" -m pytest -p no:cacheprovider -q \
    --durations=5 tests/python
}

stage_install() {
  tests/install/run.sh "$release"
}

stage_mutants() {
  scripts/mutants.sh "$release"
}

stage_fuzz() {
  if [[ ! -x scripts/fuzz.sh ]]; then echo "no scripts/fuzz.sh"; return 100; fi
  scripts/fuzz.sh 20
}

stage_format() {
  scripts/format.sh
}

stage_web() {
  local tests=(tests/web/*.mjs)
  if [[ ! -e "${tests[0]}" ]]; then echo "no tests/web/*.mjs"; return 100; fi
  local t
  for t in "${tests[@]}"; do
    echo "-- $t"
    SMAP_WASM_DIR="$wasm" SMAP_CLI="$release/smap" node "$t"
  done
}

all_stages=(format native native-test corpus mutants asan wasm wasm-test wasm-mt python install fuzz web)

# --- runner --------------------------------------------------------------------------------------

now() { date +%s.%N; }

# CPU seconds (user + system) used so far by finished child processes. On a busy machine the
# wall time says little; CPU time / 2 is what the stage would take on two idle cores.
times_file="$(mktemp)"
trap 'rm -f "$times_file"' EXIT
# Sets cpu_now. Not usable as $(child_cpu): `times` must run in this shell, not in a subshell.
child_cpu() {
  times >"$times_file"
  cpu_now="$(awk 'NR == 2 {
         t = 0
         for (i = 1; i <= 2; i++) { split($i, p, "m"); sub("s", "", p[2]); t += p[1] * 60 + p[2] }
         printf "%.1f", t
       }' "$times_file")"
}

child_cpu  # what the set-up's apt-get and npm used
names=(setup) results=(ok) seconds=("$setup_seconds") cpu=("$cpu_now")
failed=0 passed=1 skipped=0

run_stage() {
  local name="$1" fn="stage_${1//-/_}" start cpu_start rc
  echo
  echo "==== $name ===================================================================="
  start="$(now)"
  child_cpu
  cpu_start="$cpu_now"
  set +e
  (set -e; "$fn")  # a subshell outside any `if`, so set -e holds inside the stage
  rc=$?
  set -e
  names+=("$name")
  seconds+=("$(awk -v a="$start" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')")
  child_cpu
  cpu+=("$(awk -v a="$cpu_start" -v b="$cpu_now" 'BEGIN { printf "%.1f", b - a }')")
  case "$rc" in
    0) results+=(ok); passed=$((passed + 1)) ;;
    100) results+=(skipped); skipped=$((skipped + 1)) ;;  # the stage had nothing to run
    *) results+=("FAILED ($rc)"); failed=$((failed + 1)) ;;
  esac
}

selected=("$@")
if ((${#selected[@]} == 0)); then selected=("${all_stages[@]}"); fi
for s in "${selected[@]}"; do
  if ! declare -F "stage_${s//-/_}" >/dev/null; then
    echo "test.sh: unknown stage '$s' (stages: ${all_stages[*]})" >&2
    exit 2
  fi
done

for s in "${selected[@]}"; do run_stage "$s"; done

echo
echo "==== summary ==================================================================="
printf '  %-12s %9s %9s  %s\n' stage wall cpu result
for i in "${!names[@]}"; do
  printf '  %-12s %8ss %8ss  %s\n' "${names[$i]}" "${seconds[$i]}" "${cpu[$i]}" "${results[$i]}"
done
child_cpu
printf '  %-12s %8ss %8ss\n' total "$(awk -v a="$setup_start" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')" "$cpu_now"
if ((skipped > 0)); then
  echo "stages: $passed passed, $failed failed, $skipped skipped"
else
  echo "stages: $passed passed, $failed failed"
fi
((failed == 0))
