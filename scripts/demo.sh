#!/usr/bin/env bash
# smap's run command (the README's): the same set-up as scripts/test.sh, a native Release build
# (shared with test.sh, in build-release), then the main job on bundled defaults, writing to out/:
#
#   1. `smap info` on the bundled textured sample, data/checker_sphere.glb
#   2. texture transfer, the main job: the checkered sphere's texture onto data/blob.glb, through
#      their conformal sphere maps aligned by data/checker_sphere_to_blob.landmarks.json, written
#      as out/transfer.glb (opens in Blender and three.js), with the quality report
#      out/transfer.json and a side-by-side preview image out/transfer.png
#   3. the morph between the two as a glTF with a morph target, out/morph.glb
#   4. genus 1: the checker torus onto the squashed torus, out/torus_transfer.*
#   5. genus 2: the checker genus-2 sample onto the bent one (the hyperbolic harmonic map),
#      out/genus2_transfer.*, with the relaxation's convergence curve out/genus2_curve.png
#
# Each step is a function named demo_*, listed in demo_steps. SMAP_DEMO_SOURCE and
# SMAP_DEMO_TARGET replace the bundled pair (the landmarks are then not used).
set -euo pipefail

source "$(dirname "$0")/setup.sh"
cd "$SMAP_ROOT"

release="$SMAP_ROOT/build-release"
out="$SMAP_ROOT/out"
smap="$release/smap"

demo_build() {
  smap_configure_native "$release" -DCMAKE_BUILD_TYPE=Release -DSMAP_BUILD_CLI=ON >/dev/null
  smap_build "$release" --target smap_cli
}

source_mesh="${SMAP_DEMO_SOURCE:-data/checker_sphere.glb}"
target_mesh="${SMAP_DEMO_TARGET:-data/blob.glb}"
landmarks=()
if [[ -z "${SMAP_DEMO_SOURCE:-}${SMAP_DEMO_TARGET:-}" ]]; then
  landmarks=(--landmarks data/checker_sphere_to_blob.landmarks.json)
fi

demo_sample_info() {
  "$smap" info "$source_mesh"
}

demo_transfer() {
  "$smap" transfer "$source_mesh" "$target_mesh" "${landmarks[@]}" -o "$out/transfer.glb" \
    --report "$out/transfer.json" --preview "$out/transfer.png"
  cat "$out/transfer.json"
  echo
}

demo_morph() {
  "$smap" morph "$source_mesh" "$target_mesh" "${landmarks[@]}" -o "$out/morph.glb"
}

# Genus 1: the checker torus onto a squashed torus through their flat tori.
demo_torus_transfer() {
  "$smap" transfer data/checker_torus.glb data/squashed_torus.glb -o "$out/torus_transfer.glb" \
    --report "$out/torus_transfer.json" --preview "$out/torus_transfer.png"
}

# Genus 2: the hyperbolic harmonic map, the one construction that iterates, so it has a curve.
demo_genus2_transfer() {
  "$smap" transfer data/checker_genus2.glb data/bent_genus2.glb -o "$out/genus2_transfer.glb" \
    --report "$out/genus2_transfer.json" --preview "$out/genus2_transfer.png" --plot "$out/genus2_curve.png"
}

demo_steps=(demo_build demo_sample_info demo_transfer demo_morph demo_torus_transfer demo_genus2_transfer)

mkdir -p "$out"
for step in "${demo_steps[@]}"; do
  echo "==== ${step#demo_}"
  "$step"
done
echo "demo: outputs in $out"
