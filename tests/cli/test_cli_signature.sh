#!/usr/bin/env bash
# The signature and comparison commands as a user meets them: `signature` writes one monotone
# signature per curve (and a PNG plot), `match-curves` finds the counterpart of every curve,
# `compare` and `compare-all` give a small distance for a rescaled copy, a symmetric matrix with a
# zero diagonal and a heat map, and bad curves and higher genus are one line on stderr.
#
#   tests/cli/test_cli_signature.sh PATH/TO/smap
set -u
SMAP=${1:?usage: test_cli_signature.sh PATH/TO/smap}
case $SMAP in /*) ;; *) SMAP=$PWD/$SMAP ;; esac
[ -x "$SMAP" ] || { echo "test_cli_signature.sh: $SMAP is not an executable" >&2; exit 1; }
PYTHON=${PYTHON:-python3}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/smap-cli-signature-XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1
source "$ROOT/tests/cli/cli_lib.sh"

# A uv sphere stretched along x: its parallels (rings of 32 vertices after the north pole) are
# curves with distinct signatures.
run 0 generate uv_sphere sphere.obj --resolution 32
"$PYTHON" - <<'PY'
import json
lines = open("sphere.obj").read().splitlines()
out = []
for l in lines:
    if l.startswith("v "):
        x, y, z = (float(t) for t in l.split()[1:4])
        l = "v %.17g %.17g %.17g" % (2 * x, y, z)
    out.append(l)
open("stretched.obj", "w").write("\n".join(out) + "\n")
ring = lambda band: [1 + (band - 1) * 32 + k for k in range(32)]
json.dump({"curves": [ring(4), ring(9)]}, open("curves.json", "w"))
json.dump({"curves": [ring(9), ring(4)]}, open("swapped.json", "w"))
json.dump({"curves": [ring(4)[:5] + ring(4)[6:]]}, open("broken.json", "w"))
PY

if run 0 signature stretched.obj curves.json -o sig.json --plot sig.png; then
    json_file_check sig.json 'len(r["curves"]) == 2' 'r["sample_count"] == 512' \
        'all(len(c["samples"]) == 512 for c in r["curves"])' \
        'all(all(b > a for a, b in zip(c["samples"], c["samples"][1:])) for c in r["curves"])' \
        'all(c["closed_surface"] and c["marker"] >= 0 for c in r["curves"])' \
        'all(abs(sum(c["density"]) / 512 - 1) < 1e-6 for c in r["curves"])'
    checks=$((checks + 1))
    head -c 8 sig.png | od -An -c | grep -q 'P   N   G' || fail "sig.png is not a PNG"
fi
if run 0 match-curves stretched.obj curves.json stretched.obj swapped.json -o match.json; then
    json_file_check match.json 'r["assignment"] == [1, 0]' 'len(r["cost"]) == 2 and len(r["cost"][0]) == 2' \
        'r["cost"][0][1] < 1e-6 and r["cost"][0][0] > 10 * r["cost"][0][1]'
fi
run 2 signature stretched.obj broken.json -o bad.json && expect_stderr 'curve 0: .*not joined by an edge'

# Polylines: the circle midway between parallels 4 and 5, through the midpoints of the edges
# between them (the plane section of the mesh, traced from the OBJ's faces), and parallel 4 given
# as a polyline of vertices, which is the vertex cycle: the same samples.
"$PYTHON" - <<'PY'
import json
v, faces = [], []
for l in open("stretched.obj"):
    t = l.split()
    if t and t[0] == "v":
        v.append([float(x) for x in t[1:4]])
    elif t and t[0] == "f":
        faces.append([int(x.split("/")[0]) - 1 for x in t[1:4]])
ring = lambda band: [1 + (band - 1) * 32 + k for k in range(32)]
z = 0.5 * (v[ring(4)[0]][2] + v[ring(5)[0]][2])
crossing = lambda a, b: (v[a][2] - z) * (v[b][2] - z) < 0
key = lambda a, b: (min(a, b), max(a, b))
segments = {}
for f in faces:
    on = [key(f[k], f[(k + 1) % 3]) for k in range(3) if crossing(f[k], f[(k + 1) % 3])]
    if len(on) == 2:
        segments.setdefault(on[0], []).append(on[1])
        segments.setdefault(on[1], []).append(on[0])
path, previous = [next(iter(segments))], None
while True:
    nxt = [e for e in segments[path[-1]] if e != previous][0]
    if nxt == path[0]:
        break
    previous = path[-1]
    path.append(nxt)
point = lambda e: {"edge": list(e), "t": (v[e[0]][2] - z) / (v[e[0]][2] - v[e[1]][2])}
json.dump({"curves": [{"points": [point(e) for e in path]}, ring(9)]}, open("polyline.json", "w"))
json.dump({"curves": [{"points": [{"vertex": i} for i in ring(4)]}]}, open("vertices.json", "w"))
json.dump({"curves": [ring(4)]}, open("cycle.json", "w"))
bad = [point(e) for e in path]
bad[1] = {"edge": [1, 200], "t": 0.5}
json.dump({"curves": [{"points": bad}]}, open("bad_polyline.json", "w"))
json.dump({"curves": [{"points": [{"vertex": 1}, {"edge": [1, 2]}]}]}, open("no_t.json", "w"))
PY
if run 0 signature stretched.obj polyline.json -o poly.json; then
    json_file_check poly.json 'len(r["curves"][0]["plus_angles"]) == 64' 'len(r["curves"][0]["minus_angles"]) == 64' \
        'all(b > a for a, b in zip(r["curves"][0]["plus_angles"], r["curves"][0]["plus_angles"][1:]))' \
        'len(r["curves"][1]["plus_angles"]) == 32' 'r["curves"][0]["marker"] < 32 * 15 + 2'
fi
if run 0 signature stretched.obj vertices.json -o vertices_sig.json && run 0 signature stretched.obj cycle.json -o cycle_sig.json; then
    checks=$((checks + 1))
    "$PYTHON" -c 'import json, sys; a = json.load(open("vertices_sig.json")); b = json.load(open("cycle_sig.json"))
sys.exit(0 if a["curves"][0]["samples"] == b["curves"][0]["samples"] else 1)' ||
        fail "a polyline of vertices does not give the vertex cycle's signature"
fi
# The polyline between parallels 4 and 5 is matched to parallel 4, parallel 9 to itself.
if run 0 match-curves stretched.obj polyline.json stretched.obj swapped.json -o poly_match.json; then
    json_file_check poly_match.json 'r["assignment"] == [1, 0]'
fi
# The Weil-Petersson-type metric matches them too; an unknown metric is a usage error.
if run 0 match-curves stretched.obj curves.json stretched.obj swapped.json -o wp_match.json --metric wp; then
    json_file_check wp_match.json 'r["assignment"] == [1, 0]' 'r["metric"] == "wp"' \
        'r["cost"][0][1] < 1e-6 and r["cost"][0][0] > 0.01'
fi
run 2 match-curves stretched.obj curves.json stretched.obj swapped.json -o bad.json --metric h1 &&
    expect_stderr 'metric must be l2 or wp, got h1'
run 2 signature stretched.obj bad_polyline.json -o bad.json &&
    expect_stderr 'curve 0: point 1 \(edge \(1, 200\) at t = 0.5\) is on no edge: vertices 1 and 200 are not joined'
run 1 signature stretched.obj no_t.json -o bad.json && expect_stderr 'curve 0 point 1 must be .+"edge": \[a, b\], "t": t'

# Comparison: a rescaled, re-triangulated sphere is close, an ellipsoid is not.
mkdir shapes
run 0 generate icosphere shapes/ball.obj --resolution 3
run 0 generate icosphere big_ball.obj --resolution 4 --radius 3
run 0 generate ellipsoid shapes/egg.obj --a 2 --b 1 --c 1
cp stretched.obj shapes/stretched.obj
if run 0 compare shapes/ball.obj big_ball.obj --report same.json && run 0 compare shapes/ball.obj shapes/egg.obj --report other.json; then
    json_file_check same.json 'r["distance"] >= 0' 'abs(r["distance"] ** 2 - r["energy"]) < 1e-9 * max(1, r["energy"])'
    checks=$((checks + 1))
    "$PYTHON" -c 'import json, sys; a = json.load(open("same.json")); b = json.load(open("other.json"))
sys.exit(0 if a["distance"] < 0.2 * b["distance"] else 1)' || fail "the rescaled copy is not much closer than the ellipsoid"
fi
if run 0 compare-all shapes -o matrix.csv --plot matrix.png; then
    checks=$((checks + 1))
    "$PYTHON" - <<'PY' || fail "matrix.csv is not a symmetric distance matrix with a zero diagonal"
import csv, sys
rows = list(csv.reader(open("matrix.csv")))
names = rows[0][1:]
d = [[float(x) for x in row[1:]] for row in rows[1:]]
ok = names == ["ball", "egg", "stretched"] and [row[0] for row in rows[1:]] == names
ok = ok and all(d[i][i] == 0 and d[i][j] == d[j][i] and (i == j or d[i][j] > 0) for i in range(3) for j in range(3))
sys.exit(0 if ok else 1)
PY
    checks=$((checks + 1))
    head -c 8 matrix.png | od -An -c | grep -q 'P   N   G' || fail "matrix.png is not a PNG"
fi
# Where the egg differs from the ball, as vertex colours: reddest at the egg's pointed ends (|x|
# near 2), bluest about its waist.
if run 0 compare shapes/egg.obj shapes/ball.obj --difference egg_difference.obj --report difference.json; then
    json_file_check difference.json 'r["difference"]["largest"] > 0' 'r["difference"]["mean"] < r["difference"]["largest"]'
    checks=$((checks + 1))
    "$PYTHON" - <<'PY' || fail "egg_difference.obj: the colours do not follow the egg's ends"
import sys
rows = [[float(x) for x in l.split()[1:]] for l in open("egg_difference.obj") if l.startswith("v ")]
# OBJ vertex colours: x y z r g b.
ends = [r for r in rows if abs(r[0]) > 1.8]
waist = [r for r in rows if abs(r[0]) < 0.2]
red = lambda rs: sum(r[3] for r in rs) / len(rs)
blue = lambda rs: sum(r[5] for r in rs) / len(rs)
sys.exit(0 if ends and waist and all(len(r) == 6 for r in rows) and red(ends) > red(waist) and blue(waist) > blue(ends) else 1)
PY
fi
run 1 compare shapes/ball.obj shapes/egg.obj --difference out.xyz && expect_stderr 'unknown mesh format'
run 0 generate torus torus.obj
run 1 compare shapes/ball.obj torus.obj && expect_stderr 'the shapes have genus 0 and 1'
# Genus 1 on the flat torus, genus 2 on the canonical surface: a re-triangulated copy is much
# closer than another shape, and the report names the domain and the alignment.
run 0 generate torus fine_torus.obj --resolution 72
run 0 generate torus thin_torus.obj --minor-radius 0.25
if run 0 compare torus.obj fine_torus.obj --report torus_same.json && run 0 compare torus.obj thin_torus.obj --report torus_other.json; then
    json_file_check torus_same.json 'r["domain"] == "flat torus"' 'r["genus"] == 1' 'len(r["lattice_change"]) == 2' \
        'r["domain_maps_converged"]'
    checks=$((checks + 1))
    "$PYTHON" -c 'import json, sys; a = json.load(open("torus_same.json")); b = json.load(open("torus_other.json"))
sys.exit(0 if a["distance"] < 0.2 * b["distance"] else 1)' || fail "the re-triangulated torus is not much closer than the thin one"
fi
run 0 generate genus slab.obj --genus 2 --resolution 48
run 0 generate genus fine_slab.obj --genus 2 --resolution 72
if run 0 compare slab.obj fine_slab.obj --report slab_same.json --difference slab_difference.obj; then
    json_file_check slab_same.json 'r["domain"] == "canonical genus-2 surface"' 'r["symmetry"] in ("identity", "half turn about x", "half turn about y", "half turn about z")' \
        'len(r["pairings"]) == 2' 'r["difference"]["largest"] > 0'
fi
mkdir mixed
cp torus.obj mixed/ && cp shapes/ball.obj mixed/
run 1 compare-all mixed -o mixed.csv && expect_stderr 'must share one genus.+ball.obj has genus 0 and torus.obj genus 1'
run 1 signature torus.obj curves.json -o bad.json && expect_stderr 'genus 1'

echo "test_cli_signature.sh: $checks checks, $failures failures"
[ "$failures" -eq 0 ]
