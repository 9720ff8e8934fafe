#!/usr/bin/env python3
"""The corpus stage's planning and judging (tests/corpus/run.sh runs the commands).

    corpus.py info-jobs MESH_DIR          the info job of every mesh, one per line: "SEQ MESH info"
    corpus.py plan MESH_DIR WORK [--no-volmap]  the other jobs, from the info answers in WORK:
                                          "SEQ MESH OPERATION [OTHER]"
    corpus.py volmap-input SRC.off TGT.off POINTS.xyz EXPECTED.json
    corpus.py table MESH_DIR WORK         the table; exit status 1 if any row FAILs

The expectations come from two places that do not depend on the code under test: the corpus
README (each file's vertices, genus, boundary loops, components, or the problem that makes it
invalid) and mathematics (a map of a mesh onto itself is the identity; the harmonic extension
of an affine boundary map is that affine map). Everything else is read from the JSON reports
the commands write. Only the standard library: the stage must run wherever smap builds.
"""
import json
import math
import os
import random
import re
import sys

# Operations in the order the table lists them for one mesh.
OPERATIONS = ["info", "param-disk", "param-annulus", "param-sphere", "uniformize", "loops", "decompose", "pants-self", "map-self",
              "map-other", "transfer", "volmap", "invalid-param"]

# A map of a mesh onto itself must send every vertex to itself. The library's own bijectivity
# verdict allows a round trip of 1e-6 of the diagonal; a vertex that lands within 1e-6 (in
# barycentric weight) of itself is the identity to the same precision.
IDENTITY_TOLERANCE = 1e-6
# Genus >= 2: the discrete harmonic self-map is the identity up to the discretization, measured
# as the mean distance of vertex images from the vertices over the bounding-box diagonal.
HYPERBOLIC_IDENTITY_TOLERANCE = 1e-2
# Round trips of maps between real meshes within 0.5% of the diagonal.
ROUND_TRIP_TOLERANCE = 5e-3
# An affine boundary map reproduced at interior points to 1e-5 of the model's size.
AFFINE_TOLERANCE = 1e-5
# The affine map of the volmap check: orientation preserving (det about 1.1), neither a
# similarity nor axis-aligned, so no special structure of the solver can make it easy.
AFFINE_MATRIX = [[1.05, 0.10, -0.04], [0.03, 0.95, 0.08], [-0.06, 0.02, 1.10]]
AFFINE_SHIFT = [0.05, -0.02, 0.03]  # times the bounding-box diagonal
INTERIOR_POINTS = 200
# The MFS matrix is dense: its memory grows as n^2 and its factorization as n^3 in the boundary
# vertices (today 3k take 4 s on an idle core, 5k about 20 s, 8k over 10 minutes on a loaded
# machine; 50k would need 10 GB). Larger closed meshes get a row saying they were skipped;
# CORPUS_VOLMAP_MAX_VERTICES=1000000 runs them all.
VOLMAP_MAX_VERTICES = int(os.environ.get("CORPUS_VOLMAP_MAX_VERTICES", "6000"))

# A message names the element that is wrong: an indexed vertex, face, edge or line, a count of
# them, or a quoted name.
ELEMENT_PATTERN = re.compile(
    r"\b(vertex|vertices|face|faces|edge|edges|line|triangle|triangles|component|components)\b\s*[(#]?\s*\d"
    r"|\d+\s+(vertices|faces|edges)\b|'[^']+'")


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def read_text(path):
    try:
        with open(path, errors="replace") as f:
            return f.read()
    except OSError:
        return ""


# --- the corpus README ----------------------------------------------------------------------

def readme_table(mesh_dir):
    """{file: {vertices, genus, boundaries, components, status}} from the README's table."""
    rows = {}
    for line in read_text(os.path.join(mesh_dir, "README.md")).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 6 or cells[0] in ("file", "") or cells[0].startswith("---"):
            continue
        def number(text):
            return int(text) if re.fullmatch(r"\d+", text) else None
        rows[cells[0]] = {"vertices": number(cells[1]), "genus": number(cells[2]), "boundaries": number(cells[3]),
                          "components": number(cells[4]), "status": cells[5]}
    return rows


def mesh_files(mesh_dir):
    return sorted(f for f in os.listdir(mesh_dir)
                  if os.path.splitext(f)[1].lower() in (".obj", ".off", ".ply", ".gltf", ".glb"))


# --- meshes as smap writes them -------------------------------------------------------------

def read_off(path):
    """Vertices and triangles of an OFF file written by `smap convert` (one line per element)."""
    with open(path) as f:
        lines = [l for l in (line.split("#")[0].strip() for line in f) if l]
    counts = lines[1].split()
    nv, nf = int(counts[0]), int(counts[1])
    vertices = [tuple(float(x) for x in lines[2 + i].split()[:3]) for i in range(nv)]
    faces = [tuple(int(x) for x in lines[2 + nv + i].split()[1:4]) for i in range(nf)]
    return vertices, faces


def write_off(path, vertices, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for v in vertices:
            f.write("%r %r %r\n" % v)
        for t in faces:
            f.write("3 %d %d %d\n" % t)


def read_obj_layout(path):
    """Positions, and faces as lists of (vertex, texture coordinates or None) per corner."""
    positions, uvs, faces = [], [], []
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                positions.append(tuple(float(x) for x in p[1:4]))
            elif p[0] == "vt":
                uvs.append((float(p[1]), float(p[2])))
            elif p[0] == "f":
                corners = []
                for c in p[1:]:
                    fields = c.split("/")
                    uv = uvs[int(fields[1]) - 1] if len(fields) > 1 and fields[1] else None
                    corners.append((int(fields[0]) - 1, uv))
                faces.append(corners)
    return positions, faces


def dilatation(triangle, image):
    """D' of the affine map of a 3D triangle onto a planar one: the ratio of the singular values
    of its Jacobian (infinite for a collapsed image)."""
    p0, p1, p2 = triangle
    e1 = [p1[k] - p0[k] for k in range(3)]
    e2 = [p2[k] - p0[k] for k in range(3)]
    l1 = math.sqrt(sum(x * x for x in e1))
    n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
    twice_area = math.sqrt(sum(x * x for x in n))
    if l1 == 0 or twice_area == 0:
        return math.inf, 0.0
    # The triangle in its own plane: (0, 0), (l1, 0), (bx, by).
    bx, by = sum(e1[k] * e2[k] for k in range(3)) / l1, twice_area / l1
    (u0, v0), (u1, v1), (u2, v2) = image
    # J maps (l1, 0) to (u1 - u0, v1 - v0) and (bx, by) to (u2 - u0, v2 - v0).
    j00, j10 = (u1 - u0) / l1, (v1 - v0) / l1
    j01, j11 = (u2 - u0 - j00 * bx) / by, (v2 - v0 - j10 * bx) / by
    q = math.hypot((j00 + j11) / 2, (j10 - j01) / 2)
    r = math.hypot((j00 - j11) / 2, (j10 + j01) / 2)
    return ((q + r) / abs(q - r) if q != r else math.inf), twice_area / 2


def bounding_box(vertices):
    lo = [min(v[k] for v in vertices) for k in range(3)]
    hi = [max(v[k] for v in vertices) for k in range(3)]
    return lo, hi, math.dist(lo, hi)


# --- interior points of a closed surface ----------------------------------------------------

def inside_test(vertices, faces):
    """A function telling whether a point is inside the closed surface: the parity of the
    crossings of the ray from it along +x, with the triangles bucketed by their (y, z) boxes."""
    lo, hi, _ = bounding_box(vertices)
    cells = max(1, int(math.sqrt(len(faces) / 4)))
    sy = (hi[1] - lo[1]) / cells or 1.0
    sz = (hi[2] - lo[2]) / cells or 1.0
    buckets = {}
    for t in faces:
        a, b, c = (vertices[i] for i in t)
        y0, y1 = min(a[1], b[1], c[1]), max(a[1], b[1], c[1])
        z0, z1 = min(a[2], b[2], c[2]), max(a[2], b[2], c[2])
        for i in range(int((y0 - lo[1]) / sy), int((y1 - lo[1]) / sy) + 1):
            for j in range(int((z0 - lo[2]) / sz), int((z1 - lo[2]) / sz) + 1):
                buckets.setdefault((i, j), []).append((a, b, c))

    def inside(p):
        crossings = 0
        for a, b, c in buckets.get((int((p[1] - lo[1]) / sy), int((p[2] - lo[2]) / sz)), ()):
            # Barycentric coordinates of (p.y, p.z) in the triangle's projection to the yz-plane.
            d = (b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2])
            if d == 0:
                continue
            u = ((p[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (p[2] - a[2])) / d
            w = ((b[1] - a[1]) * (p[2] - a[2]) - (p[1] - a[1]) * (b[2] - a[2])) / d
            if u < 0 or w < 0 or u + w > 1:
                continue
            if a[0] + u * (b[0] - a[0]) + w * (c[0] - a[0]) > p[0]:
                crossings += 1
        return crossings % 2 == 1
    return inside


def affine(p, diagonal):
    return tuple(sum(AFFINE_MATRIX[r][k] * p[k] for k in range(3)) + AFFINE_SHIFT[r] * diagonal for r in range(3))


def volmap_input(source_off, target_off, points_path, expected_path):
    vertices, faces = read_off(source_off)
    lo, hi, diagonal = bounding_box(vertices)
    write_off(target_off, [affine(v, diagonal) for v in vertices], faces)
    inside = inside_test(vertices, faces)
    generator = random.Random(13)  # fixed: the same points on every run
    points = []
    for _ in range(100 * INTERIOR_POINTS):
        p = tuple(lo[k] + (hi[k] - lo[k]) * generator.random() for k in range(3))
        if inside(p):
            points.append(p)
            if len(points) == INTERIOR_POINTS:
                break
    with open(points_path, "w") as f:
        f.writelines("%r %r %r\n" % p for p in points)
    with open(expected_path, "w") as f:
        json.dump({"diagonal": diagonal, "points": points, "expected": [affine(p, diagonal) for p in points]}, f)


# --- the plan -------------------------------------------------------------------------------

def info_of(work, mesh):
    return read_json(os.path.join(work, "jobs", job_id(mesh, "info"), "stdout"))


def job_id(mesh, operation):
    return "%s.%02d" % (mesh, OPERATIONS.index(operation))


def plan(mesh_dir, work, volmap=True):
    expected = readme_table(mesh_dir)
    classes = {}  # (genus, boundaries) -> meshes of that topology, for the maps between two meshes
    jobs = []
    for mesh in mesh_files(mesh_dir):
        info = info_of(work, mesh)
        readme_valid = expected.get(mesh, {}).get("status") == "valid"
        if not (info and info.get("valid")):
            if not readme_valid:
                jobs.append((mesh, "invalid-param"))
            continue
        genus, boundaries = info.get("genus"), info.get("boundary_loops")
        if genus is None or info.get("components") != 1:
            continue
        classes.setdefault((genus, boundaries), []).append(mesh)
        if genus == 0 and boundaries == 1:
            jobs.append((mesh, "param-disk"))
        elif genus == 0 and boundaries == 2:
            jobs.append((mesh, "param-annulus"))
        elif genus == 0 and boundaries == 0:
            jobs.append((mesh, "param-sphere"))
        if boundaries == 0 and genus >= 1:
            jobs += [(mesh, "uniformize"), (mesh, "loops")]
        # Pants decompositions of what needs no markers but a closed torus's one (vertex 0):
        # genus >= 1, and genus 0 with three boundaries or more.
        if boundaries == 0 and genus == 1:
            jobs.append((mesh, "decompose", "0"))
        elif genus >= 1 or boundaries >= 3:
            jobs.append((mesh, "decompose"))
        # The pants map of every genus >= 1 mesh onto itself (a closed torus through vertex 0).
        if genus >= 1:
            jobs.append((mesh, "pants-self", "0") if genus == 1 and boundaries == 0 else (mesh, "pants-self"))
        # The CLI maps closed surfaces of every genus (sphere maps, flat tori, hyperbolic maps).
        if boundaries == 0:
            jobs.append((mesh, "map-self"))
        if boundaries == 0 and volmap:
            jobs.append((mesh, "volmap") if info["vertices"] <= VOLMAP_MAX_VERTICES else (mesh, "volmap", "skip"))
    for (genus, boundaries), members in sorted(classes.items()):
        if boundaries != 0:
            continue
        # Different shapes of genus >= 2 need the 4g-gon initial map; by proximity only copies map.
        if len(members) > 1 and genus <= 1:
            for i, mesh in enumerate(members):
                jobs.append((mesh, "map-other", members[(i + 1) % len(members)]))
        # One transfer per genus: from a mesh with texture coordinates, or (none has any) from
        # the uniformization layout, which carries them, of the first mesh onto itself.
        with_uvs = [m for m in members if info_of(work, m).get("has_uvs")]
        if with_uvs:
            source = with_uvs[0]
            target = next((m for m in members if m != source), source)
            jobs.append((target, "transfer", source))
        elif genus >= 1:
            jobs.append((members[0], "transfer", "layout:" + members[0]))
    for job in sorted(jobs, key=lambda j: job_id(j[0], j[1])):
        print(job_id(job[0], job[1]), *job)


# --- verdicts -------------------------------------------------------------------------------

class Row:
    def __init__(self, mesh_dir, mesh, operation, directory):
        self.mesh, self.operation, self.directory = mesh, operation, directory
        self.mesh_path = os.path.join(mesh_dir, mesh)
        self.rc = int(read_text(os.path.join(directory, "rc")).strip() or -1)
        self.seconds = read_text(os.path.join(directory, "seconds")).strip() or "-"
        self.label = read_text(os.path.join(directory, "label")).strip() or operation
        self.stderr = read_text(os.path.join(directory, "stderr"))
        self.report = read_json(os.path.join(directory, "report.json"))
        self.dilatation = None
        self.flips = None
        self.failures = []
        self.verdict = None

    def file(self, name):
        return os.path.join(self.directory, name)

    def require(self, condition, reason):
        if not condition:
            self.failures.append(reason)
        return condition

    def first_error(self):
        lines = [l for l in self.stderr.splitlines() if l.strip()]
        message = lines[-1] if lines else "no message"
        return message if len(message) <= 200 else message[:197] + "..."

    def succeeded(self):
        if self.rc == 124:
            self.failures.append("timed out after %s s" % self.seconds)
            return False
        if self.rc != 0:
            self.failures.append("exit %d: %s" % (self.rc, self.first_error()))
            return False
        if self.report is None:
            self.failures.append("no report written")
            return False
        return True


def field(report, *path):
    for key in path:
        if not isinstance(report, dict) or key not in report:
            return None
        report = report[key]
    return report


def judge_info(row, readme):
    info = read_json(row.file("stdout"))
    expected = readme.get(row.mesh)
    if expected is None:
        row.failures.append("not in the corpus README")
        return
    if expected["status"] != "valid":
        judge_expected_error(row, expected["status"])
        if info is not None and info.get("valid"):
            row.failures.append("README says invalid (%s), info says valid" % expected["status"])
        return
    if not row.require(row.rc == 0 and info is not None and info.get("valid"),
                       "exit %d: %s" % (row.rc, row.first_error())):
        return
    for key, name in (("vertices", "vertices"), ("genus", "genus"), ("boundaries", "boundary_loops"),
                      ("components", "components")):
        if expected[key] is not None:
            row.require(info.get(name) == expected[key], "%s %s, README %s" % (key, info.get(name), expected[key]))


def judge_expected_error(row, status):
    # One line says what is wrong; warnings (a missing material library) may come before it.
    lines = [l for l in row.stderr.splitlines() if l.strip() and "warning" not in l.lower()]
    if row.rc == 124:
        row.failures.append("timed out after %s s" % row.seconds)
        return
    row.require(row.rc == 1, "exit %d where 1 is expected (README: %s)" % (row.rc, status))
    row.require(len(lines) == 1, "%d lines of message where one is expected" % len(lines))
    row.require(bool(lines) and ELEMENT_PATTERN.search(lines[0]), "message names no element: %s" % row.first_error())
    if not row.failures:
        # The message without the command's name and the folder of the file.
        message = lines[0].split(": ", 1)[-1].replace(os.path.dirname(row.mesh_path) + "/", "")
        row.verdict = "expected-error: " + message


def judge_conformal(row):
    if not row.succeeded():
        return
    d = row.report.get("distortion", {})
    row.dilatation = d.get("mean_dilatation")
    row.flips = d.get("flipped_triangles")
    row.require(row.flips == 0, "%s flipped triangles" % row.flips)
    row.require(d.get("degenerate_triangles") == 0, "%s degenerate triangles" % d.get("degenerate_triangles"))
    row.require(d.get("boundary_injective") is not False, "boundary not injective")
    row.require(d.get("bijective") is True, "not bijective")
    row.require(row.report.get("converged") is not False, "not converged (residual %s)" % row.report.get("residual"))


def layout_measures(layout_path, hyperbolic):
    """Of the layout: triangles oriented against the majority, triangles of zero area, the
    area-weighted mean D' of the non-degenerate ones, and the largest |z| (hyperbolic).
    Hyperbolic triangles are oriented as their vertices' images in the Klein model, where
    geodesics are straight; D' is taken in the Poincare model, which is conformal, so it is the
    angle distortion up to the triangles' size."""
    positions, faces = read_obj_layout(layout_path)
    areas, weighted, total = [], 0.0, 0.0
    radius = 0.0
    for face in faces:
        if len(face) != 3 or any(uv is None for _, uv in face):
            return None
        image = [uv for _, uv in face]
        radius = max([radius] + [math.hypot(u, v) for u, v in image])
        points = image
        if hyperbolic:
            points = [(2 * u / (1 + u * u + v * v), 2 * v / (1 + u * u + v * v)) for u, v in image]
        (ax, ay), (bx, by), (cx, cy) = points
        areas.append((bx - ax) * (cy - ay) - (cx - ax) * (by - ay))
        d, area = dilatation([positions[v] for v, _ in face], image)
        if math.isfinite(d):
            weighted += d * area
            total += area
    majority = 1 if sum(areas) >= 0 else -1
    return {"flipped": sum(1 for a in areas if a * majority < 0), "degenerate": sum(1 for a in areas if a == 0),
            "mean_dilatation": weighted / total if total > 0 else math.nan, "radius": radius}


def judge_uniformize(row):
    if not row.succeeded():
        return
    r = row.report
    row.require(r.get("converged") is True, "not converged (residual %s)" % r.get("curvature_residual"))
    row.require(r.get("inexact_edges", 0) == 0, "%s mesh edges not straight in the layout" % r.get("inexact_edges"))
    hyperbolic = r.get("geometry") == "hyperbolic"
    if not row.require(os.path.exists(row.file("layout.obj")), "no layout written"):
        return
    layout = layout_measures(row.file("layout.obj"), hyperbolic)
    if not row.require(layout is not None, "layout has faces without texture coordinates"):
        return
    row.flips = layout["flipped"]
    row.dilatation = layout["mean_dilatation"]
    row.require(row.flips == 0, "%d layout triangles flipped" % row.flips)
    row.require(layout["degenerate"] == 0, "%d layout triangles of zero area" % layout["degenerate"])
    if hyperbolic:
        row.require(layout["radius"] < 1, "layout leaves the Poincare disk (|z| %.6g)" % layout["radius"])


def vertex_normals(vertices, faces):
    """Area-weighted vertex normals pointing out of the enclosed solid."""
    normals = [[0.0, 0.0, 0.0] for _ in vertices]
    volume = 0.0
    for t in faces:
        a, b, c = (vertices[i] for i in t)
        u = [b[k] - a[k] for k in range(3)]
        w = [c[k] - a[k] for k in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        volume += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0])
        for i in t:
            for k in range(3):
                normals[i][k] += n[k]
    sign = 1.0 if volume >= 0 else -1.0
    out = []
    for n in normals:
        length = math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2) or 1.0
        out.append([sign * x / length for x in n])
    return out


def linking_number(a, b):
    """Gauss linking number of two disjoint closed polygons (the last point joins the first), as
    the sum over segment pairs of the signed solid angle of their quadrilateral over 4 pi
    (Klenin and Langowski 2000): an integer up to rounding."""
    def sub(p, q):
        return (p[0] - q[0], p[1] - q[1], p[2] - q[2])

    def cross(p, q):
        return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])

    def unit(p):
        length = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
        return (p[0] / length, p[1] / length, p[2] / length) if length > 0 else (0.0, 0.0, 0.0)

    def angle(p, q):
        return math.asin(max(-1.0, min(1.0, p[0] * q[0] + p[1] * q[1] + p[2] * q[2])))
    total = 0.0
    for i in range(len(a)):
        p1, p2 = a[i], a[(i + 1) % len(a)]
        for j in range(len(b)):
            p3, p4 = b[j], b[(j + 1) % len(b)]
            r13, r14, r23, r24 = sub(p3, p1), sub(p4, p1), sub(p3, p2), sub(p4, p2)
            n1, n2 = unit(cross(r13, r14)), unit(cross(r14, r24))
            n3, n4 = unit(cross(r24, r23)), unit(cross(r23, r13))
            omega = angle(n1, n2) + angle(n2, n3) + angle(n3, n4) + angle(n4, n1)
            orientation = cross(sub(p4, p3), sub(p2, p1))
            side = orientation[0] * r13[0] + orientation[1] * r13[1] + orientation[2] * r13[2]
            total += omega if side > 0 else -omega if side < 0 else 0.0
    return total / (4 * math.pi)


def determinant(matrix):
    """Exact determinant of a small integer matrix (fraction-free elimination)."""
    from fractions import Fraction
    m = [[Fraction(x) for x in row] for row in matrix]
    n, det = len(m), Fraction(1)
    for c in range(n):
        pivot = next((r for r in range(c, n) if m[r][c] != 0), None)
        if pivot is None:
            return 0
        if pivot != c:
            m[c], m[pivot] = m[pivot], m[c]
            det = -det
        det *= m[c][c]
        for r in range(c + 1, n):
            factor = m[r][c] / m[c][c]
            m[r] = [m[r][k] - factor * m[c][k] for k in range(n)]
    return int(det)


def judge_linking(row, handles, tunnels):
    """The loops' criteria, measured from the loops and the mesh alone: pushed off the surface
    along the vertex normals (by a tenth of the mean edge length), handles link nothing outside
    (lk(h_i^-, x^+) = 0 for x every handle and tunnel), tunnels nothing inside
    (lk(t_i^+, t_j^-) = 0), and the tunnel-by-handle matrix lk(t_i^-, h_j^+) is unimodular."""
    try:
        vertices, faces = read_off(row.file("mesh.off"))
    except (OSError, ValueError, IndexError):
        row.failures.append("no mesh to measure the linking numbers on")
        return None
    normals = vertex_normals(vertices, faces)
    edges = {tuple(sorted((t[k], t[(k + 1) % 3]))) for t in faces for k in range(3)}
    push = 0.1 * sum(math.dist(vertices[a], vertices[b]) for a, b in edges) / len(edges)

    def pushed(loop, sign):
        return [tuple(vertices[v][k] + sign * push * normals[v][k] for k in range(3)) for v in loop[:-1]]
    inner_h = [pushed(l, -1) for l in handles]
    outer_h = [pushed(l, +1) for l in handles]
    inner_t = [pushed(l, -1) for l in tunnels]
    outer_t = [pushed(l, +1) for l in tunnels]
    worst = 0.0

    def lk(a, b):
        nonlocal worst
        x = linking_number(a, b)
        worst = max(worst, abs(x - round(x)))
        return round(x)
    handle_outside = sum(abs(lk(h, x)) for h in inner_h for x in outer_h + outer_t)
    tunnel_inside = sum(abs(lk(t, x)) for t in outer_t for x in inner_t)
    matrix = [[lk(t, h) for h in outer_h] for t in inner_t]
    if not row.require(worst < 0.1, "linking numbers %.2f from an integer (push-offs meet?)" % worst):
        return None
    row.require(handle_outside == 0, "handles link the outside (sum |lk| %d)" % handle_outside)
    row.require(tunnel_inside == 0, "tunnels link the inside (sum |lk| %d)" % tunnel_inside)
    det = determinant(matrix)
    row.require(abs(det) == 1, "tunnel-by-handle linking matrix %s has determinant %d" % (matrix, det))
    return matrix


def judge_loops(row, genus):
    if not row.succeeded():
        return
    r = row.report
    loops = r.get("loops", [])
    handles = sum(1 for l in loops if l.get("kind") == "handle")
    tunnels = sum(1 for l in loops if l.get("kind") == "tunnel")
    row.require(r.get("genus") == genus, "genus %s, info says %s" % (r.get("genus"), genus))
    row.require(handles == genus and tunnels == genus, "%d handles and %d tunnels for genus %s" % (handles, tunnels, genus))
    closed = row.require(all(len(l.get("vertices", [])) >= 3 and l["vertices"][0] == l["vertices"][-1] for l in loops),
                         "a loop is not closed")
    # The library's own verdicts, where the report has them.
    row.require(r.get("simple") is not False, "a loop is not simple")
    row.require(r.get("shortest_in_class") is not False, "a loop is not the shortest of its class")
    matrix = None
    if closed and handles == genus and tunnels == genus:
        matrix = judge_linking(row, [l["vertices"] for l in loops if l["kind"] == "handle"],
                               [l["vertices"] for l in loops if l["kind"] == "tunnel"])
    # Paired (section 4.4.7): h_i meets t_j once for i = j and not otherwise, so the
    # tunnel-by-handle linking matrix is a signed permutation, not only unimodular.
    row.require(r.get("paired") is True, "not paired (h_i . t_j != delta_ij)" +
                (": tunnel-by-handle linking matrix %s" % matrix if matrix else ""))


def read_obj_faces(path):
    faces = []
    for line in read_text(path).splitlines():
        if line.startswith("f "):
            faces.append([int(w.split("/")[0]) - 1 for w in line.split()[1:]])
    return faces


def judge_decompose(row, genus, boundaries):
    """Counts from the report, and each pants measured on the written mesh: V - E + F = -1 and
    three boundary loops, or one for a handle's pants (its legs glued along its handle cycle)."""
    if not row.succeeded():
        return
    r = row.report
    markers = len(r.get("markers", []))
    holes = boundaries + markers
    pants, cycles = r.get("pants", []), r.get("cycles", [])
    row.require(len(pants) == 2 * genus + holes - 2, "%d pants, not 2G + B - 2 = %d" % (len(pants), 2 * genus + holes - 2))
    row.require(len(cycles) == holes + 3 * genus + holes - 3, "%d cycles, not B + 3G + B - 3" % len(cycles))
    owner = {}
    for k, c in enumerate(cycles):
        for v in c.get("path", []):
            if not row.require(v not in owner, "cycles %s and %d share vertex %d" % (owner.get(v), k, v)):
                return
            owner[v] = k
    faces = read_obj_faces(row.file("pants.obj"))
    labels = r.get("face_pants", [])
    if not row.require(len(faces) == len(labels) and faces, "face_pants has %d labels for %d faces" % (len(labels), len(faces))):
        return
    by_pants = {}
    for face, label in zip(faces, labels):
        by_pants.setdefault(label, []).append(face)
    for k, p in enumerate(pants):
        mine = by_pants.get(k, [])
        edges = {}
        for f in mine:
            for i in range(3):
                e = (min(f[i], f[(i + 1) % 3]), max(f[i], f[(i + 1) % 3]))
                edges[e] = edges.get(e, 0) + 1
        vertices = {v for f in mine for v in f}
        chi = len(vertices) - len(edges) + len(mine)
        row.require(chi == -1, "pants %d has Euler characteristic %d" % (k, chi))
        # Boundary loops: components of the edges with one face in the pants.
        parent = {}
        def find(x):
            while parent.setdefault(x, x) != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x
        for (a, b), n in edges.items():
            if n == 1:
                parent[find(a)] = find(b)
        loops = len({find(v) for v in list(parent)})
        wanted = 1 if p["cycles"][1] == p["cycles"][2] else 3
        row.require(loops == wanted, "pants %d has %d boundary loops, not %d" % (k, loops, wanted))


def judge_map(row, identity):
    if not row.succeeded():
        return
    q = row.report.get("quality", {})
    row.dilatation = q.get("mean_dilatation")
    row.flips = q.get("flipped_triangles")
    row.require(row.flips == 0, "%s flipped image triangles" % row.flips)
    row.require(q.get("degenerate_triangles") == 0, "%s degenerate image triangles" % q.get("degenerate_triangles"))
    row.require(q.get("point_location_misses") == 0, "%s point-location misses" % q.get("point_location_misses"))
    row.require(q.get("domain_flipped_triangles") == 0,
                "%s triangles flipped in the common domain" % q.get("domain_flipped_triangles"))
    trip = q.get("round_trip_error")
    row.require(trip is not None and trip <= ROUND_TRIP_TOLERANCE, "round trip %.3g of the diagonal" % (trip or math.nan))
    # The library's verdict says why; its reasons are the ones above when those failed.
    row.require(q.get("bijective") is True or row.failures, q.get("verdict") or "not bijective")
    if identity:
        judge_identity(row)


def judge_identity(row):
    tables = read_json(row.file("map.json"))
    try:
        vertices, faces = read_off(row.file("mesh.off"))
    except (OSError, ValueError, IndexError):
        vertices, faces = None, None
    if not row.require(tables is not None and faces is not None, "no map tables or mesh to check the identity"):
        return
    indexed = field(tables, "target", "face_count")
    if not row.require(indexed == len(faces), "the tables index %s target faces, the mesh has %d: identity not checked" %
                       (indexed, len(faces))):
        return
    if row.report and row.report.get("construction") == "hyperbolic":
        # The harmonic map of a surface onto itself is the identity (the identity is conformal),
        # but the discrete one only up to the discretization: judged by distance, not by vertex.
        diagonal = bounding_box(vertices)[2]
        total, count, worst = 0.0, 0, 0.0
        # Where the map cut its source into overlay cells (folds), the forward table's first
        # entries are the input's vertices, and the inverse's faces are the refined source's,
        # which the file does not hold: only the input vertices' images are judged then.
        refined = field(tables, "source", "face_count") != len(faces)
        for direction in ("forward",) if refined else ("forward", "inverse"):
            entries = list(zip(tables[direction]["face"], tables[direction]["barycentric"]))[:len(vertices)]
            for v, (f, bary) in enumerate(entries):
                image = [sum(bary[k] * vertices[faces[f][k]][c] for k in range(3)) for c in range(3)]
                d = math.dist(image, vertices[v]) / diagonal
                total, count, worst = total + d, count + 1, max(worst, d)
        row.require(count > 0 and total / count <= HYPERBOLIC_IDENTITY_TOLERANCE,
                    "not the identity: mean distance %.3g, largest %.3g of the diagonal" %
                    (total / max(count, 1), worst))
        return
    moved, worst = 0, 0.0
    for direction in ("forward", "inverse"):
        for v, (f, bary) in enumerate(zip(tables[direction]["face"], tables[direction]["barycentric"])):
            face = faces[f] if 0 <= f < len(faces) else ()
            weight = bary[face.index(v)] if v in face else 0.0
            if 1 - weight > IDENTITY_TOLERANCE:
                moved += 1
                worst = max(worst, 1 - weight)
    row.require(moved == 0, "not the identity: %d vertex images elsewhere (barycentric weight off by up to %.3g)" %
                (moved, worst))


def judge_transfer(row):
    judge_map(row, identity=False)
    if row.report:
        uv_flips = field(row.report, "transfer", "flipped_uv_triangles")
        row.require(uv_flips in (0, None), "%s transferred texture triangles flipped" % uv_flips)


def judge_volmap(row, vertices):
    if os.path.exists(row.file("skipped")):
        row.verdict = "skipped: %s vertices, above CORPUS_VOLMAP_MAX_VERTICES %d" % (vertices, VOLMAP_MAX_VERTICES)
        return
    if not row.succeeded():
        return
    expected = read_json(row.file("expected.json"))
    mapped = []
    for line in read_text(row.file("mapped.xyz")).splitlines():
        parts = line.split()
        if len(parts) >= 3:
            mapped.append(tuple(float(x) for x in parts[:3]))
    if not row.require(expected is not None and len(expected["points"]) > 0, "no interior points found"):
        return
    if not row.require(len(mapped) == len(expected["expected"]), "%d mapped points for %d" % (len(mapped), len(expected["expected"]))):
        return
    error = max(math.dist(a, b) for a, b in zip(mapped, expected["expected"])) / expected["diagonal"]
    folded = field(row.report, "energy", "folded_samples")
    row.flips = folded
    row.require(error <= AFFINE_TOLERANCE, "affine map reproduced to %.2g of the size (%d points)" % (error, len(mapped)))
    row.require(folded == 0, "%s folded grid samples" % folded)
    if not row.failures:
        row.verdict = "ok (affine error %.1e, rank %s)" % (error, field(row.report, "domain", "rank"))


def read_known_failures():
    """(mesh, operation) pairs of tests/corpus/known_failures.txt: open defects, each with the
    issue that tracks it. They are shown as KNOWN FAIL and do not fail the stage; any other FAIL
    (a regression) does, and a listed row that passes asks to be removed from the list."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "known_failures.txt")
    pairs = set()
    for line in read_text(path).splitlines():
        words = line.split("#", 1)[0].split()
        if len(words) >= 2:
            pairs.add((words[0], words[1]))
    return pairs


def table(mesh_dir, work):
    readme = readme_table(mesh_dir)
    known_failures = read_known_failures()
    rows = []
    jobs_dir = os.path.join(work, "jobs")
    for name in sorted(os.listdir(jobs_dir)):
        mesh, index = name.rsplit(".", 1)
        operation = OPERATIONS[int(index)]
        row = Row(mesh_dir, mesh, operation, os.path.join(jobs_dir, name))
        info = info_of(work, mesh) or {}
        if operation == "info":
            judge_info(row, readme)
        elif operation == "invalid-param":
            judge_expected_error(row, readme.get(mesh, {}).get("status", "?"))
        elif operation.startswith("param-"):
            judge_conformal(row)
        elif operation == "uniformize":
            judge_uniformize(row)
        elif operation == "loops":
            judge_loops(row, info.get("genus"))
        elif operation == "decompose":
            judge_decompose(row, info.get("genus"), info.get("boundary_loops"))
        elif operation == "pants-self":
            judge_map(row, identity=False)
            # Onto itself through the same decomposition: an isometry (no corpus mesh has a
            # symmetry it could be instead of the identity).
            q = (row.report or {}).get("quality", {})
            row.require(q.get("max_dilatation", math.inf) <= 1 + 1e-6,
                        "max D' %s: not the identity" % q.get("max_dilatation"))
        elif operation == "map-self":
            judge_map(row, identity=True)
        elif operation == "map-other":
            judge_map(row, identity=False)
        elif operation == "transfer":
            judge_transfer(row)
        elif operation == "volmap":
            judge_volmap(row, info.get("vertices"))
        row.known = (row.mesh, operation) in known_failures
        if row.failures:
            row.verdict = ("KNOWN FAIL " if row.known else "FAIL ") + "; ".join(row.failures)
        elif row.verdict is None:
            row.verdict = "ok"
        rows.append(row)

    def number(x, form):
        return form % x if isinstance(x, (int, float)) and not isinstance(x, bool) else "-"
    mesh_width = max([len(r.mesh) for r in rows] + [4])
    label_width = max([len(r.label) for r in rows] + [9])
    print("%-*s  %-*s %9s %12s %7s  %s" % (mesh_width, "mesh", label_width, "operation", "time (s)", "D' mean",
                                         "flips", "verdict"))
    for r in rows:
        print("%-*s  %-*s %9s %12s %7s  %s" % (mesh_width, r.mesh, label_width, r.label, r.seconds,
                                             number(r.dilatation, "%.6g"), number(r.flips, "%d"), r.verdict))
    failed = sum(1 for r in rows if r.failures and not r.known)
    known = sum(1 for r in rows if r.failures and r.known)
    if known:
        print("corpus: %d rows FAIL as listed in tests/corpus/known_failures.txt (open defects, not regressions)" % known)
    for r in rows:
        if r.known and not r.failures:
            print("corpus: %s %s passes: remove it from tests/corpus/known_failures.txt" % (r.mesh, r.operation))
    print("corpus: %d rows, %d ok, %d expected errors, %d skipped, %d FAIL" % (
        len(rows), sum(1 for r in rows if r.verdict.startswith("ok")),
        sum(1 for r in rows if r.verdict.startswith("expected-error")),
        sum(1 for r in rows if r.verdict.startswith("skipped")), failed))
    return 1 if failed else 0


def main(argv):
    if len(argv) == 3 and argv[1] == "info-jobs":
        for mesh in mesh_files(argv[2]):
            print(job_id(mesh, "info"), mesh, "info")
        return 0
    if len(argv) in (4, 5) and argv[1] == "plan" and argv[4:] in ([], ["--no-volmap"]):
        plan(argv[2], argv[3], volmap=not argv[4:])
        return 0
    if len(argv) == 6 and argv[1] == "volmap-input":
        volmap_input(*argv[2:])
        return 0
    if len(argv) == 4 and argv[1] == "table":
        return table(argv[2], argv[3])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
