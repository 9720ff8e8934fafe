#!/usr/bin/env bash
# The mapping commands as a user meets them: `param` (disk, sphere, annulus) keeps vertex and face
# order and reports the analytic modulus, `transfer`, `map` and `morph` run the bundled genus-0
# pair and write what they promise, `volmap` maps points, and wrong topology is one line on
# stderr with exit status 1.
#
#   tests/cli/test_cli_maps.sh PATH/TO/smap
set -u
SMAP=${1:?usage: test_cli_maps.sh PATH/TO/smap}
case $SMAP in /*) ;; *) SMAP=$PWD/$SMAP ;; esac
[ -x "$SMAP" ] || { echo "test_cli_maps.sh: $SMAP is not an executable" >&2; exit 1; }
PYTHON=${PYTHON:-python3}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/smap-cli-maps-XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1
source "$ROOT/tests/cli/cli_lib.sh"

# count_lines PREFIX FILE: lines of an OBJ starting with PREFIX and a space.
count_lines() { grep -c "^$1 " "$2"; }

expect_same_counts() {  # IN OUT: same v and f lines, in the same order of faces
    checks=$((checks + 1))
    [ "$(count_lines v "$1")" -eq "$(count_lines v "$2")" ] || fail "$2 has another vertex count than $1"
    checks=$((checks + 1))
    [ "$(count_lines f "$1")" -eq "$(count_lines f "$2")" ] || fail "$2 has another face count than $1"
}

# --- param ------------------------------------------------------------------------------------
run 0 generate annulus annulus.obj --inner-radius 0.5 --outer-radius 2 --resolution 48
if run 0 param annulus annulus.obj -o annulus_param.obj --report annulus.json; then
    expect_same_counts annulus.obj annulus_param.obj
    checks=$((checks + 1))
    [ "$(count_lines vt annulus_param.obj)" -gt 0 ] || fail "the annulus layout has no vt lines"
    # The planar annulus 0.5 <= |z| <= 2 has conformal modulus exactly 4 (the polygonal boundaries
    # of this coarse mesh cost about 0.4%; the doctest suite checks convergence).
    json_file_check annulus.json 'abs(r["modulus"] - 4) < 0.02' 'r["distortion"]["flipped_triangles"] == 0' \
        'r["distortion"]["bijective"] is True' 'r["vertices"] > 0'
fi
run 0 generate cylinder cylinder.obj --radius 1 --height 2 --resolution 64
if run 0 param annulus cylinder.obj -o cylinder_param.obj --report cylinder.json; then
    # An open cylinder of radius 1 and height 2 is conformal to 1 <= |z| <= e^2.
    json_file_check cylinder.json 'abs(r["modulus"] / 7.38905609893065 - 1) < 3e-3'
fi

run 0 generate disk disk.obj --resolution 24
for method in fast double-cover harmonic; do
    if run 0 param disk disk.obj -o "disk_$method.obj" --method "$method" --report "disk_$method.json"; then
        expect_same_counts disk.obj "disk_$method.obj"
        json_file_check "disk_$method.json" 'r["distortion"]["flipped_triangles"] == 0' 'r["distortion"]["bijective"] is True'
    fi
done

run 0 generate ellipsoid ellipsoid.obj --resolution 24
for method in fast heat-flow; do
    if run 0 param sphere ellipsoid.obj -o "sphere_$method.obj" --method "$method" --report "sphere_$method.json"; then
        expect_same_counts ellipsoid.obj "sphere_$method.obj"
        json_file_check "sphere_$method.json" 'r["distortion"]["flipped_triangles"] == 0' 'r["distortion"]["mean_dilatation"] < 1.1'
        checks=$((checks + 1))
        "$PYTHON" - "sphere_$method.obj" <<'PY' || fail "sphere_$method.obj: vertices are not on the unit sphere"
import math, sys
radii = [math.sqrt(sum(float(t) ** 2 for t in line.split()[1:4])) for line in open(sys.argv[1]) if line.startswith("v ")]
sys.exit(0 if radii and max(abs(r - 1) for r in radii) < 1e-6 else 1)
PY
    fi
done

# Wrong topology: one line naming what was found.
run 0 generate torus torus.obj --resolution 24
run 1 param disk torus.obj -o x.obj && expect_stderr 'genus|closed|boundar'
run 1 param sphere torus.obj -o x.obj && expect_stderr 'genus 1'
run 1 param annulus disk.obj -o x.obj && expect_stderr 'boundar'
run 2 param cube disk.obj -o x.obj

# --- transfer, map, morph on the bundled pair --------------------------------------------------
src="$ROOT/data/checker_sphere.glb" tgt="$ROOT/data/blob.glb" landmarks="$ROOT/data/checker_sphere_to_blob.landmarks.json"
if run 0 transfer "$src" "$tgt" --landmarks "$landmarks" -o transfer.glb --report transfer.json --preview preview.png; then
    json_file_check transfer.json 'r["quality"]["flipped_triangles"] == 0' 'r["quality"]["bijective"] is True' \
        'r["alignment"]["landmarks"] >= 3' 'r["quality"]["round_trip_error"] < 1e-6'
    checks=$((checks + 1))
    [ "$(head -c 4 transfer.glb)" = glTF ] || fail "transfer.glb is not a GLB"
    checks=$((checks + 1))
    [ "$(head -c 4 preview.png | tail -c 3)" = PNG ] || fail "preview.png is not a PNG"
fi
if run 0 transfer "$src" "$tgt" -o baked.glb --bake 64; then
    checks=$((checks + 1))
    [ -s baked.glb ] || fail "--bake wrote nothing"
fi
if run 0 map "$src" "$tgt" -o map.json --report map_report.json --source-mesh map_source.obj --target-mesh map_target.obj; then
    json_file_check map_report.json 'r["quality"]["flipped_triangles"] == 0' 'r["construction"] == "sphere"'
    checks=$((checks + 1))
    [ -s map.json ] || fail "map wrote no table"
    # The meshes the tables index: as many vertices as MAP.json says, the inputs' first.
    checks=$((checks + 1))
    "$PYTHON" - map.json map_source.obj map_target.obj <<'PY' || fail "map: --source-mesh / --target-mesh do not match MAP.json"
import json, sys
m = json.load(open(sys.argv[1]))
counts = [sum(1 for line in open(p) if line.startswith("v ")) for p in sys.argv[2:4]]
ok = all(counts[i] == m[k]["vertex_count"] >= m[k]["input_vertex_count"] > 0 for i, k in enumerate(("source", "target")))
sys.exit(0 if ok else 1)
PY
fi
if run 0 morph "$src" "$tgt" -o morph.glb --frames 3; then
    checks=$((checks + 1))
    [ "$(head -c 4 morph.glb)" = glTF ] || fail "morph.glb is not a GLB"
fi
run 1 transfer "$src" torus.obj -o x.glb && expect_stderr 'genus'
# Two tori of revolution: the flat-torus map, affine between the flat tori, so its conformal
# distortion is the ratio of the moduli r / sqrt(R^2 - r^2): 0.4364 / 0.3145 = 1.3878.
run 0 generate torus thin_torus.obj --resolution 40 --major-radius 2 --minor-radius 0.6
if run 0 map torus.obj thin_torus.obj -o torus_map.json --report torus_map_report.json; then
    json_file_check torus_map_report.json 'r["construction"] == "flat-torus"' \
        'abs(r["conformal_distortion"] / 1.3878 - 1) < 2e-2' 'r["quality"]["bijective"] is True' \
        'abs(r["quality"]["mean_dilatation"] / 1.3878 - 1) < 3e-2'
fi
run 0 morph torus.obj thin_torus.obj -o torus_morph.glb && expect_stdout 'flat-torus map'
if run 0 transfer "$ROOT/data/checker_torus.glb" "$ROOT/data/squashed_torus.glb" -o torus_transfer.glb \
    --report torus_transfer.json; then
    json_file_check torus_transfer.json 'r["construction"] == "flat-torus"' 'r["quality"]["bijective"] is True' \
        'r["transfer"]["flipped_uv_triangles"] == 0' 'r["transfer"]["extrapolated_corners"] > 0'
fi
run 0 generate genus genus2_small.obj --genus 2 --resolution 16
run 1 map torus.obj genus2_small.obj -o x.json && expect_stderr 'source has genus 1 and the target genus 2'
# Genus 2: the harmonic map under the target's hyperbolic metric, certified; onto another
# triangulation of the same surface it is the identity, and its image covers 4 pi (g - 1).
run 0 generate genus genus2_fine.obj --genus 2 --resolution 24
if run 0 map genus2_small.obj genus2_fine.obj -o genus2_map.json --report genus2_report.json; then
    json_file_check genus2_report.json 'r["construction"] == "hyperbolic"' 'r["certificate"]["bijective"] is True' \
        'abs(r["certificate"]["image_area"] - 4 * 3.141592653589793) < 1e-5' 'r["quality"]["flipped_triangles"] == 0' \
        'len(r["history"]) == r["iterations"] + 1' \
        'all(b["energy"] <= a["energy"] for a, b in zip(r["history"], r["history"][1:]))' \
        'r["homotopy_class"]["origin"] == "closest point" and r["homotopy_class"]["twists"] == 0' \
        'r["homotopy_class"]["pairing"] == r["homotopy_class"]["positional_pairing"]' \
        'len(r["homotopy_class"]["homology_action"]) == 4'
    # The class asked for by its pairing: the one the closest points have (no twists), and the
    # other handle order (reached by Dehn twists, then certified).
    pairing="$("$PYTHON" -c 'import json,sys; print(json.load(open(sys.argv[1]))["homotopy_class"]["pairing"])' genus2_report.json)"
    swapped="$("$PYTHON" -c 'import sys; a, b = sys.argv[1].split(","); print(b + "," + a)' "$pairing")"
    if run 0 map genus2_small.obj genus2_fine.obj -o x.json --report paired.json --pairing "$pairing"; then
        json_file_check paired.json 'r["homotopy_class"]["origin"] == "caller"' 'r["homotopy_class"]["twists"] == 0' \
            "r[\"homotopy_class\"][\"pairing\"] == \"$pairing\""
    fi
    if run 0 map genus2_small.obj genus2_fine.obj -o x.json --report swapped.json --pairing "$swapped"; then
        expect_stdout "pairing $swapped \\(caller\\)"
        json_file_check swapped.json "r[\"homotopy_class\"][\"pairing\"] == \"$swapped\"" \
            'r["homotopy_class"]["twists"] > 0' 'r["certificate"]["bijective"] is True'
    fi
fi
# The refined image (5.6.5): the coarse slab's connectivity at its images, split until its chords
# keep within the tolerance of the fine slab.
if run 0 map genus2_small.obj genus2_fine.obj -o x.json --report refined.json --refined-image refined.obj \
    --refine-tolerance 2e-4; then
    expect_stdout 'refined image: [0-9]+ vertices added in [0-9]+ rounds'
    json_file_check refined.json 'r["refined_image"]["reached"] is True' 'r["refined_image"]["added_vertices"] > 0' \
        'r["refined_image"]["final_deviation"] <= 2e-4 < r["refined_image"]["initial_deviation"]' \
        "r[\"refined_image\"][\"vertices\"] == $(count_lines v genus2_small.obj) + r[\"refined_image\"][\"added_vertices\"]"
    [[ "$(count_lines v refined.obj)" -gt "$(count_lines v genus2_small.obj)" ]] || fail "refined.obj has no new vertices"
    checks=$((checks + 1))
fi
run 2 map genus2_small.obj genus2_fine.obj -o x.json --pairing 1,1 && expect_stderr 'target handle 1 is named twice'
run 2 map genus2_small.obj genus2_fine.obj -o x.json --pairing 1 && expect_stderr '1 handles given for a surface of genus 2'
run 0 morph genus2_small.obj genus2_fine.obj -o genus2_morph.glb && expect_stdout 'hyperbolic harmonic map'
run 1 map genus2_small.obj genus2_fine.obj -o x.json --method torus && expect_stderr 'genus 2'
run 2 map genus2_small.obj genus2_fine.obj -o x.json --method conformal && expect_stderr "unknown --method 'conformal'"

# --- the map by feature curves ----------------------------------------------------------------
# Parallels 4 and 8 of a 24-vertex UV sphere cut it into two caps and a band; the sphere onto
# itself by them is the identity, and a morph onto a turned copy ends on the copy.
run 0 generate uv_sphere uv.obj --resolution 24
"$PYTHON" -c 'import json; print(json.dumps({"curves": [[1 + (b - 1) * 24 + k for k in range(24)] for b in (4, 8)]}))' >parallels.json
if run 0 map uv.obj uv.obj -o curves_map.json --source-curves parallels.json --target-curves parallels.json \
    --curve-pairing 0,1 --report curves.json; then
    json_file_check curves.json 'r["construction"] == "curves"' 'r["pairing"] == [0, 1]' 'r["pairing_origin"] == "caller"' \
        'sorted(p["kind"] for p in r["patches"]) == ["annulus", "disk", "disk"]' \
        'r["quality"]["bijective"] is True' 'r["quality"]["max_dilatation"] < 1 + 1e-9'
fi
run 2 map uv.obj uv.obj -o x.json --source-curves parallels.json --target-curves parallels.json --curve-pairing 0,0 &&
    expect_stderr 'not a permutation'
# The patches compared: nothing differs between the sphere and itself by the same parallels; by
# parallels 5 and 8 on the target the caps and the band differ, and --difference colours the source.
json_file_check curves.json 'r["matching_energy"]["lambda"] < 1e-12' 'len(r["patches"][0]["matching_energy"]) == 2'
"$PYTHON" -c 'import json; print(json.dumps({"curves": [[1 + (b - 1) * 24 + k for k in range(24)] for b in (5, 8)]}))' >other_parallels.json
if run 0 map uv.obj uv.obj -o other_map.json --source-curves parallels.json --target-curves other_parallels.json \
    --curve-pairing 0,1 --report other_curves.json --difference uv_difference.obj; then
    json_file_check other_curves.json 'r["matching_energy"]["lambda"] > 1e-3'
    expect_stdout 'wrote uv_difference.obj: where the patches differ'
    checks=$((checks + 1))
    grep -Eq '^v( [-0-9.e]+){6}$' uv_difference.obj || fail "uv_difference.obj has no vertex colours"
fi
run 2 map uv.obj uv.obj -o x.json --difference d.obj && expect_stderr 'difference needs the map by feature curves'
# Curves as polylines through edges: the equator of the 24-vertex UV sphere has vertices, so the
# circle halfway between parallels 4 and 5 (points at t = 0.5 of the edges between them) is a
# polyline; the sphere onto itself by it and parallel 8 is the identity on the laid-in mesh.
"$PYTHON" - <<'PY' >polylines.json
import json
ring = lambda b, k: 1 + (b - 1) * 24 + k % 24
# Each quad between parallels 4 and 5 is cut along a diagonal; crossing the vertical edges and
# the diagonals keeps consecutive points in one face.
points = []
for k in range(24):
    points.append({"edge": [ring(4, k), ring(5, k)], "t": 0.5})
    points.append({"edge": [ring(4, k + 1), ring(5, k)], "t": 0.5})
print(json.dumps({"curves": [{"points": points}, [ring(8, k) for k in range(24)]]}))
PY
if run 0 map uv.obj uv.obj -o poly_map.json --source-curves polylines.json --target-curves polylines.json \
    --curve-pairing 0,1 --report poly_curves.json; then
    json_file_check poly_curves.json 'r["construction"] == "curves"' 'r["polyline_vertices"]["source"] == 48' \
        'r["quality"]["bijective"] is True' 'r["quality"]["max_dilatation"] < 1 + 1e-6'
fi
run 2 map uv.obj uv.obj -o x.json --source-curves parallels.json && expect_stderr '2 feature curves and the target 0'

# --- pants: decompose at markers, and the pants map through them ----------------------------------
# Five icosahedron vertices of an icosphere: 3 pants and 2 cuts; two markers are refused naming the
# one more a sphere needs; the pants map onto itself by the same four markers is the identity.
run 0 generate icosphere ico3.obj --resolution 3
if run 0 decompose ico3.obj --markers 0,1,2,3,4 -o dec.json --glb pants.glb; then
    json_file_check dec.json 'r["pants_count"] == 3' 'r["cut_count"] == 2' 'len(r["cycles"]) == 7' \
        'r["cycles"][0]["kind"] == "punch"' 'r["cycles"][6]["kind"] == "cut"' 'len(set(r["cycles"][6]["path"])) == len(r["cycles"][6]["path"]) > 2' 'max(r["cycles"][6]["path"]) < r["vertices"]' \
        'sum(p["faces"] for p in r["pants"]) < r["faces"]' \
        'len(r["face_pants"]) == r["faces"]' 'sorted(set(r["face_pants"])) == [-5, -4, -3, -2, -1, 0, 1, 2]' \
        'sorted(a["cycle"] for a in r["adjacency"]) == [5, 6]' 'all(len(set(a["pants"])) == 2 for a in r["adjacency"])'
    checks=$((checks + 1))
    [ -s pants.glb ] || fail "decompose --glb wrote no file"
fi
run 1 decompose ico3.obj --markers 0,1 -o dec2.json && expect_stderr 'give 1 more marker'
# Genus 2 and 3: one waist per handle (one shared by genus 2's two), a handle cycle per handle
# with its pants on both sides, and a torus punched once.
run 0 generate genus genus2_dec.obj --genus 2 --resolution 16
if run 0 decompose genus2_dec.obj -o dec_g2.json --glb pants_g2.glb; then
    json_file_check dec_g2.json 'r["genus"] == 2 and r["pants_count"] == 2 and len(r["cycles"]) == 3' \
        '[c["kind"] for c in r["cycles"]] == ["waist", "handle", "handle"]' \
        '[p["cycles"] for p in r["pants"]] == [[0, 1, 1], [0, 2, 2]]' \
        'all(c["left"] == c["right"] for c in r["cycles"][1:])' 'len(r["handles"]) == 2' \
        'sorted(set(r["face_pants"])) == [0, 1]'
    # The GLB: the pants as colours and the cycles as one LINES primitive, a segment per cycle edge.
    python3 - pants_g2.glb dec_g2.json <<'PY' || fail "pants_g2.glb has no LINES primitive of the cycles"
import json, struct, sys
data = open(sys.argv[1], "rb").read()
length = struct.unpack_from("<I", data, 12)[0]
gltf = json.loads(data[20:20 + length])
primitives = gltf["meshes"][0]["primitives"]
edges = sum(len(c["path"]) for c in json.load(open(sys.argv[2]))["cycles"])
assert [p["mode"] for p in primitives] == [4, 1], primitives
assert gltf["accessors"][primitives[1]["indices"]]["count"] == 2 * edges
PY
    checks=$((checks + 1))
fi
# Guiding curves: on a UV sphere (32 a ring) with two markers near each pole, the cut sketched
# along half the equator (vertices 225 to 240 of the ring 225 to 256) runs along the equator;
# without the sketch it does not. A guide on a punch is refused by name.
run 0 generate uv_sphere uv32.obj --resolution 32
printf '[{"cycle": 4, "vertices": [225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240]}]' > guides.json
if run 0 decompose uv32.obj --markers 65,81,385,401 --guides guides.json -o dec_guided.json; then
    json_file_check dec_guided.json 'r["cycles"][4]["kind"] == "cut"' \
        'all(225 <= v <= 256 or v >= 482 for v in r["cycles"][4]["path"])'
fi
if run 0 decompose uv32.obj --markers 65,81,385,401 -o dec_unguided.json; then
    json_file_check dec_unguided.json 'not all(225 <= v <= 256 or v >= 482 for v in r["cycles"][4]["path"])'
fi
printf '[{"cycle": 1, "vertices": [225, 226]}]' > bad_guides.json
run 2 decompose uv32.obj --markers 65,81,385,401 --guides bad_guides.json -o x.json && expect_stderr 'guide 0 steers cycle 1'
printf '[{"cycle": 4, "vertices": [9999]}]' > bad_guides.json
run 2 decompose uv32.obj --markers 65,81,385,401 --guides bad_guides.json -o x.json && expect_stderr 'vertex 9999 is not one of'
# The pants map takes guides for both decompositions ({"source": [...], "target": [...]}): the
# UV sphere onto itself through the four markers, the equator sketched on both, the cut of both
# decompositions on the equator's ring.
printf '{"source": [{"cycle": 4, "vertices": [%s]}], "target": [{"cycle": 4, "vertices": [%s]}]}' \
    "$(seq -s, 225 256)" "$(seq -s, 225 256)" > map_guides.json
printf '[[65, 65], [81, 81], [385, 385], [401, 401]]' > uv_markers.json
if run 0 map uv32.obj uv32.obj -o uv_map.json --method pants --landmarks uv_markers.json --guides map_guides.json \
    --report uv_map_report.json; then
    json_file_check uv_map_report.json 'r["quality"]["bijective"] is True' \
        'all(225 <= v <= 256 or v >= 482 for v in r["decompositions"]["source"]["cycles"][4]["path"])' \
        'all(225 <= v <= 256 or v >= 482 for v in r["decompositions"]["target"]["cycles"][4]["path"])'
fi
run 2 map uv32.obj uv32.obj -o x.json --method pants --landmarks uv_markers.json --guides guides.json &&
    expect_stderr 'guides.json: expected [{]"source": [[]guides[]]'
run 0 generate torus torus_dec.obj --resolution 24
run 1 decompose torus_dec.obj -o dec_t.json && expect_stderr 'give 1 more marker'
if run 0 decompose torus_dec.obj --markers 0 -o dec_t.json; then
    json_file_check dec_t.json 'r["pants_count"] == 1' '[c["kind"] for c in r["cycles"]] == ["punch", "handle"]' \
        'r["pants"][0]["cycles"] == [0, 1, 1]'
fi
if run 0 map genus2_dec.obj genus2_dec.obj -o x.json --method pants --report pants_g2_report.json; then
    json_file_check pants_g2_report.json 'r["construction"] == "pants"' 'r["hexagons"]["count"] == 4' \
        'r["quality"]["bijective"] is True' 'r["quality"]["max_dilatation"] < 1 + 1e-6'
fi
printf '[[0, 0]]' > one_landmark.json
run 1 map torus_dec.obj genus2_dec.obj -o x.json --method pants --landmarks one_landmark.json && expect_stderr 'source has genus 1 and the target genus 2'
run 2 decompose ico3.obj --markers 0,1,0 -o dec2.json && expect_stderr 'repeats marker 0'
printf '[[0, 0], [1, 1], [2, 2], [3, 3]]' > pants_landmarks.json
if run 0 map ico3.obj ico3.obj -o pants_map.json --method pants --landmarks pants_landmarks.json --report pants_report.json; then
    json_file_check pants_report.json 'r["construction"] == "pants"' 'r["hexagons"]["count"] == 4' \
        'r["quality"]["bijective"] is True' 'r["quality"]["max_dilatation"] < 1 + 1e-6'
fi

# --- surgery: the bundled genus-0 "C" onto the squashed torus -------------------------------------
# The C's two cone apexes stand for the torus's handle: the pants map takes its two holes onto the
# two sides of the handle cycle. Certified; the map's source is the C without the two one-rings (2
# vertices fewer); a pair on a torus source, and an odd --surgery list, are refused by name.
c_shape="$ROOT/data/checker_c.glb" squashed="$ROOT/data/squashed_torus.glb"
if run 0 map "$c_shape" "$squashed" -o c_map.json --landmarks "$ROOT/data/checker_c_to_squashed_torus.landmarks.json" \
    --surgery "$ROOT/data/checker_c.surgery.json" --report c_report.json --source-mesh c_opened.obj; then
    json_file_check c_report.json 'r["construction"] == "pants"' 'r["quality"]["bijective"] is True' \
        'r["quality"]["flipped_triangles"] == 0' 'r["surgery"]["pairs"][0]["target_handle"] == 0' \
        'r["surgery"]["source_vertices_removed"] == 2' 'abs(r["quality"]["area_ratio"] - 1) < 0.05' \
        'r["relaxation"]["mean_dilatation_after"] < r["relaxation"]["mean_dilatation_before"]'
    if run 0 info c_opened.obj --json; then
        json_check 'r["genus"] == 0 and r["boundary_loops"] == 2'
    fi
    # --pants-relaxation 0: the composed map without the relaxation, certified, with a larger D'.
    relaxed_dilatation=$("$PYTHON" -c 'import json,sys; print(json.load(open(sys.argv[1]))["quality"]["mean_dilatation"])' c_report.json)
    if run 0 map "$c_shape" "$squashed" -o c_composed.json \
        --landmarks "$ROOT/data/checker_c_to_squashed_torus.landmarks.json" \
        --surgery "$ROOT/data/checker_c.surgery.json" --pants-relaxation 0 --report c_composed_report.json; then
        json_file_check c_composed_report.json 'r["quality"]["bijective"] is True' '"hexagons" not in r["relaxation"]' \
            "r[\"quality\"][\"mean_dilatation\"] > $relaxed_dilatation"
    fi
fi
run 1 map "$ROOT/data/checker_torus.glb" "$squashed" -o x.json --surgery 5,9 && expect_stderr 'the source must have genus 0'
run 2 map "$c_shape" "$squashed" -o x.json --surgery 5,9,11 && expect_stderr 'surgery takes pairs of source vertices'

# --- make-samples: the genus-2 and genus-3 demo pairs ---------------------------------------------
# Per genus a textured source and a target of another shape; each pair maps certified, and --plot
# draws the relaxation's convergence curve.
if run 0 make-samples samples --texture-size 64; then
    for pair in "2 checker_genus2 bent_genus2" "3 checker_genus3 bent_genus3"; do
        read -r genus source target <<<"$pair"
        for mesh in "$source" "$target"; do
            if run 0 info "samples/$mesh.glb" --json; then
                json_check "r[\"genus\"] == $genus and r[\"components\"] == 1 and r[\"boundary_loops\"] == 0" \
                    'r["vertices"] < 5000'
            fi
        done
        if run 0 info "samples/$source.glb" --json; then
            json_check 'r["has_uvs"] is True and r["has_texture"] is True'
        fi
        checks=$((checks + 1))
        cmp -s "samples/$source.glb" "samples/$target.glb" && fail "make-samples wrote the same genus-$genus mesh twice"
        if run 0 transfer "samples/$source.glb" "samples/$target.glb" -o "genus${genus}_transfer.glb" \
            --report "genus${genus}_transfer.json" --plot "genus${genus}_curve.png"; then
            expect_stdout "convergence curve of [0-9]+ iterations in genus${genus}_curve.png"
            json_file_check "genus${genus}_transfer.json" 'r["construction"] == "hyperbolic"' \
                "r[\"genus\"] == $genus" 'r["certificate"]["bijective"] is True' \
                'r["certificate"]["flipped_triangles"] == 0' 'r["quality"]["flipped_triangles"] == 0' \
                'r["quality"]["bijective"] is True' 'r["iterations"] >= 1' \
                "r[\"plot\"] == \"genus${genus}_curve.png\""
        fi
    done
    # The README's pairing example: the sample pair's class, then the other handle order.
    if run 0 map samples/checker_genus2.glb samples/bent_genus2.glb -o m.json --report r.json &&
        run 0 map samples/checker_genus2.glb samples/bent_genus2.glb -o swapped.json --pairing 2,1 \
            --report swapped_report.json; then
        json_file_check r.json 'r["homotopy_class"]["pairing"] == r["homotopy_class"]["positional_pairing"]'
        json_file_check swapped_report.json 'r["homotopy_class"]["pairing"] == "2,1"' \
            'r["homotopy_class"]["origin"] == "caller"' 'r["certificate"]["bijective"] is True'
    fi
    # The plot: a PNG of the stated size (800 x 600) whose two panels carry curves. Decoded here
    # (zlib and the PNG row filters), then counted: pixels of the energy colour inside the upper
    # panel's frame and of the D' colours inside the lower one, and dark axis pixels.
    checks=$((checks + 1))
    "$PYTHON" - genus2_curve.png <<'PY' || fail "--plot did not draw the convergence curve"
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, header = 8, b"", None
while pos < len(data):
    length, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + length]
    if kind == b"IHDR":
        header = struct.unpack(">IIBBBBB", body)
    elif kind == b"IDAT":
        idat += body
    pos += 12 + length
width, height, depth, colour_type = header[:4]
assert (width, height) == (800, 600), (width, height)
assert depth == 8 and colour_type in (2, 6), header
channels = 3 if colour_type == 2 else 4
raw, stride, rows, previous = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
for y in range(height):
    kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - channels] if i >= channels else 0
        b, c = previous[i], previous[i - channels] if i >= channels else 0
        if kind == 1: line[i] = (line[i] + a) & 255
        elif kind == 2: line[i] = (line[i] + b) & 255
        elif kind == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif kind == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line)
    previous = line
def pixel(x, y):
    return tuple(rows[y][x * channels:x * channels + 3])
def count(colour, x0, y0, x1, y1):
    return sum(1 for y in range(y0, y1) for x in range(x0, x1) if pixel(x, y) == colour)
energy = count((30, 90, 200), 152, 40, 768, 248)
mean = count((20, 150, 60), 152, 330, 768, 538)
worst = count((210, 50, 30), 152, 330, 768, 538)
ink = count((30, 30, 30), 0, 0, 800, 600)
print("plot: energy %d, mean D' %d, max D' %d, ink %d pixels" % (energy, mean, worst, ink))
assert energy > 300 and mean > 300 and worst > 300 and ink > 2000
assert pixel(5, 5) == (255, 255, 255), "the background is not white"
PY
    # Genus 1 has no iterations to plot: an error before anything is written.
    run 1 transfer "$ROOT/data/checker_torus.glb" "$ROOT/data/squashed_torus.glb" -o no_plot.glb --plot no_plot.png &&
        expect_stderr 'not iterative'
    checks=$((checks + 1))
    [ ! -e no_plot.glb ] && [ ! -e no_plot.png ] || fail "a refused --plot still wrote output"
    run 2 transfer "samples/checker_genus2.glb" "samples/bent_genus2.glb" -o x.glb --plot curve.jpg &&
        expect_stderr 'png'
fi

# Every GLB the commands wrote passes the Khronos validator (when npm ci has installed it).
if [ -d "$ROOT/node_modules/gltf-validator" ]; then
    checks=$((checks + 1))
    node "$ROOT/tests/gltf_validate.mjs" transfer.glb baked.glb morph.glb torus_morph.glb torus_transfer.glb genus2_morph.glb pants.glb pants_g2.glb \
        samples/checker_genus2.glb samples/bent_genus3.glb genus2_transfer.glb genus3_transfer.glb || fail "the glTF validator rejected a GLB"
fi

# --- loops ------------------------------------------------------------------------------------
run 0 generate genus genus2.obj --genus 2 --resolution 24
if run 0 loops genus2.obj --kind system -o loops.json --cut disk2.obj --mesh loops_mesh.obj; then
    json_file_check loops.json 'r["genus"] == 2 and r["loop_count"] == 4 and len(r["loops"]) == 4' \
        'all(l["vertices"][0] == l["vertices"][-1] == r["base_vertex"] for l in r["loops"])' \
        'all(l["length"] > 0 for l in r["loops"])' 'len(r["cut"]["corners"]) == 8' \
        'sorted(s["partner"] for s in r["cut"]["sides"]) == list(range(8))' \
        'all(r["cut"]["sides"][s["partner"]]["partner"] == i for i, s in enumerate(r["cut"]["sides"]))' \
        'r["mesh_vertices"] >= r["vertices"]'
    # The cut surface is one disk: Euler characteristic 1, one boundary loop.
    if run 0 info disk2.obj --json; then
        json_check 'r["euler_characteristic"] == 1 and r["boundary_loops"] == 1 and r["components"] == 1'
    fi
    # The mesh the loops live on keeps the input's vertices first.
    checks=$((checks + 1))
    cmp -s <(grep "^v " genus2.obj | head -n 100) <(grep "^v " loops_mesh.obj | head -n 100) ||
        fail "loops --mesh reordered the input's vertices"
fi
if run 0 loops torus.obj --kind handle-tunnel -o handle_tunnel.json; then
    json_file_check handle_tunnel.json 'sorted(l["kind"] for l in r["loops"]) == ["handle", "tunnel"]'
fi
if run 0 loops ellipsoid.obj --kind homology -o sphere_loops.json; then
    json_file_check sphere_loops.json 'r["genus"] == 0 and r["loops"] == []'
fi
run 2 loops genus2.obj --kind pants -o x.json

# --- uniformize ----------------------------------------------------------------------------------
if run 0 uniformize torus.obj -o torus_layout.obj --report torus_layout.json; then
    json_file_check torus_layout.json 'r["genus"] == 1 and r["geometry"] == "flat"' 'r["converged"] is True' \
        'r["curvature_residual"] <= 1e-10' 'r["max_gluing_error"] < 1e-8' 'r["relation_error"] < 1e-8' \
        'len(r["sides"]) == 4'
    checks=$((checks + 1))
    [ "$(count_lines vt torus_layout.obj)" -gt 0 ] || fail "the torus layout has no vt lines"
fi
if run 0 uniformize genus2.obj -o genus2_layout.obj --report genus2_layout.json; then
    # Gauss-Bonnet for curvature -1: the hyperbolic area of a genus-2 surface is 4 pi.
    json_file_check genus2_layout.json 'r["geometry"] == "hyperbolic" and len(r["sides"]) == 8' \
        'abs(r["total_area"] / (4 * 3.141592653589793) - 1) < 1e-6' 'r["max_gluing_error"] < 1e-8' \
        'r["relation_error"] < 1e-8'
    checks=$((checks + 1))
    # The same from the written layout alone: each face's hyperbolic side lengths from its
    # Poincare-disk texture coordinates, its area by L'Huilier's formula.
    "$PYTHON" - <<'PY' || fail "uniformize: the layout's hyperbolic area is not 4 pi"
import cmath, math, sys
vt, area = [], 0.0
for line in open("genus2_layout.obj"):
    t = line.split()
    if t and t[0] == "vt":
        vt.append(complex(float(t[1]), float(t[2])))
    elif t and t[0] == "f":
        z = [vt[int(c.split("/")[1]) - 1] for c in t[1:4]]
        d = [2 * math.atanh(abs(z[k] - z[(k + 1) % 3]) / abs(1 - z[(k + 1) % 3].conjugate() * z[k])) for k in range(3)]
        s = sum(d) / 2
        area += 4 * math.atan(math.sqrt(max(0.0, math.tanh(s / 2) * math.tanh((s - d[0]) / 2) *
                                            math.tanh((s - d[1]) / 2) * math.tanh((s - d[2]) / 2))))
print("layout hyperbolic area / 4 pi - 1 = %.2e" % (area / (4 * math.pi) - 1))
sys.exit(0 if abs(area / (4 * math.pi) - 1) < 1e-8 else 1)
PY
    checks=$((checks + 1))
    cmp -s <(grep "^v " genus2.obj) <(grep "^v " genus2_layout.obj | head -n "$(count_lines v genus2.obj)") ||
        fail "uniformize changed the input's vertices or their order"
fi
run 1 uniformize ellipsoid.obj -o x.obj && expect_stderr 'genus 0.*sphere map'
# A torus on a jittered grid, angles up to 179 degrees: the mesh's own triangulation has no
# flat vertex-scaling metric, the intrinsic Delaunay one has, and the layout is still the mesh's.
"$PYTHON" - >jittered_torus.obj <<'EOF'
import math, random
random.seed(1)
nu, nv, jitter = 60, 20, 0.49
for j in range(nv):
    for i in range(nu):
        u = 2 * math.pi * (i + random.uniform(-jitter, jitter)) / nu
        v = 2 * math.pi * (j + random.uniform(-jitter, jitter)) / nv
        rho = 1.0 + 0.4 * math.cos(v)
        print("v %.17g %.17g %.17g" % (rho * math.cos(u), rho * math.sin(u), 0.4 * math.sin(v)))
index = lambda i, j: (j % nv) * nu + i % nu + 1
for j in range(nv):
    for i in range(nu):
        print("f %d %d %d" % (index(i, j), index(i + 1, j), index(i + 1, j + 1)))
        print("f %d %d %d" % (index(i, j), index(i + 1, j + 1), index(i, j + 1)))
EOF
if run 0 uniformize jittered_torus.obj -o jittered_layout.obj --report jittered_layout.json; then
    json_file_check jittered_layout.json 'r["converged"] is True' 'r["delaunay_flips"] > 0' \
        'r["inexact_edges"] == 0' 'r["max_gluing_error"] < 1e-8' 'r["surface_faces"] >= 2400'
fi
run 1 uniformize jittered_torus.obj --flips never -o x.obj --report never.json &&
    expect_stderr '[1-9][0-9]* faces beyond the triangle inequality' &&
    json_file_check never.json 'r["converged"] is False'
run 2 uniformize torus.obj --flips sometimes -o x.obj && expect_stderr 'auto, never, always'

# --- volmap -----------------------------------------------------------------------------------
# The boundary map x -> 2x + (1, 0, 0) is affine, so its harmonic extension is the same map.
run 0 generate icosphere ball.obj --resolution 3
"$PYTHON" - <<'PY'
out = open("ball2.obj", "w")
for line in open("ball.obj"):
    if line.startswith("v "):
        x, y, z = (float(t) for t in line.split()[1:4])
        out.write("v %.17g %.17g %.17g\n" % (2 * x + 1, 2 * y, 2 * z))
    else:
        out.write(line)
open("points.xyz", "w").write("0 0 0\n0.2 -0.1 0.3\n-0.4 0.1 0\n")
PY
if run 0 volmap ball.obj ball2.obj --eval points.xyz -o mapped.xyz --report volmap.json; then
    checks=$((checks + 1))
    "$PYTHON" - <<'PY' || fail "volmap: interior points are not mapped by the affine map"
import sys
pts = [[float(t) for t in l.split()] for l in open("points.xyz")]
out = [[float(t) for t in l.split()[:3]] for l in open("mapped.xyz")]
err = max(abs(o[i] - (2 * p[i] + (1 if i == 0 else 0))) for p, o in zip(pts, out) for i in range(3))
print("volmap affine error %.2e" % err)
# 1.5e-8 measured (the suite reaches 1e-6 and better on affine maps); the written digits are
# round-trip doubles, so this checks the solve, not the file format.
sys.exit(0 if len(out) == len(pts) and err < 1e-6 else 1)
PY
    json_file_check volmap.json 'r["energy"]["folded_samples"] == 0'
fi
run 1 volmap ball.obj torus.obj && expect_stderr 'vertices|vertex'

echo "test_cli_maps.sh: $checks checks, $failures failures"
[ "$failures" -eq 0 ]
