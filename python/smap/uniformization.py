"""Uniformization of closed surfaces of genus >= 1: metric, cut and layout with deck transformations."""
from __future__ import annotations

import ctypes
import enum
from typing import Any, Optional

import numpy as np

from . import _core, errors
from ._core import ProgressFunction
from ._lib import UniformizationInfo, UniformizationOptions, lib
from .mesh import Mesh


class MetricSolver(enum.IntEnum):
    NEWTON = 0
    GRADIENT_FLOW = 1


class Geometry(enum.IntEnum):
    FLAT = 0
    HYPERBOLIC = 1


class FlipPolicy(enum.IntEnum):
    AUTO = 0
    NEVER = 1
    ALWAYS = 2


def _options(given: dict[str, Any]) -> UniformizationOptions:
    return _core.options(UniformizationOptions, "smap_uniformization_options_default", given)


class Layout(_core.Handle):
    """smap_layout: the cut surface laid out in the plane (flat) or the Poincare disk (hyperbolic)."""

    _destroy = "smap_layout_destroy"

    def info(self) -> Any:
        out = UniformizationInfo()
        _core.call(lib.smap_layout_info, self, ctypes.byref(out))
        return _core.record(out)

    def surface(self) -> tuple[np.ndarray, np.ndarray]:
        """(positions (n, 3), faces (m, 3)) of the surface the layout refers to."""
        info = self.info()
        positions = _core.empty_doubles(info.vertex_count, 3)
        faces = _core.empty_ints(info.face_count, 3)
        _core.call(lib.smap_layout_copy_surface, self, _core.ptr(positions, ctypes.c_double), positions.size,
                   _core.ptr(faces, ctypes.c_int32), faces.size)
        return positions, faces

    def metric(self) -> tuple[np.ndarray, np.ndarray]:
        """(u per vertex, per face corner the metric edge length (m, 3))."""
        info = self.info()
        u = _core.empty_doubles(info.vertex_count)
        lengths = _core.empty_doubles(info.face_count, 3)
        _core.call(lib.smap_layout_copy_metric, self, _core.ptr(u, ctypes.c_double), u.size,
                   _core.ptr(lengths, ctypes.c_double), lengths.size)
        return u, lengths

    def corner_positions(self) -> np.ndarray:
        """Per face corner its layout position, (m, 3, 2): cut edges are seams."""
        out = _core.empty_doubles(self.info().face_count, 3, 2)
        _core.call(lib.smap_layout_copy_corner_positions, self, _core.ptr(out, ctypes.c_double), out.size)
        return out

    def sides(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(polygon corners (s, 2), partner side (s,), deck transformations (s, 8))."""
        n = self.info().side_count
        corners = _core.empty_doubles(n, 2)
        partners = _core.empty_ints(n)
        deck = _core.empty_doubles(n, 8)
        _core.call(lib.smap_layout_copy_sides, self, _core.ptr(corners, ctypes.c_double), corners.size,
                   _core.ptr(partners, ctypes.c_int32), partners.size, _core.ptr(deck, ctypes.c_double), deck.size)
        return corners, partners, deck

    def edge_sides(self) -> np.ndarray:
        """Per face corner k the polygon side under the edge k -> k + 1, or -1, (m, 3)."""
        out = _core.empty_ints(self.info().face_count, 3)
        _core.call(lib.smap_layout_copy_edge_sides, self, _core.ptr(out, ctypes.c_int32), out.size)
        return out

    def locate(self, face: int, barycentric: Any) -> np.ndarray:
        w = _core.doubles(barycentric).ravel()
        if w.size != 3:
            raise ValueError("barycentric: expected 3 weights")
        out = _core.empty_doubles(2)
        _core.call(lib.smap_layout_locate, self, face, _core.ptr(w, ctypes.c_double),
                   _core.ptr(out, ctypes.c_double))
        return out


def uniformize(mesh: Mesh, progress: Optional[ProgressFunction] = None, **options: Any) -> Layout:
    """smap_uniformize: metric, cut and layout. Options are smap_uniformization_options' fields."""
    opts = _options(options)
    out = _core.new_handle()
    with _core.Progress(progress) as run:
        status = lib.smap_uniformize(mesh, ctypes.byref(opts), run.c_function, None, ctypes.byref(out))
    run.finish(status)
    return Layout(out)


def uniformization_metric(mesh: Mesh, progress: Optional[ProgressFunction] = None,
                          **options: Any) -> tuple[np.ndarray, np.ndarray, Any]:
    """smap_uniformization_metric of the mesh itself: (u (n,), lengths (m, 3), info)."""
    opts = _options(options)
    u = _core.empty_doubles(mesh.vertex_count)
    lengths = _core.empty_doubles(mesh.triangle_count, 3)
    info = UniformizationInfo()
    with _core.Progress(progress) as run:
        status = lib.smap_uniformization_metric(mesh, ctypes.byref(opts), run.c_function, None,
                                                _core.ptr(u, ctypes.c_double), u.size,
                                                _core.ptr(lengths, ctypes.c_double), lengths.size,
                                                ctypes.byref(info))
    try:
        run.finish(status)
    except errors.NotConverged as failure:
        failure.result = (u, lengths, _core.record(info))
        raise
    return u, lengths, _core.record(info)
