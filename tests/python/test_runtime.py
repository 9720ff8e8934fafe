"""What the package adds around the calls: errors, cancellation, handle lifetime, threads, and
the declarations against the header."""
import ctypes
import gc
import os
import re
import signal
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import smap
from smap import _lib
from helpers import ROOT, rss_bytes

HEADER = os.path.join(ROOT, "include", "smap.h")


def header_text():
    with open(HEADER, encoding="utf-8") as f:
        return f.read()


# --- the header ----------------------------------------------------------------------------------

def test_every_function_of_the_header_is_declared_with_its_argument_count():
    text = re.sub(r"/\*.*?\*/", "", header_text(), flags=re.S)
    declared = {}
    for name, parameters in re.findall(r"SMAP_API[^;(]*?\b(smap_\w+)\s*\(([^)]*)\)\s*;", text, flags=re.S):
        parameters = parameters.strip()
        declared[name] = 0 if parameters in ("", "void") else parameters.count(",") + 1
    assert len(declared) == 170
    assert set(declared) == set(_lib.SIGNATURES)
    for name, count in declared.items():
        assert len(_lib.SIGNATURES[name][1]) == count, name


def test_every_error_status_of_the_header_has_its_exception():
    statuses = {name: int(v) for name, v in re.findall(r"\b(SMAP_ERROR_\w+)\s*=\s*(\d+)", header_text())}
    assert len(statuses) == 26
    for name, status in statuses.items():
        cls = smap.ERRORS[status]
        assert issubclass(cls, smap.Error) and cls.status == status
        assert smap.status_string(status)  # the library's own text for it
    assert len(set(smap.ERRORS.values())) == len(statuses)


def test_options_carry_the_library_defaults_and_this_packages_size():
    from smap import _core

    for struct, default_name in _lib.OPTIONS_DEFAULTS.items():
        options = _core.options(struct, default_name, {})
        assert options.struct_size == ctypes.sizeof(struct)
    disk = _core.options(_lib.DiskMapOptions, "smap_disk_map_options_default", {"marker": 5})
    assert (disk.method, disk.marker, disk.direction_vertex, disk.max_iterations) == (0, 5, -1, 1000)
    assert disk.tolerance == 1e-6  # smap.h: the double cover's defaults


def test_every_public_name_exists():
    missing = [name for name in smap.__all__ if not hasattr(smap, name)]
    assert missing == [] and len(smap.__all__) == len(set(smap.__all__))


def test_library_version_matches_the_header_and_the_package():
    values = dict(re.findall(r"#define SMAP_VERSION_(MAJOR|MINOR|PATCH) (\d+)", header_text()))
    assert smap.library_version() == (int(values["MAJOR"]), int(values["MINOR"]), int(values["PATCH"]))
    assert smap.__version__.split(".")[:2] == [values["MAJOR"], values["MINOR"]]


def test_a_library_of_another_release_is_refused(monkeypatch):
    class Older:
        _name = "libsmap-0.1"

        @staticmethod
        def smap_version():
            return 100

    with pytest.raises(ImportError, match="0.1.0 .* needs 0.4"):
        _lib._check_version(Older)
    monkeypatch.setenv(_lib.LIBRARY_ENV, "/nonexistent/libsmap.so")
    with pytest.raises(ImportError, match="no such file"):
        _lib._open()


# --- errors --------------------------------------------------------------------------------------

def test_bad_files_give_their_status_and_the_librarys_message(tmp_path):
    with pytest.raises(smap.IOFailure, match="cannot open '/nonexistent/mesh.obj'") as caught:
        smap.Mesh.load("/nonexistent/mesh.obj")
    assert caught.value.status == 10 and isinstance(caught.value, OSError)
    with pytest.raises(smap.UnsupportedFormat, match="unknown mesh format"):
        smap.Mesh.load(tmp_path / "mesh.xyz")
    broken = tmp_path / "broken.obj"
    broken.write_text("v 0 0 0\nv 1 0 0\nf 1 2 3\n")
    with pytest.raises(smap.MeshError) as caught:
        smap.Mesh.load(broken)
    assert "line 3: vertex index 3 but the file defines 2 vertices" in str(caught.value)
    with pytest.raises(smap.Truncated, match="GLB"):
        smap.Mesh.load_bytes(b"glTF\x02", "glb")


def test_invalid_arrays_name_the_element():
    vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]]
    with pytest.raises(smap.NonManifoldEdge, match=r"\(0, 1\)"):
        smap.Mesh(vertices, [[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    with pytest.raises(smap.IndexOutOfRange, match="face 1"):
        smap.Mesh(vertices, [[0, 1, 2], [0, 2, 7]])
    with pytest.raises(smap.DegenerateFace):
        smap.Mesh(vertices, [[0, 0, 2]])
    with pytest.raises(smap.EmptyMesh):
        smap.Mesh(np.zeros((0, 3)), np.zeros((0, 3), int))
    with pytest.raises(ValueError, match="whole number of 3-vectors"):
        smap.Mesh([0, 1], [[0, 1, 2]])


def test_a_closed_handle_is_refused_by_the_library_not_dereferenced():
    mesh = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 1, 1.0)
    with mesh:
        assert mesh.vertex_count == 42
    assert mesh.closed
    mesh.close()  # twice: harmless
    with pytest.raises(smap.InvalidHandle, match="mesh is NULL"):
        mesh.topology()
    with pytest.raises(smap.InvalidHandle):
        smap.disk_map(mesh)
    # A handle of another kind where a mesh is expected: the library's kind check.
    with smap.loops(smap.Mesh.primitive(smap.Primitive.TORUS, 12, 1.0, 0.3)) as loop_set:
        with pytest.raises(smap.InvalidHandle):
            smap.Mesh.topology(loop_set)


def test_the_message_belongs_to_the_thread_that_failed():
    def fail_then_read(index):
        with pytest.raises(smap.IOFailure) as caught:
            smap.Mesh.load(f"/nonexistent/{index}.obj")
        return str(caught.value)

    with ThreadPoolExecutor(4) as pool:
        messages = list(pool.map(fail_then_read, range(16)))
    assert messages == [f"cannot open '/nonexistent/{i}.obj': No such file or directory" for i in range(16)]


# --- progress and cancellation --------------------------------------------------------------------

def big_ellipsoid():
    return smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 128, 1.0, 1.5, 2.0)


def long_heat_flow(mesh, progress=None, steps=400):
    """About 0.4 s of heat flow with one progress call per step: a tolerance it cannot reach."""
    try:
        smap.sphere_map(mesh, method=smap.ConformalMethod.SPHERE_HEAT_FLOW, tolerance=1e-300,
                        max_iterations=steps, progress=progress)
    except smap.NotConverged as failure:
        return failure.result
    raise AssertionError("a tolerance of 1e-300 was reached")


def test_progress_reports_increasing_fractions_up_to_one():
    fractions = []
    smap.sphere_map(big_ellipsoid(), method=smap.ConformalMethod.SPHERE_HEAT_FLOW, progress=fractions.append)
    assert fractions and fractions == sorted(fractions)
    assert 0 <= fractions[0] and fractions[-1] == pytest.approx(1.0)


def test_progress_returning_true_cancels():
    seen = []

    def stop_at_once(fraction):
        seen.append(fraction)
        return True

    with pytest.raises(smap.Cancelled):
        long_heat_flow(big_ellipsoid(), stop_at_once)
    assert len(seen) == 1  # not called again once it said stop
    with pytest.raises(smap.Cancelled):
        smap.VolumeMap.create(smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 2, 1.0), progress=lambda f: True)


def test_an_exception_in_the_progress_function_cancels_and_is_raised():
    class Stop(Exception):
        pass

    def fail(fraction):
        raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        smap.SurfaceMap.create(big_ellipsoid(), big_ellipsoid(), progress=fail)


def test_ctrl_c_during_a_long_call_cancels_it():
    mesh = big_ellipsoid()
    start = time.perf_counter()
    long_heat_flow(mesh)
    uncancelled = time.perf_counter() - start
    calls = []

    def interrupt_once(fraction):
        calls.append(fraction)
        if len(calls) == 1:
            os.kill(os.getpid(), signal.SIGINT)  # as a terminal's Ctrl-C would

    previous = signal.getsignal(signal.SIGINT)
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        long_heat_flow(mesh, interrupt_once)
    cancelled = time.perf_counter() - start
    assert signal.getsignal(signal.SIGINT) is previous  # the call's handler is gone again
    assert len(calls) <= 2 and cancelled < uncancelled / 10
    # Without a progress function of its own the call is still cancellable: the signal arrives
    # from another thread while the library runs.
    timer = threading.Timer(0.05, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        long_heat_flow(mesh)
    assert time.perf_counter() - start < uncancelled / 2
    timer.join()


def test_a_progress_function_on_another_thread_still_cancels():
    with ThreadPoolExecutor(1) as pool:
        future = pool.submit(smap.sphere_map, big_ellipsoid(), progress=lambda f: True,
                             method=smap.ConformalMethod.SPHERE_HEAT_FLOW)
        with pytest.raises(smap.Cancelled):
            future.result()


# --- handles and memory ---------------------------------------------------------------------------

def test_a_thousand_create_destroy_cycles_leak_nothing():
    vertices = smap.Mesh.primitive(smap.Primitive.UV_SPHERE, 48, 1.0)
    positions, triangles = vertices.vertices, vertices.triangles  # ~2300 vertices, ~55 kB per copy

    def cycle(count):
        for i in range(count):
            mesh = smap.Mesh(positions, triangles)
            if i % 2:
                mesh.close()  # explicitly, or left to the finalizer
            with smap.loops(smap.Mesh.primitive(smap.Primitive.TORUS, 8, 1.0, 0.3)) as basis:
                assert len(basis) == 2
            smap.SurfaceMap.create(small, small).close()
        gc.collect()

    small = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 1, 1.0)
    cycle(200)  # the allocator's pools settle
    before = rss_bytes()
    cycle(1000)
    grown = rss_bytes() - before
    # A leaked mesh copy alone would be 1000 x 55 kB = 55 MB.
    assert grown < 8 * 2**20, f"resident memory grew by {grown / 2**20:.1f} MiB"


def test_the_finalizer_destroys_a_handle_nobody_closed():
    mesh = smap.Mesh.primitive(smap.Primitive.ICOSPHERE, 1, 1.0)
    raw = ctypes.c_void_p(mesh._pointer.value)
    del mesh
    gc.collect()
    count = ctypes.c_size_t()
    assert _lib.lib.smap_mesh_vertex_count(raw, ctypes.byref(count)) == smap.InvalidHandle.status


# --- threads --------------------------------------------------------------------------------------

def test_distinct_handles_on_distinct_threads_give_the_serial_answers():
    def work(index):
        with smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 24 + 2 * index, 1.0, 1.2 + 0.1 * index, 0.8) as mesh:
            sphere, _ = smap.sphere_map(mesh)
            with smap.Mesh.primitive(smap.Primitive.DISK, 16 + index, 1.0) as disk:
                uv, _ = smap.disk_map(disk)
            return sphere, uv

    serial = [work(i) for i in range(6)]
    with ThreadPoolExecutor(3) as pool:
        threaded = list(pool.map(work, range(6)))
    for (a, b), (c, d) in zip(serial, threaded):
        np.testing.assert_array_equal(a, c)
        np.testing.assert_array_equal(b, d)


def test_calls_release_the_gil():
    # Threads of one process compute at once only if ctypes drops the GIL around each call: a
    # CDLL does, a PyDLL (FUNCFLAG_PYTHONAPI) would not. (A timing test would say the same on
    # an idle machine, and nothing on a shared one.)
    assert isinstance(_lib.lib, ctypes.CDLL) and not isinstance(_lib.lib, ctypes.PyDLL)
    assert not _lib.lib.smap_sphere_map._flags_ & ctypes._FUNCFLAG_PYTHONAPI


def test_every_enum_of_the_package_has_the_headers_names_and_values():
    # The package's IntEnums are hand-written copies of the header's enums: a value the header
    # gains (SMAP_VOLMAP_FEATURE_ADAPTIVE) or renumbers must show up here.
    text = re.sub(r"/\*.*?\*/", "", header_text(), flags=re.S)
    header = {}
    for name, body in re.findall(r"typedef enum (smap_\w+)\s*\{([^}]*)\}", text):
        header[name] = {k: int(v) for k, v in re.findall(r"\b(SMAP_\w+)\s*=\s*(-?\d+)", body)
                        if not k.endswith("MAX_ENUM")}
    pairs = {
        smap.ConformalMethod: "smap_conformal_method", smap.Primitive: "smap_primitive_kind",
        smap.MapMethod: "smap_map_method", smap.InitialMap: "smap_initial_map",
        smap.LoopsKind: "smap_loops_kind", smap.LoopRole: "smap_loop_role", smap.CutArray: "smap_cut_array",
        smap.MetricSolver: "smap_metric_solver", smap.Geometry: "smap_geometry",
        smap.FlipPolicy: "smap_flip_policy", smap.Placement: "smap_volmap_placement",
        smap.VolumeMethod: "smap_volmap_method", smap.Quantity: "smap_volmap_quantity",
    }
    for python_enum, c_name in pairs.items():
        values = header[c_name]
        assert sorted(m.value for m in python_enum) == sorted(values.values()), python_enum.__name__
        for member in python_enum:
            assert any(k.endswith("_" + member.name) and v == member.value for k, v in values.items()), member
