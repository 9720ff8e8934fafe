"""Surface maps f: S1 -> S2 between closed meshes of the same genus, and what they are for."""
from __future__ import annotations

import ctypes
import enum
import json
from typing import Any, Optional

import numpy as np

from . import _core
from ._core import ProgressFunction
from ._lib import MapOptions, MapQualityInfo, RefinedImageInfo, lib
from .mesh import Mesh
from .pants import guide_options


class MapMethod(enum.IntEnum):
    AUTO = 0
    SPHERE = 1
    FLAT_TORUS = 2
    HYPERBOLIC = 3
    CURVES = 4
    PANTS = 5


class InitialMap(enum.IntEnum):
    AUTO = 0
    CLOSEST_POINT = 1
    POLYGON = 2


def _points(triangles: Any, barycentric: Any) -> tuple[np.ndarray, np.ndarray]:
    t = _core.ints(triangles, name="triangles").ravel()
    b = _core.doubles(barycentric, 3, "barycentric")
    if len(b) != len(t):
        raise ValueError(f"{len(t)} triangles but {len(b)} barycentric triples")
    return t, b


class SurfaceMap(_core.Handle):
    """smap_map: per source vertex its image on the target, per target vertex its preimage."""

    _destroy = "smap_map_destroy"

    @classmethod
    def create(cls, source: Mesh, target: Mesh, landmarks: Any = None, pairing: Any = None,
               progress: Optional[ProgressFunction] = None, source_curves: Any = None,
               target_curves: Any = None, curve_pairing: Any = None, surgery: Any = None,
               source_guides: Any = None, target_guides: Any = None, **options: Any) -> "SurfaceMap":
        """smap_map_create: the library chooses the construction by genus. landmarks: (k, 2) pairs
        (source vertex, target vertex); pairing (genus >= 2): per source handle its signed, 1-based
        target handle, e.g. [2, -1]; source_curves and target_curves: feature curves (closed vertex
        cycles, or polylines of {"vertex": v} and {"edge": (a, b), "t": t} points, CURVES.json's two
        forms: the surface is split along them and the map is between the split surfaces) for
        the piecewise map by curves (genus 0), curve_pairing: per source
        curve its target curve (default: by their signatures); surgery: (s, 2) pairs of source
        vertices, each standing for a target handle the genus-0 source lacks (the pants map; the
        map's source is then the source without the points' one-rings); options are
        smap_map_options' other fields (pants_relaxation_iterations=-1: the pants map without
        its relaxation). source_guides and target_guides: guiding curves of the pants map's two
        decompositions, as Decomposition.create takes them."""
        curve_fields = ("source_curves", "source_curve_lengths", "source_curve_count", "target_curves",
                        "target_curve_lengths", "target_curve_count", "curve_pairing", "source_curve_edge_ends",
                        "source_curve_edge_t", "target_curve_edge_ends", "target_curve_edge_t")
        opts = _core.options(MapOptions, "smap_map_options_default", options,
                             skip=("landmarks", "landmark_count", "pairing", "pairing_count", "surgery",
                                   "surgery_count", "source_decomposition", "target_decomposition")
                             + curve_fields)
        keep = []  # arrays the options point into, alive until the call returns
        for prefix, curves in (("source", source_curves), ("target", target_curves)):
            if curves is None:
                continue
            lines = [_core.polyline(c, name=f"{prefix}_curves") for c in curves]
            vertices = np.concatenate([a for a, _, _ in lines]).astype(np.int32) if lines else np.zeros(0, np.int32)
            lengths = np.array([len(a) for a, _, _ in lines], dtype=np.uintp)
            keep += [vertices, lengths]
            setattr(opts, f"{prefix}_curves", _core.ptr(vertices, ctypes.c_int32))
            setattr(opts, f"{prefix}_curve_lengths", lengths.ctypes.data_as(ctypes.POINTER(ctypes.c_size_t)))
            setattr(opts, f"{prefix}_curve_count", len(lines))
            if any((b >= 0).any() for _, b, _ in lines):
                ends = np.concatenate([b for _, b, _ in lines]).astype(np.int32)
                parameters = np.concatenate([t for _, _, t in lines])
                keep += [ends, parameters]
                setattr(opts, f"{prefix}_curve_edge_ends", _core.ptr(ends, ctypes.c_int32))
                setattr(opts, f"{prefix}_curve_edge_t", _core.ptr(parameters, ctypes.c_double))
        if curve_pairing is not None:
            partners = _core.ints(curve_pairing, name="curve_pairing").ravel()
            keep.append(partners)
            opts.curve_pairing = _core.ptr(partners, ctypes.c_int32)
        if landmarks is not None:
            pairs = _core.ints(landmarks, 2, "landmarks")
            opts.landmarks = _core.ptr(pairs, ctypes.c_int32)
            opts.landmark_count = len(pairs)
        if surgery is not None:
            points = _core.ints(surgery, 2, "surgery")
            keep.append(points)
            opts.surgery = _core.ptr(points, ctypes.c_int32)
            opts.surgery_count = len(points)
        for field, guides in (("source_decomposition", source_guides), ("target_decomposition", target_guides)):
            if guides:
                setattr(opts, field, ctypes.addressof(guide_options(guides, keep)))
        if pairing is not None:
            handles = _core.ints(pairing, name="pairing").ravel()
            opts.pairing = _core.ptr(handles, ctypes.c_int32)
            opts.pairing_count = len(handles)
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            status = lib.smap_map_create(source, target, ctypes.byref(opts), run.c_function, None,
                                         ctypes.byref(out))
        run.finish(status)
        return cls(out)

    def _derived(self, function: Any, *args: Any) -> Any:
        out = _core.new_handle()
        _core.call(function, self, *args, ctypes.byref(out))
        return out

    def invert(self) -> "SurfaceMap":
        """smap_map_invert: f^-1 as a new map."""
        return SurfaceMap(self._derived(lib.smap_map_invert))

    def compose(self, second: "SurfaceMap") -> "SurfaceMap":
        """smap_map_compose: second after self (S1 -> S2 -> S3)."""
        return SurfaceMap(self._derived(lib.smap_map_compose, second))

    def source(self) -> Mesh:
        return Mesh._adopt(self._derived(lib.smap_map_source))

    def target(self) -> Mesh:
        return Mesh._adopt(self._derived(lib.smap_map_target))

    @property
    def source_vertex_count(self) -> int:
        return _core.count(lib.smap_map_source_vertex_count, self)

    @property
    def target_vertex_count(self) -> int:
        return _core.count(lib.smap_map_target_vertex_count, self)

    @property
    def source_triangle_count(self) -> int:
        return _core.count(lib.smap_map_source_triangle_count, self)

    @property
    def target_triangle_count(self) -> int:
        return _core.count(lib.smap_map_target_triangle_count, self)

    def _table(self, function: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
        triangles = _core.empty_ints(n)
        barycentric = _core.empty_doubles(n, 3)
        _core.call(function, self, _core.ptr(triangles, ctypes.c_int32), n,
                   _core.ptr(barycentric, ctypes.c_double), barycentric.size)
        return triangles, barycentric

    @property
    def forward(self) -> tuple[np.ndarray, np.ndarray]:
        """Per source vertex its image: (target triangle (n,), barycentric (n, 3))."""
        return self._table(lib.smap_map_copy_forward, self.source_vertex_count)

    @property
    def inverse(self) -> tuple[np.ndarray, np.ndarray]:
        """Per target vertex its preimage: (source triangle (n,), barycentric (n, 3))."""
        return self._table(lib.smap_map_copy_inverse, self.target_vertex_count)

    @property
    def image_positions(self) -> np.ndarray:
        """3D positions of the source vertices' images, (n, 3)."""
        out = _core.empty_doubles(self.source_vertex_count, 3)
        _core.call(lib.smap_map_copy_image_positions, self, _core.ptr(out, ctypes.c_double), out.size)
        return out

    def _evaluate(self, function: Any, triangles: Any, barycentric: Any) -> tuple[np.ndarray, np.ndarray]:
        t, b = _points(triangles, barycentric)
        out_t = _core.empty_ints(len(t))
        out_b = _core.empty_doubles(len(t), 3)
        _core.call(function, self, _core.ptr(t, ctypes.c_int32), _core.ptr(b, ctypes.c_double), len(t),
                   _core.ptr(out_t, ctypes.c_int32), _core.ptr(out_b, ctypes.c_double))
        return out_t, out_b

    def evaluate(self, triangles: Any, barycentric: Any) -> tuple[np.ndarray, np.ndarray]:
        """f at points on the source, as (triangles, barycentric) on the target."""
        return self._evaluate(lib.smap_map_evaluate, triangles, barycentric)

    def evaluate_inverse(self, triangles: Any, barycentric: Any) -> tuple[np.ndarray, np.ndarray]:
        """f^-1 at points on the target."""
        return self._evaluate(lib.smap_map_evaluate_inverse, triangles, barycentric)

    def quality(self) -> Any:
        """smap_map_quality_info."""
        out = MapQualityInfo()
        _core.call(lib.smap_map_quality, self, ctypes.byref(out))
        return _core.record(out)

    def triangle_dilatation(self, of_target: bool = False) -> np.ndarray:
        n = self.target_triangle_count if of_target else self.source_triangle_count
        out = _core.empty_doubles(n)
        _core.call(lib.smap_map_triangle_dilatation, self, int(of_target), _core.ptr(out, ctypes.c_double), n)
        return out

    def refined_image(self, tolerance: float = 1e-3, max_rounds: int = 10,
                      max_growth: float = 1.0) -> tuple[Mesh, Any]:
        """smap_map_refined_image: the source's connectivity at the images, edges split where the
        image strays from the target by more than tolerance of its diagonal (5.6.5). Returns the new
        mesh and its smap_refined_image_info."""
        out = _core.new_handle()
        info = RefinedImageInfo()
        _core.call(lib.smap_map_refined_image, self, tolerance, max_rounds, max_growth, ctypes.byref(out),
                   ctypes.byref(info))
        return Mesh._adopt(out), _core.record(info)

    def history(self) -> np.ndarray:
        """Genus >= 2: (iterations + 1, 4) rows of harmonic energy, mean D', max D', step; row 0 is
        the initial map. Empty for other maps."""
        n = _core.count(lib.smap_map_history_count, self)
        out = _core.empty_doubles(n, 4)
        if n == 0:
            return out
        _core.call(lib.smap_map_copy_history, self, _core.ptr(out, ctypes.c_double), out.size)
        return out

    def loops(self, of_target: bool = False) -> list[np.ndarray]:
        """Genus >= 2: the homology basis loops the pairing refers to (handles, then tunnels), each a
        closed vertex path with its first vertex repeated. Empty for other maps."""
        count = ctypes.c_size_t()
        _core.call(lib.smap_map_loop_count, self, int(of_target), ctypes.byref(count))
        loops = []
        for index in range(count.value):
            length = ctypes.c_size_t()
            _core.call(lib.smap_map_loop_length, self, int(of_target), index, ctypes.byref(length))
            out = _core.empty_ints(length.value)
            _core.call(lib.smap_map_copy_loop, self, int(of_target), index, _core.ptr(out, ctypes.c_int32),
                       length.value)
            loops.append(out)
        return loops

    def face_pants(self, of_target: bool = False) -> np.ndarray:
        """Maps by pants: per triangle of the source (or the target) the pants it lies in, numbered
        as the target's decomposition on both (corresponding pants share an index), or -1 - k in
        marker k's cap. InvalidArgument for maps made otherwise."""
        n = self.target_triangle_count if of_target else self.source_triangle_count
        out = _core.empty_ints(n)
        _core.call(lib.smap_map_copy_face_pants, self, int(of_target), _core.ptr(out, ctypes.c_int32), n)
        return out

    def tables_json(self) -> str:
        return _core.text(lib.smap_map_tables_json, self)

    def report_json(self) -> str:
        return _core.text(lib.smap_map_report_json, self)

    def report(self) -> dict:
        """report_json parsed: the construction the library chose, its figures and the quality."""
        return json.loads(self.report_json())

    def transfer_texture(self) -> Mesh:
        """smap_map_transfer_texture: the target with the source's texture coordinates and texture."""
        return Mesh._adopt(self._derived(lib.smap_map_transfer_texture))

    def bake_texture(self, size: int, progress: Optional[ProgressFunction] = None) -> Mesh:
        """smap_map_bake_texture: the target, its own coordinates, a size x size texture painted."""
        out = _core.new_handle()
        with _core.Progress(progress) as run:
            status = lib.smap_map_bake_texture(self, size, run.c_function, None, ctypes.byref(out))
        run.finish(status)
        return Mesh._adopt(out)

    def transfer_vertex_values(self, values: Any) -> np.ndarray:
        """Per source vertex values ((n,) or (n, d)) to the target's vertices."""
        array = _core.doubles(values)
        flat = array.ndim == 1
        matrix = array.reshape(len(array), -1)
        out = _core.empty_doubles(self.target_vertex_count, matrix.shape[1])
        _core.call(lib.smap_map_transfer_vertex_values, self, _core.ptr(matrix, ctypes.c_double), matrix.shape[0],
                   matrix.shape[1], _core.ptr(out, ctypes.c_double), out.size)
        return out.ravel() if flat else out

    def _labels(self, function: Any, labels: Any, n: int) -> np.ndarray:
        array = _core.ints(labels, name="labels").ravel()
        out = _core.empty_ints(n)
        _core.call(function, self, _core.ptr(array, ctypes.c_int32), array.size, _core.ptr(out, ctypes.c_int32), n)
        return out

    def transfer_vertex_labels(self, labels: Any) -> np.ndarray:
        return self._labels(lib.smap_map_transfer_vertex_labels, labels, self.target_vertex_count)

    def transfer_triangle_labels(self, labels: Any) -> np.ndarray:
        return self._labels(lib.smap_map_transfer_triangle_labels, labels, self.target_triangle_count)

    def morph(self, t: float) -> np.ndarray:
        """Source positions moved a fraction t of the way to their images, (n, 3)."""
        out = _core.empty_doubles(self.source_vertex_count, 3)
        _core.call(lib.smap_map_morph_positions, self, t, _core.ptr(out, ctypes.c_double), out.size)
        return out

    def morph_glb(self) -> bytes:
        """The morph as a glTF binary (morph target and animation)."""
        return _core.sized_bytes(lib.smap_map_morph_glb, self)
