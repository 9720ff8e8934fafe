"""smap_mesh: triangle meshes from arrays, files, bytes or the library's primitives."""
from __future__ import annotations

import ctypes
import enum
import os
from typing import Any, Optional, Tuple, Union

import numpy as np

from . import _core
from ._lib import LoadInfo, MeshOptions, TopologyInfo, lib, Distortion

PathLike = Union[str, "os.PathLike[str]"]


# glTF sampler wrap codes (smap_mesh_texture_wrap).
_WRAP_NAMES = {10497: "repeat", 33071: "clamp-to-edge", 33648: "mirrored-repeat"}


class Repair(enum.IntFlag):
    """SMAP_REPAIR_*: repairs validation may apply; none changes the surface's shape."""

    NONE = 0
    REMOVE_UNREFERENCED = 1
    WELD_DUPLICATES = 2
    ORIENT = 4
    DROP_DEGENERATE = 8
    DROP_DUPLICATE_FACES = 16


class Primitive(enum.IntEnum):
    """smap_primitive_kind; the meaning of p0, p1, p2 per kind is smap.h's."""

    UV_SPHERE = 0
    ICOSPHERE = 1
    DISK = 2
    ANNULUS = 3
    CYLINDER = 4
    ELLIPSOID = 5
    TORUS = 6
    GENUS_G = 7
    RECTANGLE = 8


def _mesh_options(repair: int, weld_tolerance: float, area_epsilon: float) -> MeshOptions:
    return _core.options(MeshOptions, "smap_mesh_options_default",
                         {"repair": int(repair), "weld_tolerance": weld_tolerance, "area_epsilon": area_epsilon})


class Mesh(_core.Handle):
    """A validated triangle mesh (smap_mesh). Mesh(vertices (n, 3), triangles (m, 3))."""

    _destroy = "smap_mesh_destroy"

    def __init__(self, vertices: Any, triangles: Any, repair: int = Repair.NONE, weld_tolerance: float = 0.0,
                 area_epsilon: float = 0.0):
        positions = _core.doubles(vertices, 3, "vertices")
        faces = _core.ints(triangles, 3, "triangles")
        out = _core.new_handle()
        _core.call(lib.smap_mesh_create, _core.ptr(positions, ctypes.c_double), len(positions),
                   _core.ptr(faces, ctypes.c_int32), len(faces),
                   ctypes.byref(_mesh_options(repair, weld_tolerance, area_epsilon)), ctypes.byref(out))
        super().__init__(out)

    @classmethod
    def _adopt(cls, pointer: ctypes.c_void_p) -> "Mesh":
        mesh = cls.__new__(cls)
        _core.Handle.__init__(mesh, pointer)
        return mesh

    @classmethod
    def load(cls, path: PathLike, repair: int = Repair.NONE, weld_tolerance: float = 0.0,
             area_epsilon: float = 0.0) -> "Mesh":
        """smap_mesh_load: the format by extension (.obj .off .ply .gltf .glb)."""
        out = _core.new_handle()
        _core.call(lib.smap_mesh_load, _core.path_bytes(path),
                   ctypes.byref(_mesh_options(repair, weld_tolerance, area_epsilon)), ctypes.byref(out))
        return cls._adopt(out)

    @classmethod
    def load_bytes(cls, data: bytes, format_hint: Optional[str] = None, repair: int = Repair.NONE,
                   weld_tolerance: float = 0.0, area_epsilon: float = 0.0) -> "Mesh":
        """smap_mesh_load_memory: format_hint such as "glb"; None detects it from the content."""
        data = bytes(data)
        out = _core.new_handle()
        _core.call(lib.smap_mesh_load_memory, data, len(data), format_hint.encode() if format_hint else None,
                   ctypes.byref(_mesh_options(repair, weld_tolerance, area_epsilon)), ctypes.byref(out))
        return cls._adopt(out)

    @classmethod
    def primitive(cls, kind: int, resolution: int, p0: float = 0.0, p1: float = 0.0, p2: float = 0.0) -> "Mesh":
        """smap_mesh_primitive."""
        out = _core.new_handle()
        _core.call(lib.smap_mesh_primitive, int(kind), int(resolution), p0, p1, p2, ctypes.byref(out))
        return cls._adopt(out)

    def clone(self) -> "Mesh":
        out = _core.new_handle()
        _core.call(lib.smap_mesh_clone, self, ctypes.byref(out))
        return Mesh._adopt(out)

    def save(self, path: PathLike) -> None:
        """smap_mesh_save: the format by extension."""
        _core.call(lib.smap_mesh_save, self, _core.path_bytes(path))

    def to_bytes(self, format: str = "glb") -> bytes:
        """smap_mesh_save_memory."""
        return _core.sized_bytes(lib.smap_mesh_save_memory, self, format.encode())

    @property
    def vertex_count(self) -> int:
        return _core.count(lib.smap_mesh_vertex_count, self)

    @property
    def triangle_count(self) -> int:
        return _core.count(lib.smap_mesh_triangle_count, self)

    @property
    def edge_count(self) -> int:
        return _core.count(lib.smap_mesh_edge_count, self)

    @property
    def vertices(self) -> np.ndarray:
        """Positions, (n, 3) float64 (a copy)."""
        out = _core.empty_doubles(self.vertex_count, 3)
        _core.call(lib.smap_mesh_copy_positions, self, _core.ptr(out, ctypes.c_double), out.size)
        return out

    @vertices.setter
    def vertices(self, positions: Any) -> None:
        """smap_mesh_set_positions: same vertex count, finite; connectivity unchanged."""
        values = _core.doubles(positions, 3, "vertices")
        _core.call(lib.smap_mesh_set_positions, self, _core.ptr(values, ctypes.c_double), values.size)

    @property
    def triangles(self) -> np.ndarray:
        """Vertex indices, (m, 3) int32 (a copy)."""
        out = _core.empty_ints(self.triangle_count, 3)
        _core.call(lib.smap_mesh_copy_triangles, self, _core.ptr(out, ctypes.c_int32), out.size)
        return out

    def topology(self) -> Any:
        """smap_topology_info: counts, Euler characteristic, genus (-1 if several components)."""
        info = TopologyInfo()
        _core.call(lib.smap_mesh_topology, self, ctypes.byref(info))
        return _core.record(info)

    @property
    def uvs(self) -> Optional[np.ndarray]:
        """Per-corner texture coordinates, (m, 3, 2) float32, or None."""
        if not _core.int_out(lib.smap_mesh_has_uvs, self):
            return None
        out = np.empty((self.triangle_count, 3, 2), dtype=np.float32)
        _core.call(lib.smap_mesh_copy_uvs, self, _core.ptr(out, ctypes.c_float), out.size)
        return out

    @uvs.setter
    def uvs(self, values: Any) -> None:
        array = np.ascontiguousarray(values, dtype=np.float32)
        _core.call(lib.smap_mesh_set_uvs, self, _core.ptr(array, ctypes.c_float), array.size)

    @property
    def texture(self) -> Optional[bytes]:
        """The base-color texture as encoded PNG or JPEG bytes, or None."""
        size = _core.count(lib.smap_mesh_texture_size, self)
        if size == 0:
            return None
        out = (ctypes.c_uint8 * size)()
        _core.call(lib.smap_mesh_copy_texture, self, out, size)
        return bytes(out)

    @texture.setter
    def texture(self, data: bytes) -> None:
        data = bytes(data)
        buffer = (ctypes.c_uint8 * len(data)).from_buffer_copy(data)
        _core.call(lib.smap_mesh_set_texture, self, buffer, len(data))

    @property
    def texture_wrap(self) -> Tuple[str, str]:
        """How the texture wraps along u and v: 'repeat', 'clamp-to-edge' or 'mirrored-repeat'."""
        s, t = ctypes.c_int32(), ctypes.c_int32()
        _core.call(lib.smap_mesh_texture_wrap, self, ctypes.byref(s), ctypes.byref(t))
        return _WRAP_NAMES[s.value], _WRAP_NAMES[t.value]

    @property
    def repair_report(self) -> str:
        return _core.text(lib.smap_mesh_repair_report, self)

    def load_info(self) -> Any:
        info = LoadInfo()
        _core.call(lib.smap_mesh_load_info, self, ctypes.byref(info))
        return _core.record(info)

    @property
    def load_warnings(self) -> list[str]:
        return [_core.text(lib.smap_mesh_load_warning, self, i) for i in range(self.load_info().warning_count)]

    @property
    def load_report(self) -> str:
        return _core.text(lib.smap_mesh_load_report, self)

    def image_distortion(self, image: Any) -> Any:
        """smap_mesh_image_distortion of the map sending vertex i to image[i] ((n, 2) or (n, 3))."""
        values = _core.doubles(image)
        dimension = values.shape[-1] if values.ndim == 2 else 0
        if dimension not in (2, 3):
            raise ValueError("image: expected an (n, 2) or (n, 3) array")
        out = Distortion()
        _core.call(lib.smap_mesh_image_distortion, self, _core.ptr(values, ctypes.c_double), dimension,
                   values.size, ctypes.byref(out))
        return _core.record(out)

    def __repr__(self) -> str:
        if self.closed:
            return "<smap.Mesh closed>"
        return f"<smap.Mesh {self.vertex_count} vertices, {self.triangle_count} triangles>"
