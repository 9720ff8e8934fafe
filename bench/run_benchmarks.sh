#!/usr/bin/env bash
# Runs every bench/*.cpp program natively and as WebAssembly under Node, prints both tables and
# the wasm / native time ratio per row (rows are paired by the BENCH lines of bench_util.h).
# Ratios are of CPU time (see bench_util.h), with the wall-clock ratio beside them.
#
#   bench/run_benchmarks.sh [NATIVE_BUILD_DIR] [WASM_BUILD_DIR]
#
# Defaults: build-release and build-wasm in the source tree (the trees scripts/test.sh makes).
# A missing benchmark program is built first in a configured tree (SMAP_BUILD_BENCH is switched
# on there); BENCH_BUILD=0 skips that. BENCH_ARGS_<program> is passed to that program (e.g.
# BENCH_ARGS_bench_load="--triangles 200000" for a quick run); BENCH_ONLY=bench_load runs one.
# WASM_MT=DIR also runs the threaded WebAssembly build (emcmake cmake -DSMAP_WASM_THREADS=ON) of
# DIR and compares it with native too, by wall time: threads buy wall time with more CPU time,
# so its CPU ratio says nothing about them (run it on a quiet machine).
# bench_corpus measures the real meshes of ../shared/meshes beside the checkout (both platforms
# read them: the wasm programs use Node's file system); without that folder it says so and
# prints no rows. BENCH_ARGS_bench_corpus="--count 2" measures fewer meshes per operation.
# Exit status is non-zero if a program is missing or fails.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
NATIVE=${1:-$ROOT/build-release}
WASM=${2:-$ROOT/build-wasm}
export NODE_PATH=${NODE_PATH:-/usr/share/nodejs}

OUT=$(mktemp -d "${TMPDIR:-/tmp}/smap-bench-XXXXXX")
trap 'rm -rf "$OUT"' EXIT

cpu=$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //')
echo "machine: ${cpu:-unknown cpu}, $(nproc) cores, $(uname -sr); node $(node --version 2>/dev/null || echo absent)"
echo "native build: $NATIVE"
echo "wasm build:   $WASM"
WASM_MT=${WASM_MT:-}
[ -n "$WASM_MT" ] && echo "wasm-mt build: $WASM_MT"

# build_missing DIR TARGET FILE: builds TARGET in the configured tree DIR unless FILE exists.
build_missing() {
    [ -e "$3" ] && return 0
    [ "${BENCH_BUILD:-1}" = 1 ] && [ -f "$1/CMakeCache.txt" ] || return 0
    echo "building $2 in $1"
    cmake -DSMAP_BUILD_BENCH=ON "$1" >/dev/null && cmake --build "$1" --target "$2" -j2 >/dev/null
}

# compare cpu|wall NATIVE_OUTPUT WASM_OUTPUT: the ratio table of two runs' BENCH lines; the
# first argument is the time the "within 2x" verdict is taken on.
compare() {
    awk -v decide="$1" '
        function field(line, key,    n, i, parts, kv) {
            n = split(line, parts, " ")
            for (i = 2; i <= n; ++i) {
                split(parts[i], kv, "=")
                if (kv[1] == key) return substr(parts[i], length(key) + 2)
            }
            return ""
        }
        function ratio(a, b) { return b > 0 ? a / b : 0 }
        /^BENCH / {
            key = field($0, "bench") "/" field($0, "row")
            if (!(key in seen)) { order[++rows] = key; seen[key] = 1 }
            side = FILENAME == ARGV[1] ? "native" : "wasm"
            wall[side, key] = field($0, "seconds")
            cpu[side, key] = field($0, "cpu_seconds")
            mb[side, key] = field($0, "memory_mb")
            have[side, key] = 1
        }
        END {
            # CPU time decides unless told otherwise: on a shared machine wall time also
            # measures the other jobs.
            printf "%-26s %11s %11s %9s %10s %11s %10s  %s\n", "row", "native cpu", "wasm cpu", "cpu ratio", "wall ratio", "native MB", "wasm MB", "wasm within 2x"
            for (i = 1; i <= rows; ++i) {
                k = order[i]
                if (have["native", k] && have["wasm", k]) {
                    r = ratio(cpu["wasm", k], cpu["native", k])
                    w = ratio(wall["wasm", k], wall["native", k])
                    printf "%-26s %11.4f %11.4f %9.2f %10.2f %11.1f %10.1f  %s\n", k, cpu["native", k], cpu["wasm", k], r,
                           w, mb["native", k], mb["wasm", k], (decide == "wall" ? w : r) <= 2 ? "yes" : "NO"
                } else {
                    printf "%-26s %11s %11s  (only one platform ran this row)\n", k, have["native", k] ? cpu["native", k] : "-", have["wasm", k] ? cpu["wasm", k] : "-"
                }
            }
        }
    ' "$2" "$3"
}

# run_wasm DIR LABEL EXTRA_CMAKE_FLAGS: runs $name from the wasm tree DIR into $OUT/$name.LABEL.
run_wasm() {
    if [ -f "$1/$name.js" ]; then
        # shellcheck disable=SC2086
        node --no-experimental-fetch "$1/$name.js" $ARGS >"$OUT/$name.$2" || { echo "$name ($2) failed"; status=1; }
    else
        echo "missing $1/$name.js (configure it: emcmake cmake -S $ROOT -B $1$3 -DSMAP_BUILD_BENCH=ON)"
        status=1
        : >"$OUT/$name.$2"
    fi
}

status=0
for src in "$ROOT"/bench/*.cpp; do
    name=$(basename "$src" .cpp)
    if [ -n "${BENCH_ONLY:-}" ] && [ "$name" != "$BENCH_ONLY" ]; then continue; fi
    echo
    echo "=== $name ==="
    args_variable="BENCH_ARGS_$name"
    ARGS=${!args_variable:-}
    build_missing "$NATIVE" "$name" "$NATIVE/$name"
    build_missing "$WASM" "$name" "$WASM/$name.js"
    # shellcheck disable=SC2086
    if [ -x "$NATIVE/$name" ]; then
        "$NATIVE/$name" $ARGS >"$OUT/$name.native" || { echo "$name (native) failed"; status=1; }
    else
        echo "missing $NATIVE/$name (build the native tree first)"
        status=1
        : >"$OUT/$name.native"
    fi
    run_wasm "$WASM" wasm ""
    if [ -n "$WASM_MT" ]; then
        build_missing "$WASM_MT" "$name" "$WASM_MT/$name.js"
        run_wasm "$WASM_MT" wasm-mt " -DSMAP_WASM_THREADS=ON"
    fi
    grep -v '^BENCH ' "$OUT/$name.native"
    grep -v '^BENCH ' "$OUT/$name.wasm"
    [ -n "$WASM_MT" ] && grep -v '^BENCH ' "$OUT/$name.wasm-mt"

    echo
    echo "$name: WebAssembly (Node) against native"
    compare cpu "$OUT/$name.native" "$OUT/$name.wasm"
    if [ -n "$WASM_MT" ]; then
        echo
        echo "$name: threaded WebAssembly (Node) against native, by wall time"
        compare wall "$OUT/$name.native" "$OUT/$name.wasm-mt"
    fi
done
exit $status
