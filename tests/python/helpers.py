"""Independent measurements of meshes in NumPy, to check the library's answers against."""
import os

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def undirected_edges(triangles: np.ndarray) -> set:
    t = np.asarray(triangles)
    pairs = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    return {tuple(sorted(p)) for p in pairs.tolist()}


def euler_characteristic(vertices: np.ndarray, triangles: np.ndarray) -> int:
    return len(vertices) - len(undirected_edges(triangles)) + len(triangles)


def triangle_areas(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    p = np.asarray(points, dtype=float)
    if p.shape[1] == 2:
        p = np.column_stack([p, np.zeros(len(p))])
    a, b, c = p[triangles[:, 0]], p[triangles[:, 1]], p[triangles[:, 2]]
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def corner_angles(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(m, 3) interior angles at each face corner."""
    p = np.asarray(points, dtype=float)
    angles = np.empty(triangles.shape)
    for k in range(3):
        a = p[triangles[:, k]]
        b = p[triangles[:, (k + 1) % 3]]
        c = p[triangles[:, (k + 2) % 3]]
        u, v = b - a, c - a
        cos = np.einsum("ij,ij->i", u, v) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
        angles[:, k] = np.arccos(np.clip(cos, -1.0, 1.0))
    return angles


def boundary_vertices(triangles: np.ndarray) -> np.ndarray:
    """Vertices on edges that only one face has."""
    t = np.asarray(triangles)
    pairs = np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(pairs, axis=0, return_counts=True)
    return np.unique(unique[counts == 1])


def torus_grid(n: int, m: int, major: float = 2.0, minor: float = 0.7):
    """A torus as an n x m grid of quads split into two triangles each, outward oriented."""
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    u, v = 2 * np.pi * i / n, 2 * np.pi * j / m
    r = major + minor * np.cos(v)
    vertices = np.stack([r * np.cos(u), r * np.sin(u), minor * np.sin(v)], axis=-1).reshape(-1, 3)
    index = lambda a, b: (a % n) * m + (b % m)  # noqa: E731
    a, b, c, d = index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)
    triangles = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return vertices, triangles


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def plane_section(mesh, normal, offset):
    """The section normal . p = offset of a mesh with no vertex on the plane: one point on every
    edge it crosses, in order along it."""
    p, t = mesh.vertices, mesh.triangles
    h = p @ np.asarray(normal) - offset
    neighbours = {}
    for f in t:
        on = [tuple(sorted((int(f[k]), int(f[(k + 1) % 3])))) for k in range(3) if h[f[k]] * h[f[(k + 1) % 3]] < 0]
        if len(on) == 2:
            neighbours.setdefault(on[0], []).append(on[1])
            neighbours.setdefault(on[1], []).append(on[0])
    path, previous = [next(iter(neighbours))], None
    while True:
        step = [e for e in neighbours[path[-1]] if e != previous][0]
        if step == path[0]:
            break
        previous, path = path[-1], path + [step]
    return [{"edge": e, "t": h[e[0]] / (h[e[0]] - h[e[1]])} for e in path]
