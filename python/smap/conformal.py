"""Conformal maps of genus-0 surfaces (disk, sphere, annulus, harmonic) and their distortion."""
from __future__ import annotations

import ctypes
import enum
from typing import Any, Optional

import numpy as np

from . import _core, errors
from ._core import ProgressFunction
from ._lib import (AnnulusMapOptions, ConformalReport, DiskMapOptions, HarmonicMapOptions, SphereMapOptions,
                   lib)
from .mesh import Mesh


class ConformalMethod(enum.IntEnum):
    """smap_conformal_method (the report's ``method`` says which one ran)."""

    DISK_FAST = 0
    DISK_DOUBLE_COVER = 1
    SPHERE_FAST = 10
    SPHERE_HEAT_FLOW = 11
    SPHERE_AUTO = 12
    SPHERE_PUNCTURED = 13
    ANNULUS_CONJUGATE = 20
    HARMONIC_COTANGENT = 30
    HARMONIC_MEAN_VALUE = 31
    HARMONIC_AUTOMATIC = 32


def _run(function_name: str, mesh: Mesh, options: Any, progress: Optional[ProgressFunction],
         dimension: int) -> tuple[np.ndarray, Any]:
    out = _core.empty_doubles(mesh.vertex_count, dimension)
    report = ConformalReport()
    with _core.Progress(progress) as run:
        status = getattr(lib, function_name)(mesh, ctypes.byref(options), run.c_function, None,
                                             _core.ptr(out, ctypes.c_double), out.size, ctypes.byref(report))
    try:
        run.finish(status)
    except errors.NotConverged as failure:
        # The C ABI still wrote its best result: hand it over with the error.
        failure.result = (out, _core.record(report))
        raise
    return out, _core.record(report)


def _run_refined(function_name: str, mesh: Mesh, options: Any,
                 progress: Optional[ProgressFunction]) -> tuple[Mesh, Mesh, Any]:
    surface, image = _core.new_handle(), _core.new_handle()
    report = ConformalReport()
    with _core.Progress(progress) as run:
        status = getattr(lib, function_name)(mesh, ctypes.byref(options), run.c_function, None,
                                             ctypes.byref(surface), ctypes.byref(image), ctypes.byref(report))
    try:
        run.finish(status)
    except errors.NotConverged as failure:
        failure.result = (Mesh._adopt(surface), Mesh._adopt(image), _core.record(report))
        raise
    return Mesh._adopt(surface), Mesh._adopt(image), _core.record(report)


def disk_map(mesh: Mesh, progress: Optional[ProgressFunction] = None, **options: Any) -> tuple[np.ndarray, Any]:
    """smap_disk_map: (uv (n, 2), report). Options are smap_disk_map_options' fields."""
    return _run("smap_disk_map", mesh, _core.options(DiskMapOptions, "smap_disk_map_options_default", options),
                progress, 2)


def sphere_map(mesh: Mesh, progress: Optional[ProgressFunction] = None,
               **options: Any) -> tuple[np.ndarray, Any]:
    """smap_sphere_map: (points on the unit sphere (n, 3), report)."""
    return _run("smap_sphere_map", mesh,
                _core.options(SphereMapOptions, "smap_sphere_map_options_default", options), progress, 3)


def annulus_map(mesh: Mesh, progress: Optional[ProgressFunction] = None,
                **options: Any) -> tuple[np.ndarray, Any]:
    """smap_annulus_map onto {1 <= |z| <= R}: (uv (n, 2), report), R is report.modulus."""
    return _run("smap_annulus_map", mesh,
                _core.options(AnnulusMapOptions, "smap_annulus_map_options_default", options), progress, 2)


def disk_map_refined(mesh: Mesh, progress: Optional[ProgressFunction] = None,
                     **options: Any) -> tuple[Mesh, Mesh, Any]:
    """smap_disk_map_refined: (surface, image, report); the image's vertices are (u, v, 0)."""
    return _run_refined("smap_disk_map_refined", mesh,
                        _core.options(DiskMapOptions, "smap_disk_map_options_default", options), progress)


def sphere_map_refined(mesh: Mesh, progress: Optional[ProgressFunction] = None,
                       **options: Any) -> tuple[Mesh, Mesh, Any]:
    """smap_sphere_map_refined: (surface, image on the unit sphere, report)."""
    return _run_refined("smap_sphere_map_refined", mesh,
                        _core.options(SphereMapOptions, "smap_sphere_map_options_default", options), progress)


def annulus_map_refined(mesh: Mesh, progress: Optional[ProgressFunction] = None,
                        **options: Any) -> tuple[Mesh, Mesh, Any]:
    """smap_annulus_map_refined: (surface, image, report)."""
    return _run_refined("smap_annulus_map_refined", mesh,
                        _core.options(AnnulusMapOptions, "smap_annulus_map_options_default", options), progress)


def harmonic_map(mesh: Mesh, corners: Any = None, corner_positions: Any = None,
                 progress: Optional[ProgressFunction] = None, **options: Any) -> tuple[np.ndarray, Any]:
    """smap_harmonic_map: onto the unit circle, or with corners (boundary vertices in loop order)
    onto the convex polygon corner_positions ((k, 2))."""
    opts = _core.options(HarmonicMapOptions, "smap_harmonic_map_options_default", options,
                         skip=("corners", "corner_positions", "corner_count"))
    if corners is not None:
        corner_array = _core.ints(corners, name="corners").ravel()
        position_array = _core.doubles(corner_positions, 2, "corner_positions")
        if len(position_array) != len(corner_array):
            raise ValueError(f"{len(corner_array)} corners but {len(position_array)} corner positions")
        opts.corners = _core.ptr(corner_array, ctypes.c_int32)
        opts.corner_positions = _core.ptr(position_array, ctypes.c_double)
        opts.corner_count = len(corner_array)
    return _run("smap_harmonic_map", mesh, opts, progress, 2)
