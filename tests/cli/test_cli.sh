#!/usr/bin/env bash
# The smap command line as a user meets it: `info` reports counts, topology and every problem
# (text and JSON), `convert` keeps vertex and face order through every format, and exit
# statuses are 0 (ok), 1 (bad input, one line on stderr) and 2 (usage).
#
#   tests/cli/test_cli.sh PATH/TO/smap
set -u
SMAP=${1:?usage: test_cli.sh PATH/TO/smap}
case $SMAP in /*) ;; *) SMAP=$PWD/$SMAP ;; esac  # the test runs in its own scratch directory
[ -x "$SMAP" ] || { echo "test_cli.sh: $SMAP is not an executable" >&2; exit 1; }
PYTHON=${PYTHON:-python3}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/smap-cli-test-XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1

source "$ROOT/tests/cli/cli_lib.sh"

# --- inputs ----------------------------------------------------------------------------------
cat >tetra.obj <<'EOF'
# closed tetrahedron, outward
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
vt 0 0
vt 1 0
vt 0 1
f 1/1 3/3 2/2
f 1/1 2/2 4/3
f 1/1 4/3 3/2
f 2/1 3/2 4/3
EOF
# three faces on edge (1, 2) (0-based (0, 1)); face order 2 also repeats a direction
cat >nonmanifold.obj <<'EOF'
v 0 0 0
v 1 0 0
v 0 1 0
v 0 -1 0
v 0 0 1
f 1 2 3
f 2 1 4
f 1 2 5
EOF
# two zero-area faces (vertices 5 and 6 lie on the line through 1 and 2)
cat >flat.obj <<'EOF'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
v 3 0 0
f 1 2 3
f 1 3 4
f 1 5 2
f 5 6 2
EOF
# the square with its second face flipped, plus an unreferenced vertex
cat >flipped.obj <<'EOF'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 9 9 9
f 1 2 3
f 1 4 3
EOF
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 ' >truncated.obj
printf 'this is not a mesh\n' >garbage.glb
"$PYTHON" - <<'EOF'
import math
n = 9
with open("moebius.obj", "w") as f:
    for i in range(n):
        t = 2 * math.pi * i / n
        c = (2 * math.cos(t), 2 * math.sin(t), 0.0)
        r = (math.cos(t / 2) * math.cos(t), math.cos(t / 2) * math.sin(t), math.sin(t / 2))
        for s in (0.5, -0.5):
            f.write("v %.17g %.17g %.17g\n" % tuple(c[k] + s * r[k] for k in range(3)))
    for i in range(n):
        t0, b0 = 2 * i + 1, 2 * i + 2
        t1, b1 = (2, 1) if i == n - 1 else (2 * i + 3, 2 * i + 4)
        f.write("f %d %d %d\nf %d %d %d\n" % (t0, b0, b1, t0, b1, t1))
EOF

# --- info on a valid mesh ----------------------------------------------------------------------
if run 0 info tetra.obj; then
    expect_stdout '^vertices +4$'
    expect_stdout '^edges +6$'
    expect_stdout '^faces +4$'
    expect_stdout '^euler characteristic +2$'
    expect_stdout '^genus +0$'
    expect_stdout '^orientable +yes$'
    expect_stdout '^uvs +yes$'
    expect_stdout '^valid +yes$'
fi
if run 0 info tetra.obj --json; then
    json_check 'r["valid"] is True and r["problems"] == [] and r["format"] != ""' \
        '(r["vertices"], r["edges"], r["faces"]) == (4, 6, 4)' \
        '(r["components"], r["boundary_loops"], r["euler_characteristic"], r["genus"]) == (1, 0, 2, 0)' \
        'r["orientable"] is True and r["has_uvs"] is True and r["has_texture"] is False' \
        'r["bounding_box"]["min"] == [0, 0, 0] and r["bounding_box"]["max"] == [1, 1, 1]' \
        'abs(r["bounding_box"]["diagonal"] - 3 ** 0.5) < 1e-12'
fi
if run 0 generate torus torus.obj --resolution 16 && run 0 info torus.obj --json; then
    json_check 'r["genus"] == 1 and r["euler_characteristic"] == 0 and r["boundary_loops"] == 0' \
        '2 * r["edges"] == 3 * r["faces"]'
fi

# --- info on invalid meshes: every problem, exit 1, one line on stderr -----------------------
if run 1 info nonmanifold.obj --json; then
    json_check 'r["valid"] is False and any(p["code"] == 25 and "(0, 1)" in p["message"] for p in r["problems"])' \
        'all(p["status"] and p["message"] for p in r["problems"])' \
        '(r["vertices"], r["edges"], r["faces"], r["components"]) == (5, 7, 3, 1)' \
        'r["euler_characteristic"] == 1 and r["genus"] is None and r["orientable"] is None'
fi
expect_stderr 'nonmanifold.obj'
if run 1 info nonmanifold.obj; then
    expect_stdout '^valid +no$'
    expect_stdout 'non-manifold edge: .*\(0, 1\)'
fi
if run 1 info flat.obj --json; then
    json_check '[p["code"] for p in r["problems"]] == [23, 23]' \
        '"face 2" in r["problems"][0]["message"] and "face 3" in r["problems"][1]["message"]'
fi
expect_stderr '2 problems'
if run 1 info flat.obj --json --max-problems 1; then
    json_check 'len(r["problems"]) == 1'
fi
if run 1 info moebius.obj --json; then
    json_check 'r["orientable"] is False and any(p["code"] == 27 for p in r["problems"])' \
        'r["euler_characteristic"] == 0 and r["boundary_loops"] is None'
fi
if run 1 info moebius.obj --json --repair; then
    json_check '[p["code"] for p in r["problems"]] == [28, 27] and "not orientable" in r["problems"][0]["message"]'
fi
if run 1 info flipped.obj --json; then
    json_check 'r["orientable"] is True and r["unreferenced_vertices"] == 1' \
        '[p["code"] for p in r["problems"]] == [27]'
fi
if run 0 info flipped.obj --json --repair; then
    json_check 'r["valid"] is True and len(r["repairs"]) >= 2 and r["vertices"] == 4'
fi

# --- unreadable input ----------------------------------------------------------------------
run 1 info missing.obj && expect_stderr 'missing.obj'
checks=$((checks + 1)); [ -s out.txt ] && fail "info on a missing file printed to stdout"
if run 1 info missing.obj --json; then json_check 'r["valid"] is False and r["problems"][0]["code"] == 10'; fi
if run 1 info truncated.obj --json; then json_check 'r["problems"][0]["code"] in (12, 13)'; fi
run 1 info garbage.glb
run 1 info tetra.stl && expect_stderr 'stl'

# --- usage errors --------------------------------------------------------------------------
run 2 info
run 2 info tetra.obj tetra.obj
run 2 info tetra.obj --bogus
run 2 info tetra.obj --max-problems many
run 2 info tetra.obj --weld-tolerance 0.1
run 2 convert tetra.obj
run 2 convert tetra.obj a.ply b.ply
run 2 convert tetra.obj out.ply --repair --weld-tolerance -1
run 2 no-such-command

# --- convert keeps vertex and face order through every format -----------------------------
if run 0 generate torus ring.obj --resolution 12; then
    prev=ring.obj
    for ext in ply off gltf glb obj; do
        run 0 convert "$prev" "chain.$ext" || break
        run 0 info "chain.$ext" >/dev/null
        prev="chain.$ext"
    done
    checks=$((checks + 1))
    "$PYTHON" - ring.obj chain.obj chain.off <<'EOF' || fail "convert chain changed vertices or faces"
import sys

def read_obj(path):
    v, f = [], []
    for line in open(path):
        p = line.split()
        if p and p[0] == "v":
            v.append(tuple(map(float, p[1:4])))
        elif p and p[0] == "f":
            f.append(tuple(int(x.split("/")[0]) - 1 for x in p[1:]))
    return v, f

def read_off(path):
    words = [w for line in open(path) for w in line.split("#")[0].split()]
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    values = words[4:]
    v = [tuple(map(float, values[3 * i:3 * i + 3])) for i in range(nv)]
    rest = values[3 * nv:]
    f = []
    i = 0
    for _ in range(nf):
        k = int(rest[i])
        f.append(tuple(map(int, rest[i + 1:i + 1 + k])))
        i += 1 + k
    return v, f

v0, f0 = read_obj(sys.argv[1])
scale = max(max(abs(c) for c in p) for p in v0)
for v, f in (read_obj(sys.argv[2]), read_off(sys.argv[3])):
    assert f == f0, "faces differ"
    assert len(v) == len(v0), "vertex count differs"
    # glTF stores float32: 2^-23 relative, with room for one more rounding in text
    err = max(max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(v, v0))
    assert err <= 2.5e-7 * scale, "positions moved by %g" % err
EOF
fi
# UVs survive OBJ -> GLB -> OBJ
if run 0 convert tetra.obj tetra.glb && run 0 convert tetra.glb tetra_back.obj && run 0 info tetra_back.obj --json; then
    json_check 'r["has_uvs"] is True and (r["vertices"], r["faces"]) == (4, 4)'
fi

# Textures: OBJ keeps the image beside the file (mtl + png), GLB embeds it; the bytes survive.
SAMPLE=$ROOT/data/checker_sphere.glb
if [ -f "$SAMPLE" ] && run 0 info "$SAMPLE" --json; then
    json_check 'r["has_uvs"] is True and r["has_texture"] is True and r["genus"] == 0' \
        'r["texture"]["width"] > 0 and r["texture"]["height"] > 0 and r["texture"]["bytes"] > 0'
    texture_bytes=$("$PYTHON" -c 'import json; print(json.load(open("out.txt"))["texture"]["bytes"])')
    if run 0 convert "$SAMPLE" textured.obj && run 0 convert textured.obj textured.glb &&
        run 0 convert textured.glb textured_again.obj && run 0 info textured.glb --json; then
        json_check "r['has_uvs'] is True and r['texture']['bytes'] == $texture_bytes"
        checks=$((checks + 1))
        cmp -s textured.png textured_again.png || fail "texture bytes changed through GLB"
    fi
fi

# --- convert refuses bad input and writes nothing -------------------------------------------
run 1 convert nonmanifold.obj bad.ply && expect_stderr 'non-manifold edge'
checks=$((checks + 1)); [ -e bad.ply ] && fail "convert wrote bad.ply for an invalid input"
run 1 convert tetra.obj tetra.stl
checks=$((checks + 1)); [ -e tetra.stl ] && fail "convert wrote a file in an unsupported format"
run 1 convert missing.obj out.ply && expect_stderr 'missing.obj'
run 1 convert flipped.obj fixed.ply
if run 0 convert flipped.obj fixed.ply --repair && run 0 info fixed.ply --json; then
    json_check 'r["valid"] is True and (r["vertices"], r["faces"], r["boundary_loops"]) == (4, 2, 1)'
fi

# --- load reports: glTF welding, OBJ warnings ------------------------------------------------
# Two tetrahedra touching at one point: distinct vertices in the file, so the GLB keeps them apart.
cat >touching.obj <<'EOF'
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
v 0 0 0
v -1 0 0
v 0 -1 0
v 0 0 -1
f 1 3 2
f 1 2 4
f 1 4 3
f 2 3 4
f 5 6 7
f 5 8 6
f 5 7 8
f 6 8 7
EOF
if run 0 convert touching.obj touching.glb && run 0 info touching.glb; then
    expect_stdout '^load +kept 2 vertices at 1 position apart'
    expect_stdout '^load +  vertices 0 and 4 share a position \(0, 0, 0\)$'
    expect_stdout '^vertices +8$'
    expect_stdout '^euler characteristic +4$'
    expect_stdout '^valid +yes$'
fi
if run 0 info touching.glb --json; then
    json_check 'r["valid"] is True and r["components"] == 2 and r["euler_characteristic"] == 4' \
        'r["welding"] == {"file_vertices": 8, "welded_vertices": 0, "kept_apart_positions": 1, "kept_apart": [[0, 4]]}' \
        'r["warnings"] == []'
fi
# A missing material library: the geometry loads, with a warning (info and every command).
{ echo "mtllib nowhere.mtl"; grep -v '^#' tetra.obj; } >unmaterialled.obj
if run 0 info unmaterialled.obj; then
    expect_stdout "^load +warning: OBJ line 1: material library 'nowhere.mtl' cannot be read"
    expect_stdout '^valid +yes$'
fi
if run 0 info unmaterialled.obj --json; then
    json_check 'len(r["warnings"]) == 1 and "nowhere.mtl" in r["warnings"][0] and r["welding"] is None' \
        '(r["vertices"], r["faces"], r["genus"]) == (4, 4, 0)'
fi
if run 0 convert unmaterialled.obj unmaterialled.off; then
    checks=$((checks + 1))
    grep -q "warning: unmaterialled.obj: .*nowhere.mtl" err.txt || fail "convert did not warn: $(cat err.txt)"
fi

# --- parameterizations: OBJ vt are the parameter points, in round-trip digits ---------------
if run 0 generate disk pdisk.obj --resolution 12 && run 0 param disk pdisk.obj -o pdisk_uv.obj; then
    checks=$((checks + 1))
    "$PYTHON" - pdisk_uv.obj <<'EOF' || fail "the disk layout's vt are not the unit disk in double precision"
import sys
vt = [tuple(float(x) for x in l.split()[1:3]) for l in open(sys.argv[1]) if l.startswith("vt ")]
radii = [(u * u + v * v) ** 0.5 for u, v in vt]
# the boundary (|vt| > 0.999) lies on the unit circle to double precision, not float
boundary = [r for r in radii if r > 0.999]
assert len(boundary) > 0 and max(abs(r - 1) for r in boundary) < 1e-15, boundary
EOF
fi

echo "test_cli.sh: $checks checks, $failures failures"
[ "$failures" -eq 0 ]
