#!/usr/bin/env python3
"""Generated hard cases for the corpus stage: closed surfaces of genus >= 1 with the
features that break uniformization and loops on real meshes, written as OFF files with a README
table in the corpus's own format, so that tests/corpus/run.sh judges them like the real ones.

    hard_cases.py DIR [SMAP]      SMAP (the command) makes the genus >= 2 bases: `smap generate genus`

What each is:
  needle-torus        a torus of revolution sampled 240 x 8: triangles 12 times longer than wide
  jittered-torus      a 60 x 20 torus whose vertices slide up to 0.49 cells along the rings: angles near 180 degrees
  fan-torus           rings of 96 and 4 vertices alternating: fans of 24 slivers at every coarse vertex
  uneven-torus        ring spacing growing geometrically (ratio 1.25): cells from 1e-3 to 1 of the largest
  thin-torus          a tube of radius 0.02 about a unit circle, 200 x 6: a long, thin handle
  needle-genus2       smap's genus-2 surface with a vertex pushed onto an edge of every fifth face (0.2% off it)
  uneven-genus3       smap's genus-3 surface with three rounds of centroid insertion on the faces with x > 0
  holed-torus         a 60 x 20 torus with two holes (one vertex's faces each), outside and inside the ring
  holed-genus2        smap's genus-2 surface with three holes, at both ends and beside a handle
Only the standard library; deterministic (fixed seeds).
"""
import math
import os
import random
import subprocess
import sys
import tempfile


def write_off(path, vertices, faces):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for v in vertices:
            out.write("%.17g %.17g %.17g\n" % tuple(v))
        for f in faces:
            out.write("3 %d %d %d\n" % tuple(f))


def read_off(path):
    tokens = [t for line in open(path) for t in line.split("#")[0].split()]
    assert tokens[0] == "OFF"
    nv, nf = int(tokens[1]), int(tokens[2])
    at = 4
    vertices = []
    for _ in range(nv):
        vertices.append([float(x) for x in tokens[at:at + 3]])
        at += 3
    faces = []
    for _ in range(nf):
        k = int(tokens[at])
        faces.append([int(x) for x in tokens[at + 1:at + 1 + k]])
        at += 1 + k
    return vertices, faces


def torus_point(major, minor, u, v):
    return [(major + minor * math.cos(v)) * math.cos(u), (major + minor * math.cos(v)) * math.sin(u), minor * math.sin(v)]


def ring_strip(ring_a, ring_b, angles_a, angles_b):
    """Triangles between two closed rings (vertex ids with increasing angles in [0, 2 pi)), zipped
    by angle: oriented like the grid torus's quads (ring_a, then ring_b further along u)."""
    faces = []
    i = j = 0
    na, nb = len(ring_a), len(ring_b)
    while i < na or j < nb:
        next_a = angles_a[(i + 1) % na] + (2 * math.pi if i + 1 >= na else 0) if i < na else math.inf
        next_b = angles_b[(j + 1) % nb] + (2 * math.pi if j + 1 >= nb else 0) if j < nb else math.inf
        a, b = ring_a[i % na], ring_b[j % nb]
        if next_a <= next_b:
            faces.append([a, ring_a[(i + 1) % na], b])
            i += 1
        else:
            faces.append([a, ring_b[(j + 1) % nb], b])
            j += 1
    return faces


def torus_of_rings(major, minor, ring_u, ring_v):
    """Rings at the major angles ring_u, ring k sampled at the minor angles ring_v[k]."""
    vertices, rings = [], []
    for u, vs in zip(ring_u, ring_v):
        rings.append(list(range(len(vertices), len(vertices) + len(vs))))
        vertices += [torus_point(major, minor, u, v) for v in vs]
    faces = []
    for k in range(len(rings)):
        n = (k + 1) % len(rings)
        faces += ring_strip(rings[k], rings[n], ring_v[k], ring_v[n])
    return vertices, faces


def grid_torus(major, minor, nu, nv, jitter=0.0, seed=1):
    rng = random.Random(seed)
    ring_u = [2 * math.pi * i / nu for i in range(nu)]
    ring_v = []
    for _ in range(nu):
        ring_v.append([2 * math.pi * (j + jitter * (2 * rng.random() - 1)) / nv for j in range(nv)])
    return torus_of_rings(major, minor, ring_u, ring_v)


def uneven_torus():
    steps = [1.25 ** k for k in range(30)]
    total = sum(steps)
    ring_u, at = [], 0.0
    for s in steps:
        ring_u.append(2 * math.pi * at / total)
        at += s
    return torus_of_rings(1.0, 0.4, ring_u, [[2 * math.pi * j / 16 for j in range(16)] for _ in ring_u])


def fan_torus():
    ring_u = [2 * math.pi * i / 24 for i in range(24)]
    ring_v = [[2 * math.pi * j / (96 if i % 2 == 0 else 4) + (0.3 if i % 2 else 0.0) for j in range(96 if i % 2 == 0 else 4)]
              for i in range(24)]
    return torus_of_rings(1.0, 0.4, ring_u, ring_v)


def needles_on_edges(vertices, faces, every, offset):
    """Every `every`-th face gets a vertex `offset` (in barycentric weight) off the middle of its
    first edge: three triangles, one a sliver with an angle near 180 degrees."""
    vertices, out = [list(v) for v in vertices], []
    for index, (a, b, c) in enumerate(faces):
        if index % every:
            out.append([a, b, c])
            continue
        w = [0.5 - offset / 2, 0.5 - offset / 2, offset]
        vertices.append([w[0] * vertices[a][k] + w[1] * vertices[b][k] + w[2] * vertices[c][k] for k in range(3)])
        p = len(vertices) - 1
        out += [[a, b, p], [b, c, p], [c, a, p]]
    return vertices, out


def centroid_rounds(vertices, faces, rounds, select):
    vertices = [list(v) for v in vertices]
    for _ in range(rounds):
        out = []
        for a, b, c in faces:
            centre = [(vertices[a][k] + vertices[b][k] + vertices[c][k]) / 3 for k in range(3)]
            if not select(centre):
                out.append([a, b, c])
                continue
            vertices.append(centre)
            p = len(vertices) - 1
            out += [[a, b, p], [b, c, p], [c, a, p]]
        faces = out
    return vertices, faces


def with_holes(vertices, faces, points):
    """The faces around the vertex nearest each point removed, and that vertex with them."""
    def nearest(p):
        return min(range(len(vertices)), key=lambda v: sum((a - b) ** 2 for a, b in zip(vertices[v], p)))
    centres = {nearest(p) for p in points}
    kept = [f for f in faces if not centres & set(f)]
    new_index, out = {}, []
    for v in range(len(vertices)):
        if v not in centres:
            new_index[v] = len(out)
            out.append(vertices[v])
    return out, [[new_index[v] for v in f] for f in kept]


def generated_genus(smap, genus, resolution):
    with tempfile.TemporaryDirectory() as scratch:
        path = os.path.join(scratch, "genus.off")
        subprocess.run([smap, "generate", "genus", path, "--genus", str(genus), "--resolution", str(resolution)],
                       check=True, stdout=subprocess.DEVNULL)
        return read_off(path)


def main(argv):
    if len(argv) not in (2, 3):
        sys.stderr.write(__doc__)
        return 2
    folder = argv[1]
    os.makedirs(folder, exist_ok=True)
    cases = [
        ("needle-torus", 1, grid_torus(1.0, 0.4, 240, 8)),
        ("jittered-torus", 1, grid_torus(1.0, 0.4, 60, 20, jitter=0.49)),
        ("fan-torus", 1, fan_torus()),
        ("uneven-torus", 1, uneven_torus()),
        ("thin-torus", 1, grid_torus(1.0, 0.02, 200, 6)),
        ("holed-torus", 1, with_holes(*grid_torus(1.0, 0.4, 60, 20), [[1.4, 0.0, 0.0], [-0.6, 0.0, 0.0]])),
    ]
    if len(argv) == 3:
        smap = argv[2]
        cases.append(("needle-genus2", 2, needles_on_edges(*generated_genus(smap, 2, 24), every=5, offset=0.002)))
        cases.append(("uneven-genus3", 3, centroid_rounds(*generated_genus(smap, 3, 24), rounds=3,
                                                          select=lambda p: p[0] > 0)))
        cases.append(("holed-genus2", 2, with_holes(*generated_genus(smap, 2, 24),
                                                    [[-2.0, 0.0, 0.5], [2.0, 0.0, -0.5], [-1.0, 1.0, 0.5]])))
    rows = []
    for name, genus, (vertices, faces) in cases:
        write_off(os.path.join(folder, name + ".off"), vertices, faces)
        holes = 2 if name == "holed-torus" else 3 if name == "holed-genus2" else 0
        rows.append("| %s.off | %d | %d | %d | 1 | valid |" % (name, len(vertices), genus, holes))
    with open(os.path.join(folder, "README.md"), "w") as out:
        out.write("# Generated hard cases (tests/corpus/hard_cases.py)\n\n")
        out.write("| file | vertices | genus | boundaries | components | status |\n|---|---|---|---|---|---|\n")
        out.write("\n".join(rows) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
