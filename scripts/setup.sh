#!/usr/bin/env bash
# Shared set-up of scripts/test.sh and scripts/demo.sh; run it alone or `source` it.
#
# - Installs, with apt-get, what a fresh Debian 12 machine lacks to build and test smap (compilers,
#   header-only libraries, Emscripten, Node, Python with NumPy, pytest and Dask, Chromium for browser
#   tests, ccache). Nothing is installed when everything is present, so a warm machine pays only a
#   few dpkg queries.
# - Runs `npm ci` when node_modules is missing or does not match package-lock.json.
# - Exports what the builds need: NODE_PATH for Debian's Emscripten, ccache settings, and (when
#   sourced) the helpers smap_configure_native, smap_configure_wasm and smap_build, shared so that
#   test.sh and demo.sh build the same way.
#
# Environment: SMAP_JOBS (default 2) parallel build jobs; SMAP_NO_INSTALL=1 skips apt-get (the
# script then fails with the list of what is missing).
set -euo pipefail

SMAP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export SMAP_ROOT
export SMAP_JOBS="${SMAP_JOBS:-2}"

# Debian package -> how to tell it is there. Node and npm may come from another source (e.g.
# NodeSource's nodejs bundles npm), so a working command counts as installed.
smap_setup_packages=(cmake make g++ clang pkg-config binutils libeigen3-dev libtinygltf-dev libstb-dev
                     nlohmann-json3-dev doctest-dev emscripten nodejs npm python3 chromium ccache clang-format-14
                     python3-numpy python3-pytest python3-dask python3-distributed)

smap_package_present() {
  case "$1" in
    nodejs) command -v node >/dev/null 2>&1 && return 0 ;;
    npm) command -v npm >/dev/null 2>&1 && return 0 ;;
  esac
  [[ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" == "install ok installed" ]]
}

smap_install_packages() {
  local missing=() p
  for p in "${smap_setup_packages[@]}"; do
    smap_package_present "$p" || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    echo "setup: all Debian packages present"
    return 0
  fi
  if [[ "${SMAP_NO_INSTALL:-0}" == 1 ]]; then
    echo "setup: missing packages (SMAP_NO_INSTALL=1, not installing): ${missing[*]}" >&2
    return 1
  fi
  echo "setup: installing ${missing[*]}"
  local sudo=()
  if [[ "$(id -u)" != 0 ]]; then sudo=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# npm ci when node_modules is absent or was installed from another package-lock.json.
smap_install_node_modules() {
  local lock="$SMAP_ROOT/package-lock.json" stamp="$SMAP_ROOT/node_modules/.smap-package-lock.sha256"
  local want
  want="$(sha256sum "$lock" | cut -d' ' -f1)"
  if [[ -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
    echo "setup: node_modules up to date"
    return 0
  fi
  echo "setup: npm ci"
  (cd "$SMAP_ROOT" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$want" >"$stamp"
}

smap_install_packages
smap_install_node_modules

# Debian's emcc needs Node to find acorn and friends there, or `emcc -O2` fails.
export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}"

# ccache, when present: native builds through CMake's launcher (the environment variables are
# the default of every native configure, scripts/fuzz.sh's too), Emscripten through its own
# wrapper setting (smap_configure_wasm clears the CMake launcher so em++ is not wrapped twice).
# A base directory makes hits independent of where the checkout lives.
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$SMAP_ROOT"
  export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache
  export EM_COMPILER_WRAPPER=ccache
fi

# smap_configure_native BUILD_DIR [cmake options...]
smap_configure_native() {
  local dir="$1"; shift
  cmake -S "$SMAP_ROOT" -B "$dir" "$@"
}

# smap_configure_wasm BUILD_DIR [cmake options...]: Emscripten's toolchain through emcmake.
smap_configure_wasm() {
  local dir="$1"; shift
  emcmake cmake -S "$SMAP_ROOT" -B "$dir" -DCMAKE_C_COMPILER_LAUNCHER= -DCMAKE_CXX_COMPILER_LAUNCHER= "$@"
}

# smap_build BUILD_DIR [cmake --build options...]
smap_build() {
  local dir="$1"; shift
  # -k: one run reports every file that fails to compile, not just the first.
  cmake --build "$dir" -j "$SMAP_JOBS" "$@" -- -k
}
