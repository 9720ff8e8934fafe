#!/usr/bin/env bash
# Install test: `cmake --install` a configured smap build into a fresh prefix, then build and run a
# small consumer the ways a user would: find_package(smap) with the shared and the static
# library, pkg-config, and smap built as a subproject of the consumer (add_subdirectory).
#
#   tests/install/run.sh BUILD_DIR [WORK_DIR]
#
# BUILD_DIR must already be built (native, shared library). WORK_DIR (default: a temporary
# directory, removed afterwards) receives the prefix and the consumer builds.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:?usage: tests/install/run.sh BUILD_DIR [WORK_DIR]}" && pwd)"
if [[ -n "${2:-}" ]]; then
  work="$2"; rm -rf "$work"; mkdir -p "$work"
else
  work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
fi
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
test -f "$prefix/include/smap.h"

# 1. CMake package.
cmake -S "$here" -B "$work/cmake-consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/cmake-consumer.log"
cmake --build "$work/cmake-consumer" >>"$work/cmake-consumer.log"
"$work/cmake-consumer/consumer"
"$work/cmake-consumer/consumer_static"
test -f "$(find "$prefix" -name libsmap.a -print -quit)"

# 2. pkg-config, the .pc file found through PKG_CONFIG_PATH only.
pcdir="$(dirname "$(find "$prefix" -name smap.pc -print -quit)")"
export PKG_CONFIG_PATH="$pcdir"
libdir="$(pkg-config --variable=libdir smap)"
[[ "$(cd "$libdir" && pwd)" == "$(cd "$prefix" && pwd)"/* ]] || { echo "smap.pc libdir $libdir is outside $prefix"; exit 1; }
# shellcheck disable=SC2046  # pkg-config output is a list of flags
cc -std=c99 -Wall -Wextra -pedantic -Werror "$here/consumer.c" -o "$work/pkgconfig-consumer" \
   $(pkg-config --cflags --libs smap) -Wl,-rpath,"$libdir"
"$work/pkgconfig-consumer"
# 3. A subproject: its own build of the libraries, nothing else of smap's. The consumer's build
# type "None" (no optimization flags) must stand, and keeps this compile of the whole library short;
# clang where there is one (a consumer with the other compiler than the release build's), whose
# unoptimized build of the library takes 106 s of CPU where GCC's takes 240 s.
root="$(cd "$here/../.." && pwd)"
subproject_compilers=()
command -v clang++ >/dev/null && subproject_compilers=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)
cmake -S "$here/subproject" -B "$work/subproject" -DSMAP_SOURCE="$root" -DCMAKE_BUILD_TYPE=None \
  "${subproject_compilers[@]}" >"$work/subproject.log"
cmake --build "$work/subproject" --target consumer -j "${SMAP_JOBS:-2}" >>"$work/subproject.log"
"$work/subproject/consumer"
# 4. The Python package from the prefix alone: listed by the install, imported through PYTHONPATH
# (not the checkout's python/), finding the prefix's library without SMAP_LIBRARY; the README's
# example and the mesh tests run on it.
grep -q "/python3/dist-packages/smap/__init__.py" "$work/install.log" || { echo "cmake --install did not install the Python package"; exit 1; }
grep -q "/python3/dist-packages/smap/batch.py" "$work/install.log"
pythonpath="$(dirname "$(dirname "$(find "$prefix" -path '*/dist-packages/smap/__init__.py' -print -quit)")")"
python="$(command -v /usr/bin/python3 || command -v python3)"
(cd "$work" && env -u SMAP_LIBRARY PYTHONPATH="$pythonpath" SMAP_TEST_INSTALLED=1 SMAP_TEST_PREFIX="$prefix" \
  PYTHONDONTWRITEBYTECODE=1 "$python" -m pytest -p no:cacheprovider -q "$root/tests/python/test_readme.py" \
  "$root/tests/python/test_mesh.py")
echo "install test: find_package (shared and static), pkg-config, add_subdirectory and Python consumers passed"
