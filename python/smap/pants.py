"""Pants decompositions (smap.h section "Pants decompositions"): smap.Decomposition."""
from __future__ import annotations

import ctypes
import enum
import json
from typing import Any, Optional

import numpy as np

from . import _core
from ._core import ProgressFunction
from ._lib import CycleInfo, DecompositionOptions, lib
from .mesh import Mesh


class CycleKind(enum.IntEnum):
    BOUNDARY = 0
    PUNCH = 1
    CUT = 2
    WAIST = 3
    HANDLE = 4


def set_guides(opts: DecompositionOptions, guides: Any, keep: list) -> None:
    """Fills the guide fields of smap_decomposition_options from guides, each a dict {"cycle": c,
    "points": (n, 3) array, optionally "strength", "radius"}; the arrays go into keep, which the
    caller holds until its call returns."""
    cycles = np.array([int(g["cycle"]) for g in guides], dtype=np.int32)
    points = [np.asarray(g["points"], dtype=np.float64).reshape(-1, 3) for g in guides]
    counts = np.array([len(p) for p in points], dtype=np.uintp)
    flat = np.ascontiguousarray(np.concatenate(points))
    strengths = np.array([float(g.get("strength", 0.0)) for g in guides])  # 0: the library's default
    radii = np.array([float(g.get("radius", 0.0)) for g in guides])
    keep += [cycles, counts, flat, strengths, radii]
    opts.guide_cycles = _core.ptr(cycles, ctypes.c_int32)
    opts.guide_point_counts = counts.ctypes.data_as(ctypes.POINTER(ctypes.c_size_t))
    opts.guide_points = _core.ptr(flat, ctypes.c_double)
    opts.guide_strengths = _core.ptr(strengths, ctypes.c_double)
    opts.guide_radii = _core.ptr(radii, ctypes.c_double)
    opts.guide_count = len(guides)


def guide_options(guides: Any, keep: list) -> DecompositionOptions:
    """smap_decomposition_options holding only guides (as set_guides takes them)."""
    opts = _core.options(DecompositionOptions, "smap_decomposition_options_default", {},
                         skip=("guide_cycles", "guide_point_counts", "guide_points", "guide_strengths",
                               "guide_radii", "guide_count"))
    set_guides(opts, guides, keep)
    keep.append(opts)
    return opts


class Decomposition(_core.Handle):
    """smap_decomposition: a surface cut into pairs of pants."""

    _destroy = "smap_decomposition_destroy"

    @classmethod
    def create(cls, mesh: Mesh, markers: Any = None, order: Any = None, handle_order: Any = None,
               progress: Optional[ProgressFunction] = None, guides: Any = None) -> "Decomposition":
        """smap_decomposition_create: markers (vertices punched as their one-rings), the queue
        order (boundary b is b, marker k is B + k, waist i is B + K + i; default that order) and,
        for genus >= 1, the handle order (handle i is pair handle_order[i] of the handle and
        tunnel loops; default their order). guides: guiding curves, each a dict {"cycle": c,
        "points": (n, 3) array, optionally "strength", "radius"} steering cycle c of the result
        towards the sketch (a soft constraint; dissertation 4.4.6)."""
        opts = _core.options(DecompositionOptions, "smap_decomposition_options_default", {},
                             skip=("markers", "marker_count", "order", "order_count", "handle_order",
                                   "handle_order_count", "guide_cycles", "guide_point_counts", "guide_points",
                                   "guide_strengths", "guide_radii", "guide_count"))
        keep = []
        for name, count, values in (("markers", "marker_count", markers), ("order", "order_count", order),
                                    ("handle_order", "handle_order_count", handle_order)):
            if values is None:
                continue
            array = _core.ints(values, name=name).ravel()
            keep.append(array)  # alive until the call returns
            setattr(opts, name, _core.ptr(array, ctypes.c_int32))
            setattr(opts, count, len(array))
        if guides:
            set_guides(opts, guides, keep)
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            status = lib.smap_decomposition_create(mesh, ctypes.byref(opts), run.c_function, None,
                                                   ctypes.byref(out))
        run.finish(status)
        return cls(out)

    @property
    def pants_count(self) -> int:
        return _core.count(lib.smap_decomposition_pants_count, self)

    @property
    def cycle_count(self) -> int:
        return _core.count(lib.smap_decomposition_cycle_count, self)

    def cycle_info(self, index: int) -> Any:
        """smap_cycle_info of cycle `index`: kind (a CycleKind value), origin, left, right, length."""
        info = CycleInfo()
        _core.call(lib.smap_decomposition_cycle_info, self, index, ctypes.byref(info))
        return _core.record(info)

    def cycle(self, index: int) -> np.ndarray:
        """The vertices of cycle `index` on mesh() (first vertex not repeated)."""
        out = _core.empty_ints(self.cycle_info(index).vertex_count)
        _core.call(lib.smap_decomposition_copy_cycle, self, index, _core.ptr(out, ctypes.c_int32), out.size)
        return out

    def pants_cycles(self, index: int) -> tuple[int, int, int]:
        out = _core.empty_ints(3)
        _core.call(lib.smap_decomposition_pants_cycles, self, index, _core.ptr(out, ctypes.c_int32))
        return int(out[0]), int(out[1]), int(out[2])

    def mesh(self) -> Mesh:
        """The surface the cycles index into: the input refined where cycles needed room."""
        out = _core.new_handle()
        _core.call(lib.smap_decomposition_mesh, self, ctypes.byref(out))
        return Mesh._adopt(out)

    @property
    def face_pants(self) -> np.ndarray:
        """Per face of mesh() its pants, or -1 - k inside marker k's cap."""
        out = _core.empty_ints(self.report()["faces"])
        _core.call(lib.smap_decomposition_copy_face_pants, self, _core.ptr(out, ctypes.c_int32), out.size)
        return out

    def report(self) -> dict:
        return json.loads(_core.text(lib.smap_decomposition_report_json, self))
