#!/usr/bin/env python3
"""The C ABI used from another language: plain ctypes on the shared library, no bindings.

    python3 tests/python/test_ctypes.py path/to/libsmap.so
    SMAP_LIBRARY=path/to/libsmap.so python3 -m pytest tests/python   (collected with the rest)

Builds meshes from arrays, reads their topology through smap_mesh_topology (the struct is
declared here as C lays it out), triggers errors and reads smap_last_error, checks the run-time
version against the header, and checks that the shared library exports only smap_* symbols.
Uses only the standard library (Debian's python3).
"""
import ctypes
import math
import os
import re
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
HEADER = os.path.join(HERE, "..", "..", "include", "smap.h")
# The command line's argument in __main__; under pytest SMAP_LIBRARY or the checkout's build.
LIBRARY_PATH = os.path.abspath(os.environ.get("SMAP_LIBRARY", os.path.join(HERE, "..", "..", "build-release", "libsmap.so")))

SMAP_OK = 0
SMAP_ERROR_INVALID_HANDLE = 2
SMAP_ERROR_BUFFER_TOO_SMALL = 3
SMAP_ERROR_INDEX_OUT_OF_RANGE = 21
SMAP_ERROR_NON_MANIFOLD_EDGE = 25


class TopologyInfo(ctypes.Structure):
    _fields_ = [
        ("vertex_count", ctypes.c_size_t),
        ("edge_count", ctypes.c_size_t),
        ("triangle_count", ctypes.c_size_t),
        ("component_count", ctypes.c_size_t),
        ("boundary_loop_count", ctypes.c_size_t),
        ("euler_characteristic", ctypes.c_int64),
        ("genus", ctypes.c_int64),
        ("orientable", ctypes.c_int),
    ]


def header_constants():
    """SMAP_* constants of the header: #define NAME number and enum NAME = number."""
    with open(HEADER, encoding="utf-8") as f:
        text = f.read()
    values = {name: int(v) for name, v in re.findall(r"#define\s+(SMAP_[A-Z0-9_]+)\s+(-?\d+)\b", text)}
    values.update({name: int(v) for name, v in re.findall(r"\b(SMAP_[A-Z0-9_]+)\s*=\s*(-?\d+)", text)})
    return values


def load_library(path):
    lib = ctypes.CDLL(path)
    mesh_p = ctypes.c_void_p
    sig = {
        "smap_version": (ctypes.c_int, []),
        "smap_status_string": (ctypes.c_char_p, [ctypes.c_int]),
        "smap_last_error": (ctypes.c_char_p, []),
        "smap_mesh_create": (ctypes.c_int, [ctypes.POINTER(ctypes.c_double), ctypes.c_size_t,
                                             ctypes.POINTER(ctypes.c_int32), ctypes.c_size_t,
                                             ctypes.c_void_p, ctypes.POINTER(mesh_p)]),
        "smap_mesh_destroy": (None, [mesh_p]),
        "smap_mesh_topology": (ctypes.c_int, [mesh_p, ctypes.POINTER(TopologyInfo)]),
        "smap_mesh_vertex_count": (ctypes.c_int, [mesh_p, ctypes.POINTER(ctypes.c_size_t)]),
        "smap_mesh_copy_positions": (ctypes.c_int, [mesh_p, ctypes.POINTER(ctypes.c_double), ctypes.c_size_t]),
        "smap_mesh_copy_triangles": (ctypes.c_int, [mesh_p, ctypes.POINTER(ctypes.c_int32), ctypes.c_size_t]),
    }
    for name, (restype, argtypes) in sig.items():
        fn = getattr(lib, name)
        fn.restype = restype
        fn.argtypes = argtypes
    return lib


def torus_grid(n, m, major=2.0, minor=0.7):
    """A torus as an n x m grid of quads, each split into two triangles, outward oriented."""
    positions, triangles = [], []
    for i in range(n):
        u = 2 * math.pi * i / n
        for j in range(m):
            v = 2 * math.pi * j / m
            r = major + minor * math.cos(v)
            positions += [r * math.cos(u), r * math.sin(u), minor * math.sin(v)]
    idx = lambda i, j: (i % n) * m + (j % m)
    for i in range(n):
        for j in range(m):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            triangles += [a, b, c, a, c, d]
    return positions, triangles


OCTAHEDRON = (
    [1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1],
    [0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5],
)


class CApiFromPython(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lib = load_library(LIBRARY_PATH)

    def create(self, positions, triangles):
        """Returns (status, handle); handle stays at a sentinel on failure."""
        P = (ctypes.c_double * len(positions))(*positions)
        T = (ctypes.c_int32 * len(triangles))(*triangles)
        out = ctypes.c_void_p(0xDEAD)
        status = self.lib.smap_mesh_create(P, len(positions) // 3, T, len(triangles) // 3, None, ctypes.byref(out))
        return status, out

    def created(self, positions, triangles):
        status, mesh = self.create(positions, triangles)
        self.assertEqual(status, SMAP_OK, self.lib.smap_last_error())
        self.addCleanup(self.lib.smap_mesh_destroy, mesh)
        return mesh

    def topology(self, mesh):
        info = TopologyInfo()
        self.assertEqual(self.lib.smap_mesh_topology(mesh, ctypes.byref(info)), SMAP_OK)
        return info

    def test_version_matches_header(self):
        c = header_constants()
        expected = c["SMAP_VERSION_MAJOR"] * 10000 + c["SMAP_VERSION_MINOR"] * 100 + c["SMAP_VERSION_PATCH"]
        self.assertEqual(self.lib.smap_version(), expected)

    def test_octahedron_from_arrays_is_a_sphere_and_reads_back(self):
        positions, triangles = OCTAHEDRON
        mesh = self.created(positions, triangles)
        info = self.topology(mesh)
        self.assertEqual((info.vertex_count, info.edge_count, info.triangle_count), (6, 12, 8))
        self.assertEqual((info.component_count, info.boundary_loop_count), (1, 0))
        self.assertEqual((info.euler_characteristic, info.genus, info.orientable), (2, 0, 1))

        count = ctypes.c_size_t(0)
        self.assertEqual(self.lib.smap_mesh_vertex_count(mesh, ctypes.byref(count)), SMAP_OK)
        P = (ctypes.c_double * (3 * count.value))()
        T = (ctypes.c_int32 * len(triangles))()
        self.assertEqual(self.lib.smap_mesh_copy_positions(mesh, P, len(P)), SMAP_OK)
        self.assertEqual(self.lib.smap_mesh_copy_triangles(mesh, T, len(T)), SMAP_OK)
        self.assertEqual(list(P), [float(x) for x in positions])
        self.assertEqual(list(T), triangles)

    def test_torus_built_in_python_has_genus_one(self):
        positions, triangles = torus_grid(12, 8)
        info = self.topology(self.created(positions, triangles))
        # V = 96, E = 3 * 96, F = 2 * 96: chi = 0, closed, so genus (2 - 0 - 0) / 2 = 1.
        self.assertEqual((info.vertex_count, info.edge_count, info.triangle_count), (96, 288, 192))
        self.assertEqual((info.euler_characteristic, info.genus, info.boundary_loop_count), (0, 1, 0))

    def test_non_manifold_edge_reports_status_and_message_naming_the_edge(self):
        # Three triangles on edge (0, 1).
        positions = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1]
        status, out = self.create(positions, [0, 1, 2, 1, 0, 3, 0, 1, 4])
        self.assertEqual(status, SMAP_ERROR_NON_MANIFOLD_EDGE)
        self.assertEqual(out.value, 0xDEAD, "out_mesh must be untouched on failure")
        message = self.lib.smap_last_error().decode()
        self.assertIn("non-manifold edge", message)
        self.assertIn("(0, 1)", message)
        self.assertEqual(self.lib.smap_status_string(status).decode(), "non-manifold edge")

    def test_index_out_of_range_names_the_face(self):
        positions, triangles = OCTAHEDRON
        bad = list(triangles)
        bad[3 * 5 + 1] = 6  # face 5 points past the last vertex
        status, _ = self.create(positions, bad)
        self.assertEqual(status, SMAP_ERROR_INDEX_OUT_OF_RANGE)
        self.assertIn("face 5", self.lib.smap_last_error().decode())

    def test_stale_and_null_handles_fail_cleanly(self):
        status, mesh = self.create(*OCTAHEDRON)
        self.assertEqual(status, SMAP_OK)
        self.lib.smap_mesh_destroy(mesh)
        self.lib.smap_mesh_destroy(mesh)  # twice: still harmless
        self.lib.smap_mesh_destroy(None)
        info = TopologyInfo()
        self.assertEqual(self.lib.smap_mesh_topology(mesh, ctypes.byref(info)), SMAP_ERROR_INVALID_HANDLE)
        self.assertIn("smap_mesh", self.lib.smap_last_error().decode())
        self.assertEqual(self.lib.smap_mesh_topology(None, ctypes.byref(info)), SMAP_ERROR_INVALID_HANDLE)

    def test_small_buffer_is_refused_and_left_untouched(self):
        mesh = self.created(*OCTAHEDRON)
        P = (ctypes.c_double * 17)(*([-7.0] * 17))  # one short of 3 * 6
        self.assertEqual(self.lib.smap_mesh_copy_positions(mesh, P, len(P)), SMAP_ERROR_BUFFER_TOO_SMALL)
        self.assertEqual(list(P), [-7.0] * 17)
        self.assertIn("18", self.lib.smap_last_error().decode())

    def test_success_clears_the_last_error(self):
        self.create([0, 0, 0], [0, 0, 0])
        self.assertNotEqual(self.lib.smap_last_error(), b"")
        self.created(*OCTAHEDRON)
        self.assertEqual(self.lib.smap_last_error(), b"")

    def test_shared_library_exports_only_smap_symbols(self):
        out = subprocess.run(["nm", "-D", "--defined-only", LIBRARY_PATH], check=True,
                             capture_output=True, text=True).stdout
        names = [line.split()[-1] for line in out.splitlines() if line.strip()]
        self.assertIn("smap_mesh_create", names)
        foreign = [n for n in names if not n.startswith("smap_")]
        self.assertEqual(foreign, [], "symbols other than smap_* leak out of the shared library")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: test_ctypes.py path/to/libsmap.so [unittest options]")
    LIBRARY_PATH = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
