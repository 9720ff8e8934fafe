"""Volumetric maps: harmonic maps of solids by the method of fundamental solutions (smap_volmap)."""
from __future__ import annotations

import ctypes
import enum
from typing import Any, Optional, Union

import numpy as np

from . import _core
from ._core import ProgressFunction
from ._lib import VolmapFit, VolmapInfo, VolmapMeasureOptions, VolmapMeasures, VolmapOptions, lib
from .mesh import Mesh, PathLike
from .surface_map import SurfaceMap


class Placement(enum.IntEnum):
    OFFSET_SURFACE = 0
    BOUNDING_SPHERE = 1
    FEATURE_ADAPTIVE = 2  # the default: the offset surface plus sources in front of thin parts


class VolumeMethod(enum.IntEnum):
    QR = 0
    COMPLETE_ORTHOGONAL = 1
    TRUNCATED_SVD = 2
    REGULARIZED_QR = 3


class Quantity(enum.IntEnum):
    HARMONIC_DENSITY = 0
    ELASTIC_DENSITY = 1
    JACOBIAN_DETERMINANT = 2
    STRAIN_NORM = 3
    DISPLACEMENT = 4


def _measure_options(given: dict[str, Any]) -> VolmapMeasureOptions:
    """smap_volmap_measure_options; its field lambda is spelled lambda_ here."""
    return _core.options(VolmapMeasureOptions, "smap_volmap_measure_options_default", given)


class VolumeMap(_core.Handle):
    """smap_volmap: built once from a closed boundary (one factorization), then any boundary
    condition is a solve, and the map is evaluated anywhere with its Jacobian."""

    _destroy = "smap_volmap_destroy"

    @classmethod
    def create(cls, boundary: Mesh, sources: Any = None, progress: Optional[ProgressFunction] = None,
               **options: Any) -> "VolumeMap":
        """smap_volmap_create, or smap_volmap_create_with_sources given source points (k, 3)."""
        opts = _core.options(VolmapOptions, "smap_volmap_options_default", options)
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            if sources is None:
                status = lib.smap_volmap_create(boundary, ctypes.byref(opts), run.c_function, None,
                                                ctypes.byref(out))
            else:
                points = _core.doubles(sources, 3, "sources")
                status = lib.smap_volmap_create_with_sources(boundary, _core.ptr(points, ctypes.c_double),
                                                             len(points), ctypes.byref(opts), run.c_function,
                                                             None, ctypes.byref(out))
        run.finish(status)
        return cls(out)

    def info(self) -> Any:
        out = VolmapInfo()
        _core.call(lib.smap_volmap_get_info, self, ctypes.byref(out))
        return _core.record(out)

    def fit(self) -> Any:
        out = VolmapFit()
        _core.call(lib.smap_volmap_get_fit, self, ctypes.byref(out))
        return _core.record(out)

    def _points(self, function: Any, n: int) -> np.ndarray:
        out = _core.empty_doubles(n, 3)
        _core.call(function, self, _core.ptr(out, ctypes.c_double), out.size)
        return out

    @property
    def sources(self) -> np.ndarray:
        return self._points(lib.smap_volmap_copy_sources, self.info().source_count)

    @property
    def collocation_points(self) -> np.ndarray:
        return self._points(lib.smap_volmap_copy_collocation_points, self.info().collocation_count)

    def solve(self, targets: Union[Any, Mesh, SurfaceMap]) -> None:
        """Boundary condition: target positions (n, 3), a target Mesh with the boundary's
        connectivity, or a SurfaceMap whose source is the boundary."""
        if isinstance(targets, Mesh):
            _core.call(lib.smap_volmap_solve_mesh, self, targets)
        elif isinstance(targets, SurfaceMap):
            _core.call(lib.smap_volmap_solve_surface_map, self, targets)
        else:
            values = _core.doubles(targets, 3, "targets")
            _core.call(lib.smap_volmap_solve, self, _core.ptr(values, ctypes.c_double), values.size)

    def solve_values(self, values: Any) -> None:
        """Any per-vertex values, (n,) or (n, d)."""
        array = _core.doubles(values)
        matrix = array.reshape(len(array), -1)
        _core.call(lib.smap_volmap_solve_values, self, _core.ptr(matrix, ctypes.c_double), matrix.shape[0],
                   matrix.shape[1])

    def evaluate(self, points: Any, jacobians: bool = False) -> Union[np.ndarray, tuple[np.ndarray, np.ndarray]]:
        """The last solution at points (k, 3): values (k, d), and with jacobians (k, d, 3)."""
        p = _core.doubles(points, 3, "points")
        dimension = max(self.info().dimension, 1)
        values = _core.empty_doubles(len(p), dimension)
        jac = _core.empty_doubles(len(p), dimension, 3) if jacobians else None
        _core.call(lib.smap_volmap_evaluate, self, _core.ptr(p, ctypes.c_double), len(p),
                   _core.ptr(values, ctypes.c_double), values.size,
                   _core.ptr(jac, ctypes.c_double) if jac is not None else None, jac.size if jac is not None else 0)
        return (values, jac) if jac is not None else values

    def measure(self, **options: Any) -> Any:
        """smap_volmap_measures of the last map (options: grid_resolution, lambda_, mu)."""
        out = VolmapMeasures()
        _core.call(lib.smap_volmap_measure, self, ctypes.byref(_measure_options(options)), ctypes.byref(out))
        return _core.record(out)

    def sequence_energies(self, frames: Any, progress: Optional[ProgressFunction] = None,
                          **options: Any) -> tuple[np.ndarray, np.ndarray]:
        """Per frame ((f, n, 3)): (deformation energy, normalized harmonic energy)."""
        array = _core.doubles(frames)
        frame_count = len(array)
        flat = np.ascontiguousarray(array.reshape(frame_count, -1))
        deformation = _core.empty_doubles(frame_count)
        harmonic = _core.empty_doubles(frame_count)
        with _core.Progress(progress) as run:
            status = lib.smap_volmap_sequence_energies(self, _core.ptr(flat, ctypes.c_double), flat.size,
                                                       frame_count, ctypes.byref(_measure_options(options)),
                                                       run.c_function, None,
                                                       _core.ptr(deformation, ctypes.c_double),
                                                       _core.ptr(harmonic, ctypes.c_double), frame_count)
        run.finish(status)
        return deformation, harmonic

    def slice_png(self, axis: int, coordinate: float, quantity: int = Quantity.HARMONIC_DENSITY,
                  width: int = 256, **options: Any) -> bytes:
        return _core.sized_bytes(lib.smap_volmap_slice_png, self, axis, coordinate, int(quantity), width,
                                 ctypes.byref(_measure_options(options)))

    def texture_slice_png(self, textured: Mesh, axis: int, coordinate: float, width: int = 256) -> bytes:
        return _core.sized_bytes(lib.smap_volmap_texture_slice_png, self, textured, axis, coordinate, width)

    def samples_ply(self, **options: Any) -> bytes:
        return _core.sized_bytes(lib.smap_volmap_samples_ply, self, ctypes.byref(_measure_options(options)))

    def remesh_file(self, input_path: PathLike, output_path: PathLike) -> int:
        """Moves a tetrahedral mesh of the solid by the map; returns the inverted tetrahedra."""
        return _core.count(lib.smap_volmap_remesh_file, self, _core.path_bytes(input_path),
                           _core.path_bytes(output_path))

    def transfer_grid(self, points: Any, grid: Any, origin: Any, spacing: Any) -> np.ndarray:
        """Samples grid[k, j, i] (a scalar field on the target solid, at origin + (i, j, k) * spacing)
        at the images of points."""
        p = _core.doubles(points, 3, "points")
        values = np.ascontiguousarray(grid, dtype=np.float64)
        if values.ndim != 3:
            raise ValueError("grid: expected a 3D array indexed [k, j, i]")
        dims = np.array(values.shape[::-1], dtype=np.int32)
        o = _core.doubles(origin).ravel()
        s = _core.doubles(spacing).ravel()
        out = _core.empty_doubles(len(p))
        _core.call(lib.smap_volmap_transfer_grid, self, _core.ptr(p, ctypes.c_double), len(p),
                   _core.ptr(values, ctypes.c_double), _core.ptr(dims, ctypes.c_int32), _core.ptr(o, ctypes.c_double),
                   _core.ptr(s, ctypes.c_double), _core.ptr(out, ctypes.c_double), out.size)
        return out
