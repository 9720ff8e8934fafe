"""Loops on surfaces: homology bases, systems of loops (cut to a 4g-gon), handle and tunnel loops."""
from __future__ import annotations

import ctypes
import enum
from typing import Any, Optional

import numpy as np

from . import _core
from ._core import ProgressFunction
from ._lib import lib
from .mesh import Mesh


class LoopsKind(enum.IntEnum):
    HOMOLOGY = 0
    SYSTEM = 1
    HANDLE_TUNNEL = 2


class LoopRole(enum.IntEnum):
    HOMOLOGY = 0
    BOUNDARY_GENERATOR = 1
    SYSTEM = 2
    HANDLE = 3
    TUNNEL = 4


class CutArray(enum.IntEnum):
    DISK_TO_SURFACE = 0
    BOUNDARY = 1
    CORNERS = 2
    SIDE_PARTNER = 3
    SIDE_LOOP = 4
    SIDE_SIGN = 5


class Loops(_core.Handle):
    """A loop set (smap_loops): loops[i] is loop i's vertex path, first vertex repeated at the end."""

    _destroy = "smap_loops_destroy"

    def __len__(self) -> int:
        return _core.count(lib.smap_loops_count, self)

    @property
    def genus(self) -> int:
        return _core.int_out(lib.smap_loops_genus, self)

    @property
    def base_vertex(self) -> int:
        return _core.int_out(lib.smap_loops_base_vertex, self)

    def __getitem__(self, index: int) -> np.ndarray:
        if not 0 <= index < len(self):
            raise IndexError(f"loop {index} of {len(self)}")
        n = _core.count(lib.smap_loops_vertex_count, self, index)
        out = _core.empty_ints(n)
        _core.call(lib.smap_loops_copy_loop, self, index, _core.ptr(out, ctypes.c_int32), n)
        return out

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def length(self, index: int) -> float:
        value = ctypes.c_double(0.0)
        _core.call(lib.smap_loops_length, self, index, ctypes.byref(value))
        return value.value

    def role(self, index: int) -> LoopRole:
        return LoopRole(_core.int_out(lib.smap_loops_role, self, index))

    def mesh(self) -> Mesh:
        """The mesh the loops index into (the input, or the split one of a system of loops)."""
        out = _core.new_handle()
        _core.call(lib.smap_loops_mesh, self, ctypes.byref(out))
        return Mesh._adopt(out)

    def intersection(self, i: int, j: int) -> int:
        return _core.int_out(lib.smap_loops_intersection, self, i, j)

    def cut_to_disk(self, progress: Optional[ProgressFunction] = None) -> Mesh:
        """smap_loops_cut_to_disk (systems of loops only): the 4g-gon as a new mesh."""
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            status = lib.smap_loops_cut_to_disk(self, run.c_function, None, ctypes.byref(out))
        run.finish(status)
        return Mesh._adopt(out)

    def cut_array(self, array: int) -> np.ndarray:
        """One of the polygon's arrays after cut_to_disk (smap_cut_array)."""
        n = _core.count(lib.smap_loops_cut_count, self, int(array))
        out = _core.empty_ints(n)
        _core.call(lib.smap_loops_copy_cut, self, int(array), _core.ptr(out, ctypes.c_int32), n)
        return out


def loops(mesh: Mesh, kind: int = LoopsKind.HOMOLOGY, base_vertex: int = -1,
          progress: Optional[ProgressFunction] = None) -> Loops:
    """smap_loops_compute."""
    out = _core.new_handle()
    with _core.Progress(progress) as run:
        status = lib.smap_loops_compute(mesh, int(kind), base_vertex, run.c_function, None, ctypes.byref(out))
    run.finish(status)
    return Loops(out)


def intersection_number(mesh: Mesh, a: Any, b: Any) -> int:
    """Algebraic intersection number of two closed vertex paths (first vertex repeated at the end)."""
    path_a = _core.ints(a, name="a").ravel()
    path_b = _core.ints(b, name="b").ravel()
    return _core.int_out(lib.smap_intersection_number, mesh, _core.ptr(path_a, ctypes.c_int32), path_a.size,
                         _core.ptr(path_b, ctypes.c_int32), path_b.size)
