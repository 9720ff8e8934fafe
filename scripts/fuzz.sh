#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer and UndefinedBehaviorSanitizer) and runs
# each loader's target for SECONDS (default 20) on its seed corpus in tests/fuzz/seeds/<format>.
# Exits non-zero if any target crashes, leaks, times out or throws anything but smap::Error;
# the failing input is left in build-fuzz/artifacts/<format>/ (reproduce with
# `build-fuzz/fuzz_<format> FILE`).
#
#   scripts/fuzz.sh          # about 20 s per target, as scripts/test.sh runs it
#   scripts/fuzz.sh 1800     # a longer run; discovered inputs accumulate in build-fuzz/corpus/
#
# SMAP_FUZZ_BUILD overrides the build directory.
set -euo pipefail

seconds="${1:-20}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${SMAP_FUZZ_BUILD:-$root/build-fuzz}"
targets=(obj off ply gltf)

mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DSMAP_FUZZ=ON -DSMAP_BUILD_TESTS=OFF -DSMAP_BUILD_BENCH=OFF \
    -DSMAP_BUILD_CLI=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build/configure.log" || {
    cat "$build/configure.log"
    exit 1
}
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}"

# One target per core: each fuzzer runs on one thread, so two at a time take half the wall time of
# one after the other for the same number of inputs.
fuzz_one() {
    local format="$1"
    local corpus="$build/corpus/$format" artifacts="$build/artifacts/$format" log="$build/fuzz_$format.log"
    mkdir -p "$corpus" "$artifacts"
    local dictionary=()
    [ -f "$root/tests/fuzz/$format.dict" ] && dictionary=(-dict="$root/tests/fuzz/$format.dict")
    # New inputs go to the first directory, so the seeds in the source tree stay as they are.
    if "$build/fuzz_$format" -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$artifacts/" "${dictionary[@]}" "$corpus" "$root/tests/fuzz/seeds/$format" > "$log" 2>&1; then
        local runs
        runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
        echo "fuzz_$format: ok, ${runs:-?} inputs in ${seconds} s"
    else
        echo "fuzz_$format: FAILED (log: $log)"
        grep -E "ERROR|SUMMARY|deadly signal|Test unit written" "$log" | head -20 || true
        return 1
    fi
}

jobs="${SMAP_JOBS:-2}"
failed=0
pids=() names=()
for format in "${targets[@]}"; do
    fuzz_one "$format" > "$build/fuzz_$format.summary" &
    pids+=($!) names+=("$format")
    if (( ${#pids[@]} >= jobs )) || [[ "$format" == "${targets[-1]}" ]]; then
        for i in "${!pids[@]}"; do
            wait "${pids[$i]}" || failed=$((failed + 1))
            cat "$build/fuzz_${names[$i]}.summary"
        done
        pids=() names=()
    fi
done
echo "fuzz: $((${#targets[@]} - failed)) passed, $failed failed"
exit $((failed > 0))
