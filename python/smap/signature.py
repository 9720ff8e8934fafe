"""Curve signatures, curve matching and the conformal shape distance (dissertation chapter 3 and
section 7.4): smap_signature_*, smap_match_curves, smap_assignment_solve, smap_shape_distance."""
from __future__ import annotations

import ctypes
import enum
from typing import Any, Optional, Sequence

import numpy as np

from . import _core
from ._core import ProgressFunction
from ._lib import (ShapeDistanceOptions, ShapeDistanceReport, SignatureDistanceOptions, SignatureFit,
                   SignatureInfo, SignatureOptions, lib)
from .mesh import Mesh


class SignatureMetric(enum.IntEnum):
    """smap_signature_metric: what signature_distance and match_curves measure (metric=...)."""

    L2 = 0
    WEIL_PETERSSON = 1


class Signature(_core.Handle):
    """The signature of a closed curve (smap_signature): Psi sampled at 2 pi k / N."""

    _destroy = "smap_signature_destroy"

    @classmethod
    def compute(cls, mesh: Mesh, curve: Any, progress: Optional[ProgressFunction] = None,
                **options: Any) -> "Signature":
        """smap_signature_compute: curve is the vertex cycle (first vertex not repeated); options
        are smap_signature_options' fields (samples, marker, direction_vertex, boundary_marker)."""
        vertices = _core.ints(curve, name="curve").ravel()
        opts = _core.options(SignatureOptions, "smap_signature_options_default", options)
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            status = lib.smap_signature_compute(mesh, _core.ptr(vertices, ctypes.c_int32), len(vertices),
                                                ctypes.byref(opts), run.c_function, None, ctypes.byref(out))
        run.finish(status)
        return cls(out)

    @classmethod
    def compute_polyline(cls, mesh: Mesh, points: Sequence[Any], progress: Optional[ProgressFunction] = None,
                         **options: Any) -> "Signature":
        """smap_signature_create_polyline: points is a closed polyline (the first point not
        repeated), each point {"vertex": v} or {"edge": (a, b), "t": t} (the point (1 - t) a + t b,
        0 < t < 1; CURVES.json's polyline form), consecutive points in a common face. The mesh
        is split along it (not modified); info's markers are its vertices, and curve_angles has
        one entry per point. Options as for compute."""
        first, second, parameters = _core.polyline(points)
        opts = _core.options(SignatureOptions, "smap_signature_options_default", options)
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            status = lib.smap_signature_create_polyline(
                mesh, _core.ptr(first, ctypes.c_int32), _core.ptr(second, ctypes.c_int32),
                _core.ptr(parameters, ctypes.c_double), len(first), ctypes.byref(opts), run.c_function, None,
                ctypes.byref(out))
        run.finish(status)
        return cls(out)

    @property
    def curve_angles(self) -> tuple[np.ndarray, np.ndarray]:
        """(plus, minus): per curve vertex or polyline point, its angle on the + and - circles."""
        count = ctypes.c_size_t(0)
        _core.call(lib.smap_signature_curve_point_count, self, ctypes.byref(count))
        plus, minus = _core.empty_doubles(count.value), _core.empty_doubles(count.value)
        _core.call(lib.smap_signature_curve_angles, self, _core.ptr(plus, ctypes.c_double),
                   _core.ptr(minus, ctypes.c_double), count.value)
        return plus, minus

    @classmethod
    def from_samples(cls, samples: Any) -> "Signature":
        """smap_signature_from_samples: increasing samples spanning less than 2 pi."""
        values = _core.doubles(samples, name="samples").ravel()
        out = _core.new_handle()
        _core.call(lib.smap_signature_from_samples, _core.ptr(values, ctypes.c_double), len(values),
                   ctypes.byref(out))
        return cls(out)

    @property
    def info(self) -> Any:
        info = SignatureInfo()
        _core.call(lib.smap_signature_get_info, self, ctypes.byref(info))
        return _core.record(info)

    def _copy(self, function: Any) -> np.ndarray:
        out = _core.empty_doubles(self.info.sample_count)
        _core.call(function, self, _core.ptr(out, ctypes.c_double), out.size)
        return out

    @property
    def samples(self) -> np.ndarray:
        return self._copy(lib.smap_signature_samples)

    @property
    def density(self) -> np.ndarray:
        return self._copy(lib.smap_signature_density)


def _distance_options(options: dict[str, Any]) -> Any:
    return _core.options(SignatureDistanceOptions, "smap_signature_distance_options_default", options)


def signature_distance(first: Any, second: Any, **options: Any) -> Any:
    """smap_signature_distance (Signature handles) or smap_signature_distance_samples (arrays):
    the fit record (distance, centre, rotation, domain_shift, iterations, converged). Options:
    starts, max_iterations, tolerance, fit_rotation, symmetric, metric (SignatureMetric; L2 by
    default, WEIL_PETERSSON for the Weil-Petersson norm of phi - id)."""
    fit = SignatureFit()
    opts = _distance_options(options)
    if isinstance(first, Signature) and isinstance(second, Signature):
        _core.call(lib.smap_signature_distance, first, second, ctypes.byref(opts), ctypes.byref(fit))
    else:
        a = _core.doubles(first, name="first").ravel()
        b = _core.doubles(second, name="second").ravel()
        if len(a) != len(b):
            raise ValueError(f"the signatures have {len(a)} and {len(b)} samples")
        _core.call(lib.smap_signature_distance_samples, _core.ptr(a, ctypes.c_double),
                   _core.ptr(b, ctypes.c_double), len(a), ctypes.byref(opts), ctypes.byref(fit))
    return _core.record(fit)


def match_curves(a: Sequence[Signature], b: Sequence[Signature],
                 **options: Any) -> tuple[np.ndarray, np.ndarray, float]:
    """smap_match_curves: (cost (len(a), len(b)), assignment (len(a),), total cost)."""
    first = (ctypes.c_void_p * max(1, len(a)))(*[s._as_parameter_.value for s in a])
    second = (ctypes.c_void_p * max(1, len(b)))(*[s._as_parameter_.value for s in b])
    cost = _core.empty_doubles(len(a), len(b))
    assignment = _core.empty_ints(len(a))
    total = ctypes.c_double(0.0)
    opts = _distance_options(options)
    _core.call(lib.smap_match_curves, first, len(a), second, len(b), ctypes.byref(opts),
               _core.ptr(cost, ctypes.c_double), cost.size, _core.ptr(assignment, ctypes.c_int32),
               assignment.size, ctypes.byref(total))
    return cost, assignment, total.value


def assignment(cost: Any) -> tuple[np.ndarray, float]:
    """smap_assignment_solve: (column of each row, -1 where left out; total cost)."""
    matrix = _core.doubles(cost, name="cost")
    if matrix.ndim != 2:
        raise ValueError("cost must be a 2-dimensional array")
    rows, columns = matrix.shape
    out = _core.empty_ints(rows)
    total = ctypes.c_double(0.0)
    _core.call(lib.smap_assignment_solve, _core.ptr(matrix, ctypes.c_double), rows, columns,
               _core.ptr(out, ctypes.c_int32), rows, ctypes.byref(total))
    return out, total.value


def shape_distance(first: Mesh, second: Mesh, progress: Optional[ProgressFunction] = None,
                   **options: Any) -> Any:
    """smap_shape_distance of two closed meshes of one genus: the report record (distance, energy,
    lambda_energy, curvature_energy, rotation, converged). Options: beta, latitudes,
    spread_rotations, refined, sphere_method, log_conformal_factor."""
    opts = _core.options(ShapeDistanceOptions, "smap_shape_distance_options_default", options)
    report = ShapeDistanceReport()
    with _core.Progress(progress) as run:
        status = lib.smap_shape_distance(first, second, ctypes.byref(opts), run.c_function, None,
                                         ctypes.byref(report))
    run.finish(status)
    return _core.record(report)


class Representation(_core.Handle):
    """A shape's conformal representation on the canonical domain of its genus
    (smap_representation), computed once: compare n shapes with n representations and
    n (n - 1) / 2 distances."""

    _destroy = "smap_representation_destroy"

    @classmethod
    def create(cls, mesh: Mesh, progress: Optional[ProgressFunction] = None, **options: Any) -> "Representation":
        """smap_representation_create; options as shape_distance's (latitudes, sphere_method and
        log_conformal_factor are read here)."""
        opts = _core.options(ShapeDistanceOptions, "smap_shape_distance_options_default", options)
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            status = lib.smap_representation_create(mesh, ctypes.byref(opts), run.c_function, None, ctypes.byref(out))
        run.finish(status)
        return cls(out)

    @property
    def genus(self) -> int:
        genus = ctypes.c_int32()
        _core.call(lib.smap_representation_genus, self, ctypes.byref(genus))
        return genus.value

    def distance(self, other: "Representation", **options: Any) -> Any:
        """smap_representation_distance: the report record of shape_distance (beta,
        spread_rotations and refined are read here)."""
        opts = _core.options(ShapeDistanceOptions, "smap_shape_distance_options_default", options)
        report = ShapeDistanceReport()
        _core.call(lib.smap_representation_distance, self, other, ctypes.byref(opts), ctypes.byref(report))
        return _core.record(report)
